// MPU6050Gravity told the INT wire is not there: cfg.sensor.intPin = 0 (no
// AVR interrupt armed, no handler needed), 1 kHz, in burst mode and then in
// FIFO mode, 1 s after each begin(). One line per mode:
//   mode=burst|fifo begin=STATUS samples= state= polled= noint= stale=
//   dropped= flagged= (results with MG_NO_INT) bad= (results with an MG_BAD
//   flag, from 100 ms after begin() on)
// then done=1. Run by test/pipeline/test_pin3.py.
#include <avr/interrupt.h>

#include "MPU6050Gravity.h"
#include "drv_check.h"
#include "fw_support.h"
#include "pipeline_io.h"

static MPU6050Gravity imu;

static void runMode(const char *name, bool fifo)
{
    PipelineConfig cfg;
    cfg.sensor.sampleRateDivider = 0;   // 1 kHz
    cfg.sensor.intPin = 0;
    cfg.useFifo = fifo;
    fw_puts("mode=");
    fw_puts(name);
    const MpuStatus st = imu.begin(cfg);
    drv_kv("begin", st);
    uint16_t flagged = 0, bad = 0;
    const uint32_t start = fw_millis();
    while (st == MpuStatus::Ok && fw_millis() - start < 1000) {
        if (!imu.update()) continue;
        const uint16_t f = imu.result().flags;
        if (f & MG_NO_INT) ++flagged;
        if ((f & MG_BAD) && fw_millis() - start >= 100) ++bad;
    }
    const PipelineFaults pf = imu.faults();
    fw_kv("samples", (int32_t)imu.processedSamples());
    fw_kv("state", (int32_t)imu.state());
    fw_kv("polled", pf.polled);
    fw_kv("noint", pf.noInt);
    fw_kv("stale", pf.stale);
    fw_kv("dropped", (int32_t)imu.droppedSamples());
    fw_kv("flagged", flagged);
    fw_kv("bad", bad);
    fw_newline();
}

int main()
{
    fw_uart_begin(1000000);
    fw_clock_begin();
    sei();
    runMode("burst", false);
    runMode("fifo", true);
    fw_line("done", 1);
    fw_stop();
}
