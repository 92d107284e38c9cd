// Burst reads and the interrupt-driven read path.
//  1. 300 back-to-back blocking readSample() at an 8 kHz sample rate (DLPF
//     0, divider 0), so reads straddle sample ticks: " b ay az gx" per read.
//  2. AutoRead at 1 kHz for 200 ms (Timer1 window), main loop on
//     pollSample(): " case=auto1k drdy= completed= overrun= dropped= errors=
//     got= bad=" (bad: samples whose |a| differs from 1 g by > 4 counts)
//  3. AutoRead at 8 kHz for 50 ms: the 14-byte read (about 250 us in the
//     simulator) is longer than the 125 us period, so overruns must appear
//     and be counted: same line with case=auto8k.
#include <avr/interrupt.h>

#include "drv_check.h"
#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device imu;
MPU6050_DATA_READY_ISR(imu)

// |(ay, az)| against 1 g at +-2 g (16384 counts), squared, in int32.
static bool unitMagnitude(const Mpu6050Raw &s)
{
    const int32_t m2 = (int32_t)s.ay * s.ay + (int32_t)s.az * s.az;
    const int32_t lo = (int32_t)(16384 - 4) * (16384 - 4), hi = (int32_t)(16384 + 4) * (16384 + 4);
    return m2 >= lo && m2 <= hi;
}

static void autoRun(const char *name, uint8_t dlpf, uint16_t ticks)
{
    drv_ok(imu.setDlpf(dlpf), "dlpf");
    drv_ok(imu.enableDataReadyInterrupt(MpuIntMode::AutoRead), "enable");
    uint16_t got = 0, bad = 0, other = 0;
    TCNT1 = 0;
    for (uint32_t guard = 0; TCNT1 < ticks && guard < 4000000UL; ++guard) {
        Mpu6050Raw s;
        const MpuStatus st = imu.pollSample(s);
        if (st == MpuStatus::Ok) {
            ++got;
            if (!unitMagnitude(s)) ++bad;
        } else if (st != MpuStatus::NoData) {
            ++other;
        }
    }
    drv_ok(imu.disableDataReadyInterrupt(), "disable");
    // Take the samples completed just before or during the disable (its
    // register writes take a while: at 8 kHz more than one may be queued).
    Mpu6050Raw s;
    while (imu.pollSample(s) == MpuStatus::Ok) {
        ++got;
        if (!unitMagnitude(s)) ++bad;
    }
    fw_puts("case=");
    fw_puts(name);
    drv_counters(imu);
    fw_kv("got", got);
    fw_kv("bad", bad);
    fw_kv("other", other);
    fw_newline();
}

int main()
{
    drv_start();
    Mpu6050Config c;
    c.dlpf = 0;
    c.sampleRateDivider = 0;   // 8 kHz
    c.gyroRange = MpuGyroRange::Dps2000;
    drv_ok(imu.begin(c), "begin");
    Mpu6050Raw s;
    for (uint16_t i = 0; i < 300; ++i) {
        drv_ok(imu.readSample(s), "read");
        fw_puts("b");
        fw_kv("ay", s.ay);
        fw_kv("az", s.az);
        fw_kv("gx", s.gx);
        fw_newline();
    }
    autoRun("auto1k", 1, 12500);   // 200 ms at 1 kHz
    autoRun("auto8k", 0, 3125);    // 50 ms at 8 kHz
    fw_puts("done=1");
    fw_newline();
    fw_stop();
}
