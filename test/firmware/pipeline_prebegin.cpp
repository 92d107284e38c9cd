// MPU6050Gravity before a successful begin(): the object starts with every
// byte zero (it needs no initial data in flash), and that state must read
// as "no attitude yet". Also a begin() that fails (no part at 0x69), then a
// good one, and the first results after it. One "name=VALUE" line per
// check.
#include <avr/interrupt.h>
#include <util/delay.h>

#include "MPU6050Gravity.h"
#include "drv_check.h"
#include "fw_support.h"
#include "pipeline_io.h"

static MPU6050Gravity imu;
static MPU6050Gravity absent;

static void report(const char *tag, MPU6050Gravity &p)
{
    // Not begun: sleepIdle() returns at once (GPIOR0 brackets it: the test
    // reads the cycles between the two marks).
    fw_mark(0x10);
    p.sleepIdle();
    fw_mark(0x11);
    fw_puts(tag);
    fw_line("_update", p.update());
    const MotionResult r = p.result();
    fw_puts(tag);
    fw_line("_initialising", (r.flags & MG_INITIALISING) != 0);
    fw_puts(tag);
    fw_line("_state", (uint8_t)p.state());
    fw_puts(tag);
    fw_line("_exact", p.mode() == GcMode::Exact);
    fw_puts(tag);
    fw_line("_est_initialising", (p.estimator().flags() & EST_INITIALISING) != 0);
    fw_puts(tag);
    fw_line("_poll_timeout", p.device().pollTimeout());
    fw_puts(tag);
    fw_line("_processed", (int32_t)p.processedSamples());
}

int main()
{
    fw_uart_begin(1000000);
    fw_clock_begin();
    sei();
    report("fresh", imu);

    PipelineConfig at69;
    at69.sensor.address = MPU6050_ADDRESS_AD0_HIGH;
    drv_line("absent_begin", absent.begin(at69));
    report("absent", absent);

    drv_line("begin", imu.begin());
    // The first result after begin() says the attitude is new; results
    // after the estimator's first sample do not.
    uint16_t first = 0, later = 0, results = 0;
    for (uint16_t i = 0; i < 20000 && results < 20; ++i) {
        if (!imu.update()) continue;
        const uint16_t f = imu.result().flags;
        if (results == 0) first = f;
        else later |= f;
        ++results;
    }
    fw_line("results", results);
    fw_line("first_initialising", (first & MG_INITIALISING) != 0);
    fw_line("later_initialising", (later & MG_INITIALISING) != 0);
    fw_line("later_bad", (later & MG_BAD) != 0);
    fw_line("running_state", (uint8_t)imu.state());
    fw_line("done", 1);
    fw_stop();
}
