// MPU6050Device::startHealthRead() and healthReadResult(): the health
// check's WHO_AM_I and PWR_MGMT_1 on the interrupt-driven TWI.
//  1. Refusals: " before_begin=STATUS" (startHealthRead before begin()),
//     " none_started=STATUS" (healthReadResult with no read started),
//     " in_flight=STATUS" (a second start while one runs).
//  2. AutoRead at 1 kHz: 200 times, take a sample, wait k x 16 us (k = 0..39
//     in turn) and start the health read, then call pollSample() (which
//     takes samples and counts the time-out) until healthReadResult() is
//     not Busy. The reads end within the wait of some k and overlap the
//     next data-ready pulse for others: that pulse's burst must follow them,
//     not be counted an overrun. A wait that reaches the next pulse finds
//     its burst on the bus: Busy, counted apart. Prints " results_ok=
//     wrong= overlapped=" (pulses during the reads) " busy=" and the
//     counters.
//  2b. abortRead() while they run: " aborted=STATUS after_abort=STATUS".
//  3. The part gone (the scenario's 'absent' window from 1.0 s): health
//     reads until one fails: " absent=STATUS", then " after_absent=STATUS"
//     (the failure is reported once: NoData next).
// "done=1" last.
#include <avr/interrupt.h>
#include <avr/io.h>

#include "drv_check.h"
#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device imu;
MPU6050_DATA_READY_ISR(imu)

// pollSample() until a sample comes (bounded by Timer1: 50 ms).
static bool takeSample()
{
    Mpu6050Raw s;
    const uint16_t t0 = TCNT1;
    while ((uint16_t)(TCNT1 - t0) < 3125u) {
        if (imu.pollSample(s) == MpuStatus::Ok) return true;
    }
    return false;
}

// healthReadResult() until it is not Busy, taking samples meanwhile.
static MpuStatus waitHealth(uint8_t &id, uint8_t &pm)
{
    Mpu6050Raw s;
    for (;;) {
        const MpuStatus st = imu.healthReadResult(id, pm);
        if (st != MpuStatus::Busy) return st;
        (void)imu.pollSample(s);
    }
}

int main()
{
    drv_start();

    uint8_t id = 0, pm = 0;
    drv_kv("before_begin", imu.startHealthRead());
    drv_ok(imu.begin(drv_config_1khz()), "begin");
    drv_kv("none_started", imu.healthReadResult(id, pm));
    drv_ok(imu.enableDataReadyInterrupt(MpuIntMode::AutoRead), "auto_read");

    // 2. 200 health reads at every offset from a sample taken.
    uint16_t ok = 0, wrong = 0, overlapped = 0, busy = 0;
    for (uint16_t n = 0; n < 200; ++n) {
        if (!takeSample()) drv_fail("no_sample", MpuStatus::NoData);
        while (imu.readPending()) {}
        const uint16_t t0 = TCNT1;
        while ((uint16_t)(TCNT1 - t0) < (uint16_t)(n % 40u)) {}
        const uint16_t pulses = imu.dataReadyCount();
        const MpuStatus started = imu.startHealthRead();
        if (n == 0) drv_kv("in_flight", imu.startHealthRead());
        if (started == MpuStatus::Busy) {
            ++busy;   // the wait reached the next pulse: its burst holds the bus
            continue;
        }
        if (started != MpuStatus::Ok) drv_fail("start", started);
        const MpuStatus st = waitHealth(id, pm);
        if (imu.dataReadyCount() != pulses) ++overlapped;
        if (st == MpuStatus::Ok && id == MPU6050_WHO_AM_I_GENUINE && pm == imu.expectedPwrMgmt1()) ++ok;
        else ++wrong;
    }
    // The last pulse's burst ends before the counters are read.
    takeSample();
    while (imu.readPending()) {}
    fw_kv("results_ok", ok);
    fw_kv("wrong", wrong);
    fw_kv("overlapped", overlapped);
    fw_kv("busy", busy);
    drv_counters(imu);
    fw_newline();

    // 2b. abortRead() while they run: their end is the abort's Timeout,
    // reported once by healthReadResult().
    if (!takeSample()) drv_fail("no_sample", MpuStatus::NoData);
    while (imu.readPending()) {}
    drv_ok(imu.startHealthRead(), "start_for_abort");
    imu.abortRead();
    drv_kv("aborted", imu.healthReadResult(id, pm));
    drv_kv("after_abort", imu.healthReadResult(id, pm));
    fw_newline();

    // 3. The part gone.
    MpuStatus st = MpuStatus::Ok;
    for (uint16_t tries = 0; tries < 2000 && st == MpuStatus::Ok; ++tries) {
        const uint16_t t0 = TCNT1;
        while ((uint16_t)(TCNT1 - t0) < 62u) {}   // 1 ms apart
        while (imu.readPending()) {
            Mpu6050Raw s;
            (void)imu.pollSample(s);
        }
        if (imu.startHealthRead() != MpuStatus::Ok) continue;
        st = waitHealth(id, pm);
    }
    drv_kv("absent", st);
    drv_kv("after_absent", imu.healthReadResult(id, pm));
    fw_newline();
    fw_line("done", 1);
    fw_stop();
}
