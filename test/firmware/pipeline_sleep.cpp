// MPU6050Gravity::sleepIdle() at 1 kHz: does a sketch that sleeps with it
// wake for every sample, and at once? Three phases, each bracketed by GPIOR0
// marks that test/pipeline/test_sleep_wake.py reads (mpusim --markers):
//  A. the plain loop (update(), else sleepIdle()): 0x30 at every sample
//     taken; the test checks the spacing of those marks;
//  B. a read that has just ended (the sample queued, not yet taken) when
//     sleepIdle() is called: 0x31 before, 0x32 after; it must not sleep,
//     and the next update() must take the sample. This is the window that
//     checking readPending() and then sleeping leaves open;
//  C. a read that has just started (INT0 began the burst) when sleepIdle()
//     is called: 0x33 before, 0x34 after; it must sleep through the read's
//     own TWI interrupts and return once the sample is there, so the next
//     update() takes it.
// One "name=VALUE" line per result; "done=1" last.
#include <avr/interrupt.h>

#include "MPU6050Gravity.h"
#include "drv_check.h"
#include "fw_support.h"
#include "pipeline_io.h"

static MPU6050Gravity imu;

static const uint16_t kPhaseSamples = 200;

// Call update() until it takes a sample (bounded: a run that stops taking
// samples reports it instead of hanging).
static bool takeOne()
{
    for (uint16_t i = 0; i < 60000u; ++i) {
        if (imu.update()) return true;
    }
    return false;
}

// Phases B and C: kPhaseSamples times, take a sample, wait for the next
// pulse to start a read (B: and for the read to end, its sample queued),
// then sleepIdle() between the marks `mark` and mark + 1; then update()
// must take the sample. Prints <tag>_taken and <tag>_missed.
static void sleepPhase(const char *tag, uint8_t mark, bool readEnded)
{
    uint16_t taken = 0, missed = 0;
    for (uint16_t n = 0; n < kPhaseSamples; ++n) {
        if (!takeOne()) break;
        while (!imu.device().readPending()) {}
        if (readEnded) {
            while (imu.device().readPending()) {}
        }
        fw_mark(mark);
        imu.sleepIdle();
        fw_mark((uint8_t)(mark + 1));
        if (imu.update()) ++taken;
        else ++missed;
    }
    fw_puts(tag);
    fw_line("_taken", taken);
    fw_puts(tag);
    fw_line("_missed", missed);
}

int main()
{
    fw_uart_begin(1000000);
    fw_clock_begin();
    sei();

    PipelineConfig cfg;
    cfg.sensor.sampleRateDivider = 0;   // 1 kHz (DLPF 3)
    drv_line("begin", imu.begin(cfg));

    // A. The loop a sleeping sketch runs.
    uint16_t taken = 0;
    while (taken < kPhaseSamples) {
        if (imu.update()) {
            fw_mark(0x30);
            ++taken;
        } else {
            imu.sleepIdle();
        }
    }
    fw_line("a_taken", taken);

    sleepPhase("b", 0x31, true);    // B. the read ends between update() and sleepIdle()
    sleepPhase("c", 0x33, false);   // C. sleepIdle() while the read is on the bus

    const PipelineFaults &f = imu.faults();
    fw_line("dropped", (int32_t)imu.droppedSamples());
    fw_line("bus_errors", f.busErrors);
    fw_line("done", 1);
    fw_stop();
}
