// MPU6050Gravity::begin() and the sample rate the bus carries
// (BusTooSlow). Three configurations it must refuse, with nothing on the
// bus (GPIOR0 mark 1 after them: the test finds no TWI traffic before it):
//   slow_1k     100 kHz, DLPF 2, divider 0 (1 kHz)
//   slow_571    100 kHz, DLPF 0, divider 13 (8 kHz / 14)
//   fast_2667   400 kHz, DLPF 0, divider 2 (8 kHz / 3)
// then three at the edge it must take, each run for 1 s:
//   slow_533    100 kHz, DLPF 0, divider 14 (8 kHz / 15)
//   slow_500    100 kHz, DLPF 2, divider 1
//   fast_2000   400 kHz, DLPF 0, divider 3
// One line each: "<name> begin=STATUS" and, when it ran, " drdy= processed=
// dropped="; done=1 last. Run by test/pipeline/test_rates.py.
#include <avr/interrupt.h>

#include "MPU6050Gravity.h"
#include "drv_check.h"
#include "fw_support.h"
#include "pipeline_io.h"

static MPU6050Gravity imu;

static MpuStatus tryRate(const char *name, TwiClock bus, uint8_t dlpf, uint8_t divider, bool run)
{
    PipelineConfig cfg;
    cfg.sensor.busClock = bus;
    cfg.sensor.dlpf = dlpf;
    cfg.sensor.sampleRateDivider = divider;
    cfg.calibrationSamples = 64;
    fw_puts(name);
    const MpuStatus st = imu.begin(cfg);
    drv_kv("begin", st);
    if (st == MpuStatus::Ok && run) {
        const uint16_t pulses0 = imu.device().dataReadyCount();
        const uint32_t processed0 = imu.processedSamples();
        const uint32_t start = fw_millis();
        while (fw_millis() - start < 1000) {
            if (!imu.update()) imu.sleepIdle();
        }
        fw_kv("drdy", (uint16_t)(imu.device().dataReadyCount() - pulses0));
        fw_kv("processed", (int32_t)(imu.processedSamples() - processed0));
        fw_kv("dropped", (int32_t)imu.droppedSamples());
    }
    fw_newline();
    return st;
}

int main()
{
    fw_uart_begin(1000000);
    fw_clock_begin();
    sei();
    tryRate("slow_1k", TwiClock::Standard100kHz, 2, 0, false);
    tryRate("slow_571", TwiClock::Standard100kHz, 0, 13, false);
    tryRate("fast_2667", TwiClock::Fast400kHz, 0, 2, false);
    fw_mark(1);
    tryRate("slow_533", TwiClock::Standard100kHz, 0, 14, true);
    tryRate("slow_500", TwiClock::Standard100kHz, 2, 1, true);
    tryRate("fast_2000", TwiClock::Fast400kHz, 0, 3, true);
    fw_line("done", 1);
    fw_stop();
}
