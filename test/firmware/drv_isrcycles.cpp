// Cycles of the TWI interrupt handler per 14-byte read, measured with
// `mpusim --profile --profile-window 3:4` (test/driver/test_isrcycles.py,
// test/bench/bench_extra.py). The main loop brackets
// each read with markers 1 / 2 (blocking readSample) or 3 / 4 (non-blocking
// start, then twiResult() polled).
#include <avr/interrupt.h>

#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device imu;

int main()
{
    fw_uart_begin(1000000);
    sei();
    const MpuStatus st = imu.begin();
    fw_puts("begin=");
    fw_puts_P(mpuStatusName(st));
    fw_newline();
    if (st != MpuStatus::Ok) fw_stop();
    Mpu6050Raw s;
    uint16_t okCount = 0;
    for (uint8_t i = 0; i < 50; ++i) {
        fw_mark(1);
        const MpuStatus r = imu.readSample(s);
        fw_mark(2);
        if (r == MpuStatus::Ok) ++okCount;
    }
    uint8_t b[14];
    for (uint8_t i = 0; i < 50; ++i) {
        fw_mark(3);
        TwiStatus t = twiStartRead(MPU6050_ADDRESS_AD0_LOW, MPU6050_REG_ACCEL_XOUT_H, b, 14);
        for (uint16_t n = 0; n < 10000 && t == TwiStatus::Ok && twiBusy(); ++n) {
        }
        fw_mark(4);
        if (t == TwiStatus::Ok && twiResult() == TwiStatus::Ok) ++okCount;
    }
    fw_kv("ok", okCount);
    fw_newline();
    fw_stop();
}
