// Unit conversions on the AVR: for each input count x (edge cases, then
// pseudo-random values from a 16-bit xorshift), one line
// " x=X a0= a1= a2= a3= g0= g1= g2= g3= t=" with accel_mg at the four
// accel ranges, gyro_cdps at the four gyro ranges and temp_cdegC.
// Markers 5/6 bracket a gyro conversion, 7/8 an accel one, 9/10 a
// temperature one, for their cycle counts.
#include <avr/interrupt.h>

#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static const int16_t kEdges[] PROGMEM = {
    -32768, -32767, -32766, -16385, -16384, -16383, -8192, -1025, -1024, -1023, -17, -16,
    -9, -8, -7, -1, 0, 1, 7, 8, 9, 16, 17, 1023, 1024, 1025, 2048, -2048, 3920, -3920, 8191, 8192,
    16383, 16384, 16385, 32766, 32767};

static void line(int16_t x)
{
    static const MpuAccelRange ar[4] = {MpuAccelRange::G2, MpuAccelRange::G4, MpuAccelRange::G8,
                                        MpuAccelRange::G16};
    static const MpuGyroRange gr[4] = {MpuGyroRange::Dps250, MpuGyroRange::Dps500,
                                       MpuGyroRange::Dps1000, MpuGyroRange::Dps2000};
    static const char *const an[4] = {"a0", "a1", "a2", "a3"};
    static const char *const gn[4] = {"g0", "g1", "g2", "g3"};
    fw_kv("x", x);
    for (uint8_t i = 0; i < 4; ++i) {
        fw_mark(7);
        const int16_t a = MPU6050Device::accel_mg(x, ar[i]);
        fw_mark(8);
        fw_kv(an[i], a);
    }
    for (uint8_t i = 0; i < 4; ++i) {
        fw_mark(5);
        const int32_t g = MPU6050Device::gyro_cdps(x, gr[i]);
        fw_mark(6);
        fw_kv(gn[i], g);
    }
    fw_mark(9);
    const int16_t t = MPU6050Device::temp_cdegC(x);
    fw_mark(10);
    fw_kv("t", t);
    fw_newline();
}

int main()
{
    fw_uart_begin(1000000);
    for (uint8_t i = 0; i < sizeof kEdges / sizeof kEdges[0]; ++i) {
        line((int16_t)pgm_read_word(&kEdges[i]));
    }
    uint16_t r = 0xACE1u;
    for (uint16_t i = 0; i < 300; ++i) {
        r ^= (uint16_t)(r << 7);
        r ^= (uint16_t)(r >> 9);
        r ^= (uint16_t)(r << 8);
        line((int16_t)r);
    }
    fw_puts("done=1");
    fw_newline();
    fw_stop();
}
