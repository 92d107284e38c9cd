// MPU6050Gravity before a successful begin(): the object starts with every
// byte zero (it needs no initial data in flash), and that state must read
// as "no attitude yet". Also a begin() that fails (no part at 0x69), then a
// good one, and the first results after it. One "name=VALUE" line per
// check.
#include <avr/interrupt.h>
#include <util/delay.h>

#include "MPU6050Gravity.h"
#include "fw_support.h"
#include "pipeline_io.h"

static MPU6050Gravity imu;
static MPU6050Gravity absent;

static void num(const char *key, int32_t v)
{
    fw_puts(key);
    fw_putc('=');
    fw_put_i32(v);
    fw_newline();
}

static void report(const char *tag, MPU6050Gravity &p)
{
    fw_puts(tag);
    num("_update", p.update());
    const MotionResult r = p.result();
    fw_puts(tag);
    num("_initialising", (r.flags & MG_INITIALISING) != 0);
    fw_puts(tag);
    num("_state", (uint8_t)p.state());
    fw_puts(tag);
    num("_exact", p.mode() == GcMode::Exact);
    fw_puts(tag);
    num("_est_initialising", (p.estimator().flags() & EST_INITIALISING) != 0);
    fw_puts(tag);
    num("_poll_timeout", p.device().pollTimeout());
    fw_puts(tag);
    num("_processed", (int32_t)p.processedSamples());
}

int main()
{
    fw_uart_begin(1000000);
    fw_clock_begin();
    sei();
    report("fresh", imu);

    PipelineConfig at69;
    at69.sensor.address = MPU6050_ADDRESS_AD0_HIGH;
    fw_puts("absent_begin=");
    fw_puts_P(mpuStatusName(absent.begin(at69)));
    fw_newline();
    report("absent", absent);

    fw_puts("begin=");
    fw_puts_P(mpuStatusName(imu.begin()));
    fw_newline();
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
    num("results", results);
    num("first_initialising", (first & MG_INITIALISING) != 0);
    num("later_initialising", (later & MG_INITIALISING) != 0);
    num("later_bad", (later & MG_BAD) != 0);
    num("running_state", (uint8_t)imu.state());
    num("done", 1);
    fw_stop();
}
