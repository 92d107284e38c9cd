// MPU6050Gravity with cfg.sensor.intPin = 3 but no pin-3 handler in the
// program (no MPU6050_DATA_READY_ISR_PIN3): begin() must refuse with
// NoHandler instead of arming an interrupt whose first edge would reset the
// board, and nothing may run after it. Prints "begin=STATUS", then
// "updates=N" (update() calls that returned true in 100 ms: 0) and
// "state=N" (0, Idle); done=1 last. Run by test/pipeline/test_pin3.py.
#include <avr/interrupt.h>

#include "MPU6050Gravity.h"
#include "drv_check.h"
#include "fw_support.h"
#include "pipeline_io.h"

static MPU6050Gravity imu;

int main()
{
    fw_uart_begin(1000000);
    fw_clock_begin();
    sei();

    PipelineConfig cfg;
    cfg.sensor.sampleRateDivider = 0;
    cfg.sensor.intPin = 3;
    drv_line("begin", imu.begin(cfg));
    uint16_t updates = 0;
    const uint32_t start = fw_millis();
    while (fw_millis() - start < 100) {
        if (imu.update()) ++updates;
    }
    fw_line("updates", updates);
    fw_line("state", (int32_t)imu.state());
    fw_line("done", 1);
    fw_stop();
}
