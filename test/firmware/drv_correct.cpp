// The calibration subtraction of the per-sample path (MPU6050Device::
// correctAxes, assembly on the AVR) against its definition, on samples and
// offsets built here (no bus traffic): test/driver/test_correct.py
// recomputes every line from the printed inputs. One line per case:
//   "c st ax ay az gx gy gz oax oay oaz ogx ogy ogz rax ray raz rgx rgy rgz"
// (st: the status, 0 Ok; o*: the calibration; r*: the result). Cases:
// extremes of int16 on both sides, pseudo-random values, no calibration
// (samples 0, offsets set: must not be applied), and ranges that differ.
#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device dev;   // no begin(): ranges at their defaults (+-2 g, +-250 deg/s)

static uint32_t g_x = 0x1234567u;
static uint32_t next()
{
    // xorshift32 (Marsaglia 2003): 13, 17, 5.
    g_x ^= g_x << 13;
    g_x ^= g_x >> 17;
    g_x ^= g_x << 5;
    return g_x;
}

static const int16_t kEdges[] = {0, 1, -1, 2, -2, 32767, -32768, 32766, -32767, 16384, -16384};

static int16_t pick(uint16_t n, uint8_t k)
{
    // First the edge values in every combination of position, then noise.
    if (n < 121) return kEdges[k % 2 ? n / 11 : n % 11];
    return (int16_t)next();
}

static void runCase(uint16_t n, uint16_t samples, MpuGyroRange range)
{
    Mpu6050Calibration c;
    Mpu6050Raw s;
    s.ax = pick(n, 0);
    s.ay = pick(n, 2);
    s.az = (int16_t)next();
    s.temp = (int16_t)next();
    s.gx = pick(n, 4);
    s.gy = (int16_t)next();
    s.gz = pick(n, 0);
    for (uint8_t i = 0; i < 3; ++i) {
        c.accelOffset[i] = pick(n, (uint8_t)(i + 1));
        c.gyroBias[i] = pick(n, (uint8_t)(i + 3));
    }
    c.accelRange = MpuAccelRange::G2;
    c.gyroRange = range;
    c.samples = samples;
    dev.setCalibration(c);
    int16_t a[3], g[3];
    const MpuStatus st = dev.correctAxes(s, a, g);
    fw_putc('c');
    fw_kv("st", (int32_t)st);
    const int16_t v[18] = {s.ax, s.ay, s.az, s.gx, s.gy, s.gz, c.accelOffset[0], c.accelOffset[1],
                           c.accelOffset[2], c.gyroBias[0], c.gyroBias[1], c.gyroBias[2],
                           a[0], a[1], a[2], g[0], g[1], g[2]};
    for (uint8_t i = 0; i < 18; ++i) {
        fw_putc(' ');
        fw_put_i32(v[i]);
    }
    fw_newline();
}

int main()
{
    fw_uart_begin(1000000);
    for (uint16_t n = 0; n < 1200; ++n) runCase(n, 64, MpuGyroRange::Dps250);
    for (uint16_t n = 0; n < 50; ++n) runCase(200, 0, MpuGyroRange::Dps250);      // no calibration
    for (uint16_t n = 0; n < 50; ++n) runCase(200, 64, MpuGyroRange::Dps2000);    // ranges differ
    fw_puts("done\n");
    fw_stop();
}
