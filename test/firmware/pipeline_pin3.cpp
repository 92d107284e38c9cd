// MPU6050Gravity with the INT wire on Arduino pin 3: cfg.sensor.intPin = 3
// and the pin-3 handler from MPU6050_DATA_READY_ISR_PIN3(imu.device()).
// 1 kHz for 1 s after begin(); then one "name=VALUE" line each:
//   begin, samples, state (1 Running, 2 Polled), polled, noint, dropped,
//   stale; done=1 last. test/pipeline/test_pin3.py runs it with the part's
//   INT on PD3 and on PD2.
#include <avr/interrupt.h>

#include "MPU6050Gravity.h"
#include "drv_check.h"
#include "fw_support.h"
#include "pipeline_io.h"

static MPU6050Gravity imu;
MPU6050_DATA_READY_ISR_PIN3(imu.device())

int main()
{
    fw_uart_begin(1000000);
    fw_clock_begin();
    sei();

    PipelineConfig cfg;
    cfg.sensor.sampleRateDivider = 0;   // 1 kHz
    cfg.sensor.intPin = 3;
    drv_line("begin", imu.begin(cfg));
    const uint32_t start = fw_millis();
    while (fw_millis() - start < 1000) {
        if (!imu.update()) imu.sleepIdle();
    }
    const PipelineFaults f = imu.faults();
    fw_line("samples", (int32_t)imu.processedSamples());
    fw_line("state", (int32_t)imu.state());
    fw_line("polled", f.polled);
    fw_line("noint", f.noInt);
    fw_line("dropped", (int32_t)imu.droppedSamples());
    fw_line("stale", f.stale);
    fw_line("done", 1);
    fw_stop();
}
