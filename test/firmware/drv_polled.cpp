// MPU6050Device::startPolledRead(): AutoRead without the data-ready pulse.
//  1. Refusals: before begin() (NotReady), with the interrupt off and in
//     CountOnly mode (BadArgument: the queue is AutoRead's), and while a
//     poll is in flight (Busy): " refuse_<case>=STATUS".
//  2. Polled at 1 kHz for 200 ms (Timer1 window), no pulse wired: start a
//     poll whenever none is in flight, take samples with pollSample().
//     Prints the counters and then " p ay= az=" for each of the first 200
//     samples taken (kept in RAM: printing must not slow the polls).
//  2b. A FIFO overflow seen by a poll is kept: " oflow_before=0|1" (before
//     the FIFO runs), then the FIFO (accel + gyro) fills and overflows
//     while the polls go on for 150 ms, is stopped, 10 ms more of polls
//     clear INT_STATUS, and " oflow_kept=0|1" is readFifoOverflow() then.
//  3. The part gone (the scenario's 'absent' window from 1.0 s): polls go
//     on until pollSample() reports an error (" absent_err=STATUS"), and
//     for 100 ms more; " absent_reported=N absent_errors=N": the errors
//     pollSample() reported and errorCount()'s rise (each failed poll
//     reported once); then until 20 samples come again after the window
//     (" back=N"), each within 2 s of Timer1 (a guard, not a measure).
#include <avr/interrupt.h>

#include "drv_check.h"
#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device imu;
MPU6050_DATA_READY_ISR(imu)

static const uint16_t kKeep = 200;
static int16_t g_ay[kKeep], g_az[kKeep];

// One step of the polling loop: the queue, then a poll when none is in
// flight. In that order: a poll started before the last one's outcome is
// taken could replace a failure not yet reported (one error slot).
// Ok with a sample, NoData, or the error reported.
static MpuStatus step(Mpu6050Raw &s)
{
    const MpuStatus got = imu.pollSample(s);
    if (got != MpuStatus::NoData) return got;
    if (!imu.readPending()) {
        const MpuStatus st = imu.startPolledRead();
        if (st != MpuStatus::Ok) return st;
    }
    return MpuStatus::NoData;
}

int main()
{
    drv_start();

    drv_kv("refuse_before_begin", imu.startPolledRead());
    Mpu6050Config c = drv_config_1khz();
    c.gyroRange = MpuGyroRange::Dps2000;
    drv_ok(imu.begin(c), "begin");
    drv_kv("refuse_interrupt_off", imu.startPolledRead());
    drv_ok(imu.enableDataReadyInterrupt(MpuIntMode::CountOnly), "count_only");
    drv_kv("refuse_count_only", imu.startPolledRead());
    drv_ok(imu.enableDataReadyInterrupt(MpuIntMode::AutoRead), "auto_read");
    drv_kv("first", imu.startPolledRead());
    drv_kv("refuse_in_flight", imu.startPolledRead());
    fw_newline();

    // 2. 200 ms of polling.
    uint16_t got = 0, other = 0;
    Mpu6050Raw s;
    TCNT1 = 0;
    while (TCNT1 < 12500) {   // 200 ms
        const MpuStatus st = step(s);
        if (st == MpuStatus::Ok) {
            if (got < kKeep) {
                g_ay[got] = s.ay;
                g_az[got] = s.az;
            }
            ++got;
        } else if (st != MpuStatus::NoData) {
            ++other;
        }
    }
    fw_puts("case=polled");
    drv_counters(imu);
    fw_kv("got", got);
    fw_kv("other", other);
    fw_newline();
    for (uint16_t i = 0; i < kKeep && i < got; ++i) {
        fw_puts("p");
        fw_kv("ay", g_ay[i]);
        fw_kv("az", g_az[i]);
        fw_newline();
    }

    // 2b. The FIFO overflow flag, seen by a poll, kept.
    bool flag = true;
    drv_ok(imu.readFifoOverflow(flag), "oflow_before");
    fw_kv("oflow_before", flag);
    drv_ok(imu.fifoBegin(MPU6050_FIFO_ACCEL | MPU6050_FIFO_GYRO), "fifo_begin");
    TCNT1 = 0;
    while (TCNT1 < 9375) step(s);   // 150 ms: 85 frames fill it
    drv_ok(imu.fifoStop(), "fifo_stop");
    TCNT1 = 0;
    while (TCNT1 < 625) step(s);    // 10 ms
    while (imu.readPending()) {}
    flag = false;
    drv_ok(imu.readFifoOverflow(flag), "oflow_kept");
    fw_kv("oflow_kept", flag);
    fw_newline();

    // 3. The part disappears, then comes back.
    MpuStatus err = MpuStatus::Ok;
    const uint16_t errors0 = imu.errorCount();
    uint16_t reported = 0;
    for (uint8_t ms = 0; ms < 125 && err == MpuStatus::Ok; ++ms) {   // 125 x 16 ms = 2 s
        TCNT1 = 0;
        while (TCNT1 < 1000) {
            const MpuStatus st = step(s);
            if (st != MpuStatus::Ok && st != MpuStatus::NoData) {
                err = st;
                ++reported;
                break;
            }
        }
    }
    TCNT1 = 0;
    while (TCNT1 < 6250) {   // 100 ms more, still inside the window
        const MpuStatus st = step(s);
        if (st != MpuStatus::Ok && st != MpuStatus::NoData) ++reported;
    }
    while (imu.readPending()) {}
    Mpu6050Raw last;
    const MpuStatus tail = imu.pollSample(last);   // a failure that ended after the loop
    if (tail != MpuStatus::Ok && tail != MpuStatus::NoData) ++reported;
    drv_kv("absent_err", err);
    fw_kv("absent_reported", reported);
    fw_kv("absent_errors", (uint16_t)(imu.errorCount() - errors0));
    uint16_t back = 0;
    for (uint8_t ms = 0; ms < 125 && back < 20; ++ms) {
        TCNT1 = 0;
        while (TCNT1 < 1000 && back < 20) {
            if (step(s) == MpuStatus::Ok) ++back;
        }
    }
    fw_kv("back", back);
    fw_newline();
    fw_puts("done=1");
    fw_newline();
    fw_stop();
}
