// Data-ready interrupt rate for several DLPF / SMPLRT_DIV settings.
// For each: " dlpf=D div=N period_us=P count=C window_ticks=W eicra=E" where
// C is the number of INT0 (data-ready) interrupts counted in a window of W
// Timer1 ticks of 16 us (prescaler 256: 31250 ticks = 0.5 s).
#include <avr/interrupt.h>

#include "drv_check.h"
#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device imu;
MPU6050_DATA_READY_ISR(imu)

static const uint16_t kWindowTicks = 31250;   // 0.5 s at 16 us per tick

static void measure(uint8_t dlpf, uint8_t div)
{
    MpuStatus st = imu.setDlpf(dlpf);
    if (st == MpuStatus::Ok) st = imu.setSampleRateDivider(div);
    if (st == MpuStatus::Ok) st = imu.enableDataReadyInterrupt(MpuIntMode::CountOnly);
    if (st != MpuStatus::Ok) drv_fail("config", st);
    // Let the new rate settle for one old period at most (10 ms covers all).
    TCCR1A = 0;
    TCCR1B = _BV(CS12);
    TCNT1 = 0;
    while (TCNT1 < 625u) {
    }
    cli();
    TCNT1 = 0;
    const uint16_t c0 = imu.dataReadyCount();
    sei();
    // TCNT1 counts up by hardware; the loop bound is only a guard.
    for (uint32_t guard = 0; TCNT1 < kWindowTicks && guard < 4000000UL; ++guard) {
    }
    cli();
    const uint16_t ticks = TCNT1;
    const uint16_t c1 = imu.dataReadyCount();
    sei();
    fw_kv("dlpf", dlpf);
    fw_kv("div", div);
    fw_kv("period_us", (int32_t)imu.samplePeriod_us());
    fw_kv("count", (uint16_t)(c1 - c0));
    fw_kv("window_ticks", ticks);
    fw_kv("eicra", EICRA);
    fw_kv("eimsk", EIMSK);
    fw_newline();
    st = imu.disableDataReadyInterrupt();
    if (st != MpuStatus::Ok) drv_fail("disable", st);
}

int main()
{
    fw_uart_begin(1000000);
    sei();
    const MpuStatus st = imu.begin();
    if (st != MpuStatus::Ok) drv_fail("begin", st);
    measure(1, 0);
    measure(1, 9);
    measure(0, 7);
    measure(0, 0);
    measure(3, 4);
    measure(6, 99);
    fw_puts("done=1");
    fw_newline();
    fw_stop();
}
