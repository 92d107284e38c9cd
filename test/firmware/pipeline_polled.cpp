// MPU6050Gravity without the INT wire at 1 kHz: how much of the CPU does the
// sketch keep while every sample is polled over the bus? The loop is the
// shape of a busy sketch: update(), then 1,000 cycles of its own work
// (_delay_loop_2), again and again for 2 s after a 0.5 s settling time.
// test/pipeline/test_polled.py runs it with and without the pulse.
// Prints one "name=VALUE" line each:
//   begin      MpuStatus of begin()
//   units      1,000-cycle work units the loop got done in the 2 s
//   samples    samples processed in the 2 s
//   polled     of those, polled (faults().polled over the window)
//   max_false_us  the longest update() call that returned false (micros():
//              0.5 us resolution), interrupts that came during it included
//   state      PipelineState at the end (1 Running, 2 Polled)
//   dropped, stale, repeats, errors (faults().busErrors), noint (pulse
//              found missing)  over the window
//   done=1 last.
#include <avr/interrupt.h>
#include <util/delay_basic.h>

#include "MPU6050Gravity.h"
#include "drv_check.h"
#include "fw_support.h"
#include "pipeline_io.h"

extern "C" unsigned long micros(void);   // pipeline_io.cpp: the clock the library takes

static MPU6050Gravity imu;

int main()
{
    fw_uart_begin(1000000);
    fw_clock_begin();
    sei();

    PipelineConfig cfg;
    cfg.sensor.sampleRateDivider = 0;   // 1 kHz (DLPF 2)
    drv_line("begin", imu.begin(cfg));

    const uint32_t settle = fw_millis();
    while (fw_millis() - settle < 500) imu.update();

    const uint32_t samples0 = imu.processedSamples();
    const uint32_t dropped0 = imu.droppedSamples();
    const PipelineFaults f0 = imu.faults();
    uint32_t units = 0, maxFalse = 0;
    const uint32_t start = fw_millis();
    while (fw_millis() - start < 2000) {
        const uint32_t a = micros();
        const bool r = imu.update();
        const uint32_t d = micros() - a;
        if (!r && d > maxFalse) maxFalse = d;
        _delay_loop_2(250);   // 4 cycles a count: the sketch's own 1,000 cycles
        ++units;
    }
    const PipelineFaults f1 = imu.faults();
    fw_line("units", (int32_t)units);
    fw_line("samples", (int32_t)(imu.processedSamples() - samples0));
    fw_line("polled", (uint16_t)(f1.polled - f0.polled));
    fw_line("max_false_us", (int32_t)maxFalse);
    fw_line("state", (int32_t)imu.state());
    fw_line("dropped", (int32_t)(imu.droppedSamples() - dropped0));
    fw_line("stale", (uint16_t)(f1.stale - f0.stale));
    fw_line("repeats", (uint16_t)(f1.repeats - f0.repeats));
    fw_line("errors", (uint16_t)(f1.busErrors - f0.busErrors));
    fw_line("noint", (uint16_t)(f1.noInt - f0.noInt));
    fw_line("done", 1);
    fw_stop();
}
