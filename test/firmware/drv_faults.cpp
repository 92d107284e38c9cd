// Bus faults injected by the scenario (nack_data / absent windows).
// Phase 1: a blocking readSample() every 10 ms for 100 reads; each change of
//   status is marked (GPIOR0 = 0x10 + status code) and printed
//   " i=N st=NAME".
// Phase 2: AutoRead for 50 Timer1 windows of 10 ms, pollSample() in the
//   main loop: " auto drdy= completed= overrun= errors= reported= other= got="
//   where reported counts DataNack results returned by pollSample().
#include <avr/interrupt.h>

#include "drv_check.h"
#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device imu;
MPU6050_DATA_READY_ISR(imu)

static void wait10ms()
{
    TCNT1 = 0;
    for (uint32_t g = 0; TCNT1 < 625u && g < 1000000UL; ++g) {
    }
}

int main()
{
    drv_start();
    MpuStatus st = imu.begin();   // 100 Hz
    fw_puts("begin=");
    fw_puts_P(mpuStatusName(st));
    fw_newline();
    if (st != MpuStatus::Ok) fw_stop();
    fw_kv("DataNack", (uint8_t)MpuStatus::DataNack);
    fw_kv("NoAck", (uint8_t)MpuStatus::NoAck);
    fw_kv("Ok", (uint8_t)MpuStatus::Ok);
    fw_newline();
    MpuStatus prev = MpuStatus::Ok;
    fw_mark(0x10);
    for (uint8_t i = 0; i < 100; ++i) {
        Mpu6050Raw s;
        st = imu.readSample(s);
        if (st != prev) {
            fw_mark((uint8_t)(0x10 + (uint8_t)st));
            fw_kv("i", i);
            fw_puts(" st=");
            fw_puts_P(mpuStatusName(st));
            fw_newline();
            prev = st;
        }
        wait10ms();
    }
    fw_mark(0x20);
    st = imu.enableDataReadyInterrupt(MpuIntMode::AutoRead);
    uint16_t reported = 0, other = 0, got = 0;
    for (uint8_t w = 0; w < 50; ++w) {
        TCNT1 = 0;
        for (uint32_t g = 0; TCNT1 < 625u && g < 1000000UL; ++g) {
            Mpu6050Raw s;
            const MpuStatus p = imu.pollSample(s);
            if (p == MpuStatus::Ok) {
                ++got;
            } else if (p == MpuStatus::DataNack) {
                ++reported;
            } else if (p != MpuStatus::NoData) {
                ++other;
            }
        }
    }
    imu.disableDataReadyInterrupt();
    fw_mark(0x21);
    fw_puts("auto");
    drv_counters(imu);
    fw_kv("reported", reported);
    fw_kv("other", other);
    fw_kv("got", got);
    fw_newline();
    fw_puts("done=1");
    fw_newline();
    fw_stop();
}
