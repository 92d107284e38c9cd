// The per-sample pipeline (see pipeline.h).
#include "pipeline.h"

#include <avr/interrupt.h>
#include <avr/pgmspace.h>
#include <avr/sleep.h>
#include <util/atomic.h>
#include <stddef.h>
#include <string.h>

// Arduino's micros() (wiring.c, always linked in a sketch: its init() lives
// in the same file). A weak reference: a bare-metal program without one
// links, and the pipeline then has no clock unless PipelineConfig gives one.
extern "C" unsigned long micros(void) __attribute__((weak));

MPU6050Gravity *MPU6050Gravity::active_ = nullptr;

namespace {
uint32_t mulHi32(uint32_t a, uint32_t b);
}

int32_t MPU6050Gravity::countsToMg(int32_t counts, uint8_t shift)
{
    // counts * 1000 / 2^shift = counts * k / 2^16 with k = 1000 * 2^(16 -
    // shift) (4000 at 16384 LSB/g, 32000 at 2048), rounded half away from
    // zero. With |counts| = h 2^16 + l: floor((|counts| k + 2^15) / 2^16) =
    // h k + floor((l k + 2^15) / 2^16), two exact 16 x 16-bit products
    // (l k + 2^15 < 2^16 32000 + 2^15 < 2^32; h k < 2^15 32000 < 2^31).
    // result() converts six values per call: the 32-bit multiply and a
    // variable shift of the former form cost about 210 cycles each.
    const uint32_t mag = counts >= 0 ? (uint32_t)counts : 0u - (uint32_t)counts;
    const uint16_t k = (uint16_t)(4000u << (uint8_t)(14u - shift));
    const uint32_t q = fxMulUU((uint16_t)(mag >> 16), k) + ((fxMulUU((uint16_t)mag, k) + 32768u) >> 16);
    return counts >= 0 ? (int32_t)q : -(int32_t)q;
}

int32_t MPU6050Gravity::umToMm(int32_t um)
{
    // n / 1000 = (n * 0x10624DD3) >> 38, exact for every 32-bit n
    // (0x10624DD3 = ceil(2^38 / 1000); the error term stays below 2^-6).
    // n = |um| + 500 <= 2^31 + 500: rounded half away from zero.
    // The product's upper word is below 2^28, so >> 6 is (<< 2) >> 8: two
    // bit shifts and a byte move, not a six-step shift loop.
    const uint32_t mag = (um >= 0 ? (uint32_t)um : 0u - (uint32_t)um) + 500u;
    const int32_t q = (int32_t)((mulHi32(mag, 0x10624DD3u) << 2) >> 8);
    return um >= 0 ? q : -q;
}

// Written with interrupts off: the pin's handler reads the pointer, and
// with MPU6050_ATTACH_INTERRUPT the sketch may unmask the pin before
// begin() (two byte stores on the AVR).
void MPU6050Gravity::activate(MPU6050Gravity &self)
{
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { active_ = &self; }
}

namespace {

uint16_t lsbPerG(MpuAccelRange r)
{
    // ACCEL_CONFIG.AFS_SEL in bits 4:3: 16384 >> AFS_SEL (PS 6.2).
    return (uint16_t)(16384u >> ((uint8_t)r >> 3));
}

// GYRO_CONFIG.FS_SEL: 131, 65.5, 32.8, 16.4 LSB per deg/s (PS 6.1), x10.
// A table in flash indexed by FS_SEL: a switch on the range's bit patterns
// (0x00, 0x08, 0x10, 0x18) became a 17-entry lookup table in RAM.
const uint16_t kGyroLsbX10[4] PROGMEM = {1310, 655, 328, 164};

uint16_t gyroLsbX10(MpuGyroRange r)
{
    return pgm_read_word(&kGyroLsbX10[((uint8_t)r >> 3) & 3u]);
}

// High 32 bits of a * b from four 16 x 16 products (the MUL instruction:
// avr-gcc's 64-bit product would be a library call of several hundred cycles).
uint32_t mulHi32(uint32_t a, uint32_t b)
{
    // The four 16 x 16-bit products inline (fxMulUU): libgcc's calls cost
    // about 200 cycles a conversion.
    const uint16_t al = (uint16_t)a, ah = (uint16_t)(a >> 16);
    const uint16_t bl = (uint16_t)b, bh = (uint16_t)(b >> 16);
    const uint32_t mid = fxMulUU(ah, bl) + (fxMulUU(al, bl) >> 16);
    const uint32_t mid2 = fxMulUU(al, bh) + (mid & 0xFFFFu);
    return fxMulUU(ah, bh) + (mid >> 16) + (mid2 >> 16);
}

uint16_t estFlags(uint8_t f)
{
    // EST_* bits 0..5 are MG_* bits 0..5 (same meaning, same position).
    return (uint16_t)(f & 0x3F);
}

// Fault handling constants (pipeline.h). Counts of sample periods T.
const uint8_t kGapPeriods = 3;        // no sample for 3 T: probe the sensor
const uint8_t kPolledLostPeriods = 10;  // polled mode without a sample for 10 T: lost
const uint8_t kHealthSamples = 25;    // WHO_AM_I and PWR_MGMT_1 every 25 samples
const uint8_t kFreezeRepeats = 10;    // exact repeats in a row that make a freeze
const uint8_t kNoiseArm = 16;         // noisy still samples that arm the repeat rule
const uint8_t kSkipRestart = 25;      // skipped samples in a row that restart the attitude
const uint32_t kRetry_us = 10000;     // re-initialisation tries while lost
const uint32_t kWarmup_us = 30000;    // gyro start-up after waking (PS 6.1)
const uint8_t kLostRetryCalls = 64;   // no clock: re-init try every 64 update() calls
const uint8_t kBurstSkipCalls = 24;   // update() calls per burst that skip the clock (fast path)
const uint8_t kBridgeMax = 64;        // lost periods the integrator bridges (bridgeGap())

bool fullScale(int16_t v) { return v == INT16_MAX || v == INT16_MIN; }

// A bus failure (as opposed to a refused ID or a bad argument).
bool isBusError(MpuStatus st)
{
    return st == MpuStatus::NoAck || st == MpuStatus::DataNack || st == MpuStatus::BusError ||
           st == MpuStatus::Timeout || st == MpuStatus::Busy;
}

}  // namespace

MpuStatus MPU6050Gravity::selfTestHook(MPU6050Device &device, Mpu6050SelfTest &out)
{
    return device.selfTest(out);
}

MpuStatus MPU6050Gravity::beginWith(const PipelineConfig &config, FifoHook fifo, PaperSetup paper,
                                    SelfTestHook selfTest, Mpu6050SelfTest *selfTestOut, Activate activateHook)
{
    // The settings used after the first call, read before it: for begin()
    // the compiler then still knows them (the defaults) and leaves out what
    // they rule out (the EEPROM load, the FIFO checks); after a call it
    // would have to read them again.
    const bool useStored = config.useStoredCalibration;
    const uint16_t eepromAddress = config.eepromAddress;
    const uint16_t calibrationSamples = config.calibrationSamples;
    const bool calibrateAccel = config.calibrateAccel;
    const uint8_t stillDps = config.calibrationStill_dps;
    EstimatorSettings es = config.estimator;
    // Paper mode (any mode but Exact, as gcCompensate reads it) through the
    // hook; without one (begin()) it is not linked: Exact it is, the
    // default configuration's mode anyway.
    paperStep_ = nullptr;
    paperMode_ = false;
    if (paper && config.mode != GcMode::Exact) {
        paperMode_ = true;
        paper(*this);
    }
    muFromYaw_ = config.muFromYaw;
    fifo_ = config.useFifo ? fifo : nullptr;
    fifoFramesPerRead_ = config.fifoFramesPerRead;
    clock_us_ = config.clock_us;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        if (active_ == this) active_ = nullptr;
    }
    state_ = PipelineState::Idle;
    if (!clock_us_ && micros) clock_us_ = reinterpret_cast<uint32_t (*)()>(micros);
    haveClock_ = clock_us_ != nullptr;
    memset(&faults_, 0, sizeof faults_);
    noiseSeen_ = false;
    noiseCount_ = errorRun_ = repeatRun_ = skipRun_ = healthCount_ = lostCalls_ = 0;
    healthPending_ = false;
    restartPending_ = pendingSeen_ = false;
    yawOffset_ = 0;
    droppedBase_ = 0;
    fifoDropped_ = 0;
    bridge_ = heldSince_ = 0;
    fifoFill_ = fifoPos_ = 0;
    fifoIo_ = FifoIoNone;
    if (config.useFifo &&
        (config.fifoFramesPerRead == 0 || config.fifoFramesPerRead > MPU6050_PIPELINE_FIFO_FRAMES)) {
        return MpuStatus::BadArgument;
    }
    // A sample rate the bus cannot carry, refused before anything is
    // written: each sample's 14-byte burst (156 SCL periods with its 19
    // handlers: 445 us at 400 kHz, 1.6 ms at 100 kHz, test_bus_time) within
    // 90 % of a period (the part's clock may run 10 % fast, PS 6.6); FIFO
    // mode's 12-byte frames need about as much. Past it every other sample
    // or more was lost (counted: 2,502 of 5,004 at 1 kHz on a 100 kHz bus).
    // Period: 1 kHz, or 8 kHz with the DLPF off (CONFIG 0 or 7), over 1 +
    // SMPLRT_DIV (RM 4.2).
    {
        const uint8_t dlpf = config.sensor.dlpf;
        const uint16_t base_us = dlpf == 0 || dlpf == 7 ? 125u : 1000u;
        const uint32_t period = (uint32_t)base_us * (1u + config.sensor.sampleRateDivider);
        const uint16_t read_us = config.sensor.busClock == TwiClock::Fast400kHz ? 445u : 1600u;
        if (period - period / 10u < read_us) return MpuStatus::BusTooSlow;
    }
    MpuStatus st = device_.begin(config.sensor);
    if (st != MpuStatus::Ok) return st;
    // The self-test before the calibration: both want the part still, and
    // the test writes the sensor's settings back when it ends.
    if (selfTest && (st = selfTest(device_, *selfTestOut)) != MpuStatus::Ok) return st;

    Mpu6050Calibration cal;
    bool haveCal = false;
    if (useStored && loadCalibration(eepromAddress) == StoreStatus::Ok) {
        haveCal = true;
    }
    if (!haveCal && calibrationSamples) {
        // Auto: flat, on its side or upside down, the offset is taken
        // against 1 g on the axis that is up; tilted, not at all
        // (calibrationUp() None).
        st = device_.calibrate(calibrationSamples, cal, calibrateAccel ? MpuAxis::Auto : MpuAxis::ZPlus, stillDps);
        if (st != MpuStatus::Ok) return st;
        if (!calibrateAccel) {
            cal.accelOffset[0] = cal.accelOffset[1] = cal.accelOffset[2] = 0;
            device_.setCalibration(cal);
        }
    }

    lsbPerG_ = lsbPerG(device_.accelRange());
    accelShift_ = (uint8_t)(14u - ((uint8_t)device_.accelRange() >> 3));
    period_us_ = device_.samplePeriod_us();
    periodWhole_ms_ = (uint16_t)(period_us_ / 1000u);   // the divider's period: at most 256 ms
    periodRem_us_ = (uint16_t)(period_us_ % 1000u);
    // The fault rules' thresholds, once: a 32-bit product per update()
    // call cost about 90 cycles (libgcc's multiply).
    gap_us_ = (uint32_t)kGapPeriods * period_us_;
    polledLost_us_ = (uint32_t)kPolledLostPeriods * period_us_;
    twoPeriods_us_ = 2u * period_us_;
    // The health check between two bursts (AutoRead; the FIFO holds the
    // samples meanwhile in FIFO mode): the 14-byte burst is 156 SCL
    // periods, the health check's two reads 78, the handlers about 90 us,
    // within 90 % of a period (the part's clock may run 10 % fast, PS
    // 6.6): 0.68 ms at 400 kHz, off for periods under 0.75 ms (above 1.33
    // kHz, DLPF off); 2.43 ms at 100 kHz, off for periods under 2.7 ms
    // (500 Hz and above at the 1 kHz rate, 333 Hz keeps it). Where it ran
    // anyway each check's reads held the bus into the next pulse's burst,
    // and the pulse after found it busy: a sample dropped every 25 (the
    // load test's bus100 run, 500 Hz, fails so).
    {
        const uint16_t need_us = config.sensor.busClock == TwiClock::Fast400kHz ? 585u + 90u : 2340u + 90u;
        healthOff_ = !fifo_ && period_us_ - period_us_ / 10u < need_us;
    }
    es.samplePeriod_us = period_us_;
    es.accelLsbPerG = lsbPerG_;
    es.gyroLsbPerDps_x10 = gyroLsbX10(device_.gyroRange());
    if (estimator_.begin(es) != EstStatus::Ok) return MpuStatus::BadArgument;
    if (integrator_.begin(period_us_, lsbPerG_) != IntStatus::Ok) return MpuStatus::BadArgument;
    // The calibration already removes the gyro bias: the estimator tracks
    // what is left of it from zero.

    processed_ = 0;
    t_ms_ = 0;
    t_frac_us_ = 0;
    haveFeed_ = false;
    pendingFlags_ = MG_INITIALISING;
    activateHook(*this);   // the pulses go to this pipeline from now on
    st = startSampling();
    lastDropped_ = 0;
    if (st != MpuStatus::Ok) return st;
    // No INT wire (config.sensor.intPin 0): polled from the first sample.
    if (device_.intWired()) state_ = PipelineState::Running;
    else startPolling();
    const uint32_t now = now_us();
    lastSample_us_ = lastSlot_us_ = lastProbe_us_ = now;
    return st;
}

// The data-ready interrupt: AutoRead bursts, or in FIFO mode a pulse
// count and the FIFO (re)started, accel + gyro frames (RM 4.7).
MpuStatus MPU6050Gravity::startSampling()
{
    if (!fifo_) return device_.enableDataReadyInterrupt(MpuIntMode::AutoRead);
    fifoStatus_ = MpuStatus::Ok;
    fifo_(*this, FifoStart, 0);
    return fifoStatus_;
}

bool MPU6050Gravity::fifoHook(MPU6050Gravity &self, FifoOp op, uint32_t now)
{
    if (op == FifoStart) {
        self.fifoStatus_ = self.fifoStart();
        return self.fifoStatus_ == MpuStatus::Ok;
    }
    return self.fifoUpdate(now);
}

MpuStatus MPU6050Gravity::fifoStart()
{
    fifoFill_ = fifoPos_ = 0;
    fifoIo_ = FifoIoNone;
    // Pulses first, then the FIFO: every frame in it has a pulse counted.
    MpuStatus st = device_.enableDataReadyInterrupt(MpuIntMode::CountOnly);
    if (st != MpuStatus::Ok) return st;
    st = device_.fifoBegin(MPU6050_FIFO_ACCEL | MPU6050_FIFO_GYRO);
    fifoTaken_ = device_.dataReadyCount();
    return st;
}

uint32_t MPU6050Gravity::now_us() const
{
    return haveClock_ ? clock_us_() : 0u;
}

uint32_t MPU6050Gravity::droppedSamples() const
{
    // While Lost, enterLost() has moved the driver's counts into
    // droppedBase_; the driver clears them only when it starts again.
    const uint32_t driver = state_ == PipelineState::Lost ? 0u : (uint32_t)device_.overrunCount() + device_.droppedCount();
    return (uint32_t)droppedBase_ + driver + fifoDropped_;
}

// The FIFO became unusable (overflow, or frames out of step): reset it and
// count what it held or lost.
void MPU6050Gravity::fifoOverflow(uint32_t now)
{
    fifoFill_ = fifoPos_ = 0;
    const MpuStatus st = device_.fifoReset();
    bool flag = false;
    if (st != MpuStatus::Ok || device_.readFifoOverflow(flag) != MpuStatus::Ok) {
        busError(now);
    }
    const uint16_t d = device_.dataReadyCount();
    uint32_t lost = (uint16_t)(d - fifoTaken_);
    if (state_ == PipelineState::Polled && period_us_) {
        // No pulses to count: from the time since the last sample taken.
        lost = (now - lastSample_us_) / period_us_;
    }
    if (lost == 0) lost = 1;   // an overflow always loses bytes
    fifoTaken_ = d;
    fifoDropped_ += lost;
    // Also when the reset failed and busError() entered Lost: the held
    // results from now on keep the time after the overflow, not before it.
    addBridge(lost > 0xFFFFu ? 0xFFFFu : (uint16_t)lost);
    heldSince_ = 0;   // a new start for the rules, as a sample (below)
    pendingFlags_ |= MG_DROPPED;
    // The part answered: not a gap for the fault rules (no probe, no held
    // rows for the samples counted as dropped).
    lastSample_us_ = now;
    lastSlot_us_ = now;
}

// FIFO mode: true when a sample was taken (result() is new). The reads run
// on the interrupt-driven TWI, one step per call: FIFO_COUNT, then up to
// fifoFramesPerRead frames; update() returns meanwhile, so the sketch keeps
// the CPU while the bytes shift. The steps are functions of their own, so
// that the calls that find nothing to do (the read still on the bus) cost
// no register saves.
bool MPU6050Gravity::fifoUpdate(uint32_t now)
{
    if (fifoPos_ < fifoFill_) return fifoTakeFrame(now);
    if (fifoIo_ == FifoIoNone) return fifoStartRead(now);
    MpuStatus st = device_.fifoReadResult();
    if (st == MpuStatus::NoData) {
        if (device_.readPending()) return false;   // still on the bus
        // It ended since the call above (its interrupt came in between):
        // ask again. Over with neither Ok nor an error left to report
        // (someone else took the driver's error, e.g. a pollSample() of the
        // sketch's own): a failed read, not a read that never ends.
        st = device_.fifoReadResult();
        if (st == MpuStatus::NoData) st = MpuStatus::BusError;
    }
    return fifoReadEnded(st, now);
}

// No read on the bus and no frame left: FIFO_COUNT, if a pulse came (or,
// without pulses, a poll every quarter period).
bool MPU6050Gravity::fifoStartRead(uint32_t now)
{
    // The health check's reads on the bus (healthCheck()): after them.
    if (device_.readPending()) return false;
    const uint16_t d = device_.dataReadyCount();
    if (state_ == PipelineState::Polled) {
        if (d != fifoTaken_) {
            state_ = PipelineState::Running;   // the pulse is back
        } else {
            if (now - lastProbe_us_ < period_us_ / 4u) return false;
            lastProbe_us_ = now;
        }
    } else if (d == fifoTaken_) {
        return false;   // no pulse since the last frame: nothing new
    }
    // startFifoCountRead() refuses a null buffer (AutoRead running: not in
    // FIFO mode) with BadArgument, which lands here as a failed read.
    uint8_t *const buf = device_.scratch();
    if (device_.startFifoCountRead(buf ? buf + kFifoCountAt : nullptr) != MpuStatus::Ok) {
        busError(now);
        return false;
    }
    fifoPulses_ = d;
    fifoIo_ = FifoIoCount;
    return false;
}

// The read on the bus ended (st: Ok or its error): after FIFO_COUNT, start
// the frames; after the frames, take the first.
bool MPU6050Gravity::fifoReadEnded(MpuStatus st, uint32_t now)
{
    const uint8_t io = fifoIo_;
    fifoIo_ = FifoIoNone;
    if (st != MpuStatus::Ok) {
        if (st == MpuStatus::Timeout) ++faults_.timeouts;
        busError(now);
        return false;
    }
    if (io == FifoIoFrames) {
        fifoFill_ = fifoReading_;
        fifoPos_ = 0;
        // One pulse per frame, while there are pulses. Polled (no pulse),
        // frames are not pulses: counting them would make the count run
        // ahead of dataReadyCount(), which fifoStartRead() would take for
        // the pulse coming back.
        if (state_ != PipelineState::Polled) fifoTaken_ = (uint16_t)(fifoTaken_ + fifoReading_);
        return fifoTakeFrame(now);
    }
    uint8_t *const buf = device_.scratch();
    const uint16_t count = (uint16_t)(((uint16_t)buf[kFifoCountAt] << 8) | buf[kFifoCountAt + 1u]);
    // Frames of kFifoFrame = 12 bytes. The last whole-frame count with room
    // for one more frame: 84 frames (1008 bytes); beyond it, or not whole
    // frames, the FIFO is out of step. count / 12 as (count * ceil(2^19 /
    // 12)) >> 19, exact for every 16-bit count (a libgcc division costs
    // about 200 cycles, twice per read).
    static_assert(kFifoFrame == 12, "the multiplier 43691 = ceil(2^19 / 12) divides by 12");
    const uint16_t frames = (uint16_t)(((uint32_t)count * 43691u) >> 19);
    if (count > MPU6050_FIFO_CAPACITY - MPU6050_FIFO_CAPACITY % kFifoFrame - kFifoFrame ||
        count != (uint16_t)(frames * kFifoFrame)) {
        fifoOverflow(now);
        return false;
    }
    const uint8_t n = (uint8_t)(frames > fifoFramesPerRead_ ? fifoFramesPerRead_ : frames);
    if (n == 0) {
        if (state_ != PipelineState::Polled) fifoTaken_ = fifoPulses_;   // a pulse without a frame
        return false;
    }
    if (device_.startFifoRead(buf, (uint8_t)(n * kFifoFrame)) != MpuStatus::Ok) {
        busError(now);
        return false;
    }
    fifoReading_ = n;
    fifoIo_ = FifoIoFrames;
    return false;
}

// The next frame of the buffer as a sample.
bool MPU6050Gravity::fifoTakeFrame(uint32_t now)
{
    // RM 4.7: frames hold the sources in register order: accel X, Y, Z,
    // then gyro X, Y, Z, big-endian.
    const uint8_t *b = device_.scratch() + kFifoFrame * fifoPos_;   // the frames read above
    ++fifoPos_;
    Mpu6050Raw s;
    s.ax = (int16_t)(((uint16_t)b[0] << 8) | b[1]);
    s.ay = (int16_t)(((uint16_t)b[2] << 8) | b[3]);
    s.az = (int16_t)(((uint16_t)b[4] << 8) | b[5]);
    s.temp = 0;
    s.gx = (int16_t)(((uint16_t)b[6] << 8) | b[7]);
    s.gy = (int16_t)(((uint16_t)b[8] << 8) | b[9]);
    s.gz = (int16_t)(((uint16_t)b[10] << 8) | b[11]);
    return takeSample(s, now, state_ == PipelineState::Polled);
}

bool MPU6050Gravity::update()
{
    if (state_ == PipelineState::Idle) return false;
    // Fast path: while a burst is shifting, every TWI interrupt (about 19 a
    // burst) wakes an idle loop that calls update(). Nothing can be due
    // then: the burst ends well within a period. So skip the clock and the
    // time-based rules for up to kBurstSkipCalls calls per burst; past that
    // (a burst that does not end) the full path runs on every call, so a
    // stuck burst is still found by the probes.
    if (state_ == PipelineState::Running && device_.readPending() &&
        device_.queuedSamples() == 0 && skipCalls_ < kBurstSkipCalls) {
        ++skipCalls_;
        return false;
    }
    // Nothing arrived and nothing can be due: no sample queued, no burst in
    // flight, no failed burst to report, and (with a clock) neither the
    // probe nor a held result is due yet. The loop wakes for every
    // interrupt (timers, UART): this answers those calls in a few tests
    // instead of the full path (which would come to the same false).
    const bool idle = state_ == PipelineState::Running && !fifo_ && device_.queuedSamples() == 0 &&
                      !device_.readPending() && !device_.asyncErrorPending();
    if (idle && !haveClock_) return false;
    uint32_t now = now_us();
    if (idle && now - lastSample_us_ < gap_us_ && now - lastSlot_us_ < twoPeriods_us_) return false;
    if (state_ == PipelineState::Lost) {
        if (haveClock_) {
            if (now - lastProbe_us_ >= kRetry_us) tryRestore(now);
        } else if (++lostCalls_ >= kLostRetryCalls) {
            lostCalls_ = 0;
            tryRestore(now);
        }
        if (state_ == PipelineState::Lost) return heldResult(now, MG_SENSOR_ERROR);
        now = lastSample_us_;   // restored: tryRestore() took the time after its bus traffic
    }
    Mpu6050Raw s;
    if (fifo_) {
        if (fifo_(*this, FifoStep, now)) return true;
        if (state_ == PipelineState::Lost) return heldResult(now, MG_SENSOR_ERROR);
        // A FIFO read on the bus: the part is answering, and its frames are
        // on their way (a read that hangs ends in the time-out, then as a
        // failed read). No probe, no held result meanwhile.
        if (fifoIo_ != FifoIoNone) return false;
    } else {
        const MpuStatus st = device_.pollSample(s);
        if (st == MpuStatus::Ok) {
            bool polled = false;
            if (state_ == PipelineState::Polled) {
                // A pulse since polling began started this read: the pulse
                // is back. Else a poll's burst brought it.
                if (device_.dataReadyCount() != pulsesAtPoll_) state_ = PipelineState::Running;
                else polled = pollFound_ = true;
            }
            // The next poll, when due, before the work on this sample: on
            // the bus while the CPU computes. Started after that work, it
            // came about 0.55 ms late at 1 kHz with a 400 kHz bus and a
            // loop that calls result() for each sample; the delay added up
            // from sample to sample until one was overwritten unread (136
            // of 1,000 a second, test_pin3). Not when this sample starts
            // the health check: its reads go first (a poll on the bus would
            // put them off, every time).
            if (polled && (healthPending_ || healthOff_ || healthCount_ + 1u < kHealthSamples)) pollIfDue(now);
            return takeSample(s, now, polled);
        }
        if (st != MpuStatus::NoData) {
            if (st == MpuStatus::Timeout) ++faults_.timeouts;
            busError(now);
            return heldResult(now, MG_SENSOR_ERROR);
        }
    }
    // Nothing new: the time-based rules, the same in both modes but for the
    // INT_STATUS poll (FIFO mode polls FIFO_COUNT in fifoUpdate() instead).
    if (!haveClock_) return false;
    const uint32_t quiet = now - lastSample_us_;
    if (state_ == PipelineState::Polled) {
        if (quiet >= polledLost_us_) {
            enterLost(now);
        } else if (!fifo_) {
            pollIfDue(now);
        }
    } else if (quiet >= gap_us_ && now - lastProbe_us_ >= period_us_) {
        probe(now);
    }
    return heldResult(now, state_ == PipelineState::Lost ? MG_SENSOR_ERROR : 0);
}

// Work for update() now (interrupts off: nothing changes during the test):
// AutoRead, a sample queued or a failed read to report; FIFO mode, frames in
// the buffer, a read that has ended, or a pulse not yet taken.
inline bool MPU6050Gravity::workPending() const
{
    if (!fifo_) return device_.queuedSamples() != 0 || device_.asyncErrorPending();
    if (fifoPos_ < fifoFill_) return true;
    if (fifoIo_ != FifoIoNone) return !device_.readPending();
    // A pulse to read, unless the health check's reads hold the bus: the
    // FIFO read waits for them (fifoStartRead()), so sleep until they end.
    return device_.dataReadyCount() != fifoTaken_ && !device_.readPending();
}

void MPU6050Gravity::sleepIdle()
{
    if (state_ != PipelineState::Running) return;
    set_sleep_mode(SLEEP_MODE_IDLE);
    cli();
    if (!workPending()) {
        for (uint8_t wakes = 0;;) {
            sleep_enable();
            sei();   // the instruction after SEI runs before any pending interrupt (AVR instruction set: SEI)
            sleep_cpu();
            sleep_disable();
            cli();
            // Woken. A read still on the bus: most likely one of its own TWI
            // interrupts, and nothing else can be ready before it ends (the
            // read itself is what brings the work); sleep on, a bounded
            // number of times. One volatile byte per wake.
            if (!device_.readPending() || ++wakes >= kBurstSkipCalls) break;
        }
    }
    sei();
}

// A result without a new sample, once per sample period after the last one
// (the first one two periods after the last sample, so jitter never makes one).
bool MPU6050Gravity::heldResult(uint32_t now, uint16_t flags)
{
    pendingFlags_ |= flags;
    if (!haveClock_) return false;
    if (now - lastSlot_us_ < twoPeriods_us_) return false;
    lastSlot_us_ += period_us_;
    ++faults_.stale;
    // A period after the last sample taken, whose pulse (a hung burst) may
    // count as an overrun: its time is kept here, not to be bridged again
    // (addBridge()). Not the held results that catch up with the time of
    // a Lost spell after a restore (lastSample_us_ is the restore's time
    // then): no pulse was counted in it. The held results during the spell
    // itself count here too, and tryRestore() clears them.
    if ((int32_t)(lastSlot_us_ - lastSample_us_) > 0 && heldSince_ != 0xFFFFu) ++heldSince_;
    pendingFlags_ |= MG_STALE;
    advanceTime();
    return true;
}

void MPU6050Gravity::advanceTime()
{
    // Time from the sample count and the configured period (exact, no
    // clock): whole milliseconds and the microsecond remainder of a period
    // are split once in begin(), so a sample costs one 16-bit add and at
    // most one carry (a 32-bit subtraction loop cost 110 cycles at 1 kHz).
    uint16_t frac = (uint16_t)(t_frac_us_ + periodRem_us_);   // < 2000
    t_ms_ += periodWhole_ms_;
    if (frac >= 1000u) {
        frac = (uint16_t)(frac - 1000u);
        ++t_ms_;
    }
    t_frac_us_ = frac;
}

void MPU6050Gravity::busError(uint32_t now)
{
    ++faults_.busErrors;
    pendingFlags_ |= MG_SENSOR_ERROR;
    if (++errorRun_ >= 2) enterLost(now);
}

void MPU6050Gravity::enterLost(uint32_t now)
{
    pendingFlags_ |= MG_SENSOR_ERROR;
    if (state_ == PipelineState::Lost) return;
    ++faults_.lost;
    state_ = PipelineState::Lost;
    // Stop the pulse-started reads; INT_ENABLE = 0 may not get through.
    device_.disableDataReadyInterrupt();
    droppedBase_ = (uint16_t)(droppedBase_ + device_.overrunCount() + device_.droppedCount());
    lastDropped_ = 0;
    bridge_ = heldSince_ = 0;   // held results keep the time from now on (heldResult())
    lostCalls_ = 0;
    healthPending_ = false;   // the restore starts the count again
    // Try again at once (the next update()): a reset part answers.
    lastProbe_us_ = now - kRetry_us;
}

void MPU6050Gravity::tryRestore(uint32_t now)
{
    lastProbe_us_ = now;
    bool wasAsleep = false;
    MpuStatus st = device_.restore(wasAsleep);   // the configuration begin() wrote
    if (st == MpuStatus::BadWhoAmI) {
        ++faults_.badId;
        return;
    }
    if (st != MpuStatus::Ok) {
        if (isBusError(st)) ++faults_.busErrors;
        return;
    }
    st = startSampling();
    if (st != MpuStatus::Ok) {
        ++faults_.busErrors;
        return;
    }
    if (wasAsleep) ++faults_.resets;
    ++faults_.recoveries;
    errorRun_ = 0;
    repeatRun_ = 0;
    skipRun_ = 0;
    healthCount_ = 0;
    healthPending_ = false;
    restartPending_ = true;
    const uint32_t t = now_us();
    lastSample_us_ = t;
    lastProbe_us_ = t;
    warmStart_us_ = t;
    heldSince_ = 0;
    if (wasAsleep) state_ = PipelineState::Warmup;
    else if (device_.intWired()) state_ = PipelineState::Running;
    else startPolling();
}

// No sample for kGapPeriods: find out why.
void MPU6050Gravity::probe(uint32_t now)
{
    lastProbe_us_ = now;
    if (device_.readPending()) {
        // A burst takes well under one period (1310 us bound at 400 kHz):
        // still in flight at two probes one period apart, it is stuck.
        if (pendingSeen_) {
            device_.abortRead();   // pollSample() reports Timeout next
            pendingSeen_ = false;
        } else {
            pendingSeen_ = true;
        }
        return;
    }
    pendingSeen_ = false;
    uint8_t pm = 0;
    MpuStatus st = device_.readRegister(MPU6050_REG_PWR_MGMT_1, pm);
    if (st != MpuStatus::Ok) {
        ++faults_.busErrors;
        enterLost(now);
        return;
    }
    if (pm != device_.expectedPwrMgmt1()) {
        // RM 4.28: the part restarted (0x40: every register at its default,
        // asleep) or was changed behind us. restore() counts the reset.
        enterLost(now);
        return;
    }
    // Re-initialised after a reset: samples in the gyro's start-up time are
    // dropped anyway. Past it, a part that answers but sends no pulse has
    // no INT wire (or lost it) like any other: poll it, or the warm-up,
    // which ends at the first sample taken, would never end.
    if (state_ == PipelineState::Warmup) {
        if (now - warmStart_us_ < kWarmup_us) return;
        // Polled mode's 10 T to find a sample count from here, not from the
        // re-initialisation (the 30 ms warm-up is longer than 10 T at
        // 500 Hz: the part would be declared lost again).
        lastSample_us_ = now;
    }
    if (device_.intWired()) ++faults_.noInt;   // intPin 0: no pulse was expected
    startPolling();
}

// Polled burst mode: a poll every quarter period, on the interrupt-driven
// TWI: the sample it finds is queued by its burst and taken by a later
// call, so the loop keeps the CPU while the bytes shift. After a poll that
// found one, the next waits half a period: that sample came after the poll
// before (T/4 earlier), so the next comes at least T / 1.1 - T/4 = 0.66 T
// after this poll (the part's clock is at most 10 % fast: PS 6.6, -15
// %..+10 %). Three polls a sample, not four.
void MPU6050Gravity::pollIfDue(uint32_t now)
{
    if (device_.readPending() || now - lastProbe_us_ < (pollFound_ ? period_us_ / 2u : period_us_ / 4u)) return;
    pollFound_ = false;
    lastProbe_us_ = now;
    // Busy: a pulse came back and started its burst since the test above,
    // or another read holds the bus: no poll this time, not a fault.
    const MpuStatus ps = device_.startPolledRead();
    if (ps != MpuStatus::Ok && ps != MpuStatus::Busy) busError(now);
}

// One copy for begin(), the re-initialisation and the probe: inlined in
// each it cost 44 bytes more in the smallest sketch (make bench).
__attribute__((noinline)) void MPU6050Gravity::startPolling()
{
    pulsesAtPoll_ = device_.dataReadyCount();
    pollFound_ = false;   // the first poll a quarter period from now
    state_ = PipelineState::Polled;
}

// Every kHealthSamples samples, started right after a burst (the bus is
// idle and the next data-ready is most of a period away) on the
// interrupt-driven TWI, so update() does not wait for the bus (two blocking
// reads made it return about 0.3 ms late every 25 samples at 400 kHz);
// judged at the next sample taken. A bus still busy (FIFO mode's reads):
// the next sample starts it. Off where it does not fit between two bursts
// (beginWith(): a 100 kHz bus at 500 Hz and above).
void MPU6050Gravity::healthCheck(uint32_t now)
{
    if (!healthPending_) {
        // kHealthSamples reached (takeSample()); a start refused as Busy
        // leaves the count there: the next sample tries again.
        if (healthOff_) {
            healthCount_ = 0;
        } else if (device_.startHealthRead() == MpuStatus::Ok) {
            healthCount_ = 0;
            healthPending_ = true;
        }
        return;
    }
    uint8_t id = 0, pm = 0;
    const MpuStatus st = device_.healthReadResult(id, pm);
    if (st == MpuStatus::Busy) return;
    healthPending_ = false;
    if (st == MpuStatus::NoData) return;   // no read to judge (the device restarted them)
    if (st == MpuStatus::Ok && !device_.acceptsId(id)) {
        ++faults_.badId;
        enterLost(now);
    } else if (st != MpuStatus::Ok) {
        ++faults_.busErrors;
        enterLost(now);
    } else if (pm != device_.expectedPwrMgmt1()) {
        enterLost(now);
    }
}

void MPU6050Gravity::restartAttitude()
{
    // The estimator starts again from the accelerometer; yaw (gyro only)
    // continues from where it was.
    yawOffset_ = (bangle_t)(yawOffset_ + estimator_.yaw());
    estimator_.reset();
    haveFeed_ = false;
    pendingFlags_ |= MG_INITIALISING;
    restartPending_ = false;
}

bool MPU6050Gravity::takeSample(const Mpu6050Raw &s, uint32_t now, bool polled)
{
    lastSample_us_ = now;
    lastSlot_us_ = now;
    skipCalls_ = 0;
    errorRun_ = 0;
    pendingSeen_ = false;
    ++processed_;
    uint16_t flags = 0;
    if (polled) {
        if (device_.intWired()) flags = MG_NO_INT;   // intPin 0: polling is the plan, not a fault
        ++faults_.polled;
    }
    const uint16_t dropped = (uint16_t)(device_.overrunCount() + device_.droppedCount());
    if (dropped != lastDropped_) {
        flags |= MG_DROPPED;
        addBridge((uint16_t)(dropped - lastDropped_));
        lastDropped_ = dropped;
    }
    heldSince_ = 0;
    // Against the previous sample, before it is replaced (one field-wise
    // copy instead of two struct copies): all seven words the same is a
    // frozen part; the gyro words changing is noise.
    const bool gyroSame = s.gx == prev_.gx && s.gy == prev_.gy && s.gz == prev_.gz;
    const bool repeat = gyroSame && s.ax == prev_.ax && s.ay == prev_.ay && s.az == prev_.az &&
                        s.temp == prev_.temp;
    copyRaw(prev_, s);
    if (state_ == PipelineState::Warmup) {
        if (now - warmStart_us_ < kWarmup_us) {
            pendingFlags_ |= flags | MG_SENSOR_ERROR | MG_STALE;
            advanceTime();
            return true;
        }
        state_ = PipelineState::Running;
    }
    // The call only when there is something to do: every sample it cost
    // about 75 cycles (make profile).
    if (healthPending_ || ++healthCount_ >= kHealthSamples) healthCheck(now);
    if (state_ == PipelineState::Lost) {
        pendingFlags_ |= flags | MG_STALE;
        advanceTime();
        return true;
    }
    // Outliers: an axis at full scale (PS 6.1, 6.2: 16-bit ADCs) is a spike
    // or a clipped reading; either way not a rate or a force to integrate.
    uint16_t sat = 0;
    if (fullScale(s.ax) || fullScale(s.ay) || fullScale(s.az)) sat |= MG_SATURATED;
    if (fullScale(s.gx) || fullScale(s.gy) || fullScale(s.gz)) sat |= MG_GYRO_SATURATED;
    if (sat) {
        ++faults_.outliers;
        if (skipRun_ < 255) ++skipRun_;
        pendingFlags_ |= flags | sat | MG_STALE;
        advanceTime();
        return true;
    }
    // Frozen data: a real part never repeats all seven words (noise).
    if (noiseSeen_ && repeat) {
        ++faults_.repeats;
        if (skipRun_ < 255) ++skipRun_;
        if (repeatRun_ < 255) ++repeatRun_;
        if (repeatRun_ == kFreezeRepeats) ++faults_.freezes;
        if (repeatRun_ >= kFreezeRepeats) flags |= MG_SENSOR_ERROR;
        pendingFlags_ |= flags | MG_STALE;
        advanceTime();
        return true;
    }
    if (!noiseSeen_ && estimator_.still() && !gyroSame) {
        if (++noiseCount_ >= kNoiseArm) noiseSeen_ = true;
    }
    if (repeatRun_ >= kFreezeRepeats || skipRun_ >= kSkipRestart) restartPending_ = true;
    repeatRun_ = 0;
    skipRun_ = 0;
    if (restartPending_) restartAttitude();
    pendingFlags_ |= flags;
    process(s);
    return true;
}

// Samples were lost before the next one processed (overruns of the
// 4-sample queue, a FIFO overflow: counted in droppedSamples(),
// MG_DROPPED). Their periods still passed and the body kept moving, so time
// and the integrals go on through them: t_ms counts the sensor's samples,
// not only those that got through, and the integrator takes that sample's
// gravity-free acceleration for each lost period (a hold: the best there
// is without the data), up to kBridgeMax periods (about 1,000 cycles each,
// make bench's integrate: 4 ms at 1 kHz for the whole 64, so the catch-up
// itself loses few samples); beyond, t_ms alone goes on (advanceTimeBy()).
// The attitude is not bridged: a gyro hold through the estimator costs
// about 3,500 cycles a period, and its catch-up lost a quarter more real
// samples than it bridged. Roll and pitch come back with the
// accelerometer; yaw misses a turn made during the gap.
// addBridge() adds lost periods; process() calls bridgeGap() whenever some
// are pending, before its own integrator step.
void MPU6050Gravity::addBridge(uint16_t lost)
{
    // Held results since the last sample (a burst that hung: its pulses
    // counted as overruns) have kept the time of as many periods already.
    if (lost <= heldSince_) {
        heldSince_ = (uint16_t)(heldSince_ - lost);
        return;
    }
    lost = (uint16_t)(lost - heldSince_);
    heldSince_ = 0;
    const uint16_t n = (uint16_t)(bridge_ + lost);
    bridge_ = n < lost ? 0xFFFFu : n;   // saturates: 65535 periods is a minute at 1 kHz
}

// t_ms on by k periods at once: the periods beyond what bridgeGap()
// integrates (one 32-bit division instead of k steps of advanceTime()).
void MPU6050Gravity::advanceTimeBy(uint16_t k)
{
    const uint32_t us = (uint32_t)k * periodRem_us_ + t_frac_us_;   // < 65535 x 1000 + 1000
    t_ms_ += (uint32_t)k * periodWhole_ms_ + us / 1000u;
    t_frac_us_ = (uint16_t)(us % 1000u);
}

uint8_t MPU6050Gravity::bridgeGap(bangle_t yaw, bool still)
{
    uint16_t n = bridge_;
    bridge_ = 0;
    if (n > kBridgeMax) {
        advanceTimeBy((uint16_t)(n - kBridgeMax));
        n = kBridgeMax;
    }
    uint8_t f = 0;
    for (; n > 0; --n) {
        f |= integrator_.update(&comp_.linear.x, yaw, still);
        advanceTime();
    }
    return f;
}

void MPU6050Gravity::paperSetup(MPU6050Gravity &self)
{
    self.paperStep_ = &MPU6050Gravity::paperStep;
}

void MPU6050Gravity::processSample(const Mpu6050Raw &raw)
{
    ++processed_;
    // A reading at full scale is a clipped one (PS 6.2: 16-bit ADCs). Here,
    // not in process(): takeSample() has already set such samples aside.
    if (fullScale(raw.ax) || fullScale(raw.ay) || fullScale(raw.az)) pendingFlags_ |= MG_SATURATED;
    process(raw);
}

// Paper mode's compensation, and its feed for the next estimate: the exact
// gravity-free acceleration in sensor axes. Reached through paperStep_
// (paperSetup), so that process() in Exact mode keeps its values in
// registers and a sketch that never asks for Paper mode does not link it.
uint8_t MPU6050Gravity::paperStep(MPU6050Gravity &self, const int16_t acc[3], bangle_t yaw)
{
    const bangle_t alpha = self.estimator_.alpha();
    const bangle_t beta = self.estimator_.beta();
    const bangle_t mu = self.muFromYaw_ ? yaw : (bangle_t)0;
    const int16_t g = (int16_t)self.lsbPerG_;
    const uint8_t gf = gcCompensate(self.comp_, GcMode::Paper, acc[0], acc[1], acc[2], alpha, beta, mu, g);
    GcVector body;
    gcLinearBody(acc[0], acc[1], acc[2], alpha, beta, g, body);
    self.feedLinear_[0] = body.x;
    self.feedLinear_[1] = body.y;
    self.feedLinear_[2] = body.z;
    return gf;
}

void MPU6050Gravity::process(const Mpu6050Raw &raw)
{
    int16_t acc[3], gyr[3];
    device_.correctAxes(raw, acc, gyr);   // same ranges as the calibration: begin() set both
    uint16_t flags = 0;

    // 2. Estimate, fed with the previous sample's gravity-free acceleration:
    // in Exact mode the compensation's own linear (still in comp_ until step
    // 3 replaces it: no copy), in Paper mode the exact one in sensor axes
    // (the model's own residual would look like acceleration at two-axis
    // tilts), which paperStep() keeps in feedLinear_.
    static_assert(sizeof(GcVector) == 12 && offsetof(GcVector, y) == 4 && offsetof(GcVector, z) == 8,
                  "a GcVector is read as int32_t[3]");
    const bool exact = !paperMode_;
    const int32_t *feed = nullptr;
    if (haveFeed_) feed = exact ? &comp_.linear.x : feedLinear_;
    flags |= estFlags(estimator_.update(acc, gyr, feed));

    // 3. Compensation with alpha = roll, beta = -pitch (compensation.h).
    // Exact mode levels with the sines and cosines the estimator has just
    // computed for its next step (gcCompensateTilt: two sin/cos fewer per
    // sample). Paper mode goes through a pointer that only begin(config)
    // sets (paperStep), so that a sketch that never asks for it does not
    // link the paper model; gcCompensate takes the mu = 0 path by itself.
    const bangle_t yaw = (bangle_t)(estimator_.yaw() + yawOffset_);
    uint8_t gf;
    if (exact) {
        gf = gcCompensateTilt(comp_, acc[0], acc[1], acc[2], estimator_.tilt(), (int16_t)lsbPerG_);
    } else {
        gf = paperStep_(*this, acc, yaw);
    }
    if (gf & GC_CLAMPED) flags |= MG_CLAMPED;
    if (gf & (GC_SATURATED | GC_BAD_SCALE)) flags |= MG_SATURATED;
    haveFeed_ = (flags & MG_INITIALISING) == 0;

    // 4. Velocity and displacement in world axes, from the levelled linear
    // acceleration of either mode; first through the periods of samples
    // lost before this one, if any (bridgeGap()).
    const bool still = estimator_.still();
    uint8_t intFlags = bridge_ ? bridgeGap(yaw, still) : 0;
    intFlags |= integrator_.update(&comp_.linear.x, yaw, still);
    if (intFlags & INT_SATURATED) flags |= MG_SATURATED;

    advanceTime();
    pendingFlags_ |= flags;
}

MotionResult MPU6050Gravity::result()
{
    MotionResult r;   // every field set below; returned in the caller's storage
    r.sample = processed_;
    r.t_ms = t_ms_;
    r.roll_cdeg = estimator_.roll_cdeg();
    r.pitch_cdeg = estimator_.pitch_cdeg();
    r.yaw_cdeg = fxAngleToCentideg((bangle_t)(estimator_.yaw() + yawOffset_));
    r.alpha_cdeg = fxAngleToCentideg(estimator_.alpha());
    r.beta_cdeg = fxAngleToCentideg(estimator_.beta());
    r.mu_cdeg = muFromYaw_ ? r.yaw_cdeg : 0;
    // No division (about 650 cycles each): lsbPerG is 2^(14 - AFS_SEL)
    // (PS 6.2), mm from um by a multiply-shift.
    const uint8_t sh = accelShift_;
    // The compensation's and the integrator's values axis by axis, in a
    // loop: four call sites instead of twelve (each loads and stores four
    // bytes around its call). MotionResult and GcVector hold each X, Y, Z
    // as consecutive int32 (checked here).
    static_assert(offsetof(MotionResult, ySum_mg) == offsetof(MotionResult, xSum_mg) + 4 &&
                      offsetof(MotionResult, zSum_mg) == offsetof(MotionResult, xSum_mg) + 8 &&
                      offsetof(GcVector, y) == 4 && offsetof(GcVector, z) == 8 &&
                      offsetof(MotionResult, linY_mg) == offsetof(MotionResult, linX_mg) + 4 &&
                      offsetof(MotionResult, linZ_mg) == offsetof(MotionResult, linX_mg) + 8 &&
                      offsetof(MotionResult, velY_mm_s) == offsetof(MotionResult, velX_mm_s) + 4 &&
                      offsetof(MotionResult, velZ_mm_s) == offsetof(MotionResult, velX_mm_s) + 8 &&
                      offsetof(MotionResult, posY_mm) == offsetof(MotionResult, posX_mm) + 4 &&
                      offsetof(MotionResult, posZ_mm) == offsetof(MotionResult, posX_mm) + 8,
                  "MotionResult and GcVector: X, Y, Z side by side");
    // One pointer walks the X, Y, Z of the four groups: the stores then
    // sit within a displacement of it (the result's last fields lie beyond
    // the 63 bytes an AVR displacement reaches from its start).
    static const uint8_t kLin = offsetof(MotionResult, linX_mg) - offsetof(MotionResult, xSum_mg);
    static const uint8_t kVel = offsetof(MotionResult, velX_mm_s) - offsetof(MotionResult, xSum_mg);
    static const uint8_t kPos = offsetof(MotionResult, posX_mm) - offsetof(MotionResult, xSum_mg);
    uint8_t *p = reinterpret_cast<uint8_t *>(&r) + offsetof(MotionResult, xSum_mg);
    const uint8_t *const sum = reinterpret_cast<const uint8_t *>(&comp_.sum);
    for (uint8_t i = 0; i < 3; ++i, p += 4) {
        int32_t counts;
        memcpy(&counts, sum + 4u * i, 4);
        const int32_t mg = countsToMg(counts, sh);
        memcpy(p, &mg, 4);
        const int32_t lin = countsToMg(integrator_.accelWorld(i), sh);
        const int32_t vel = umToMm(integrator_.velocity_um_s(i));
        const int32_t pos = umToMm(integrator_.position_um(i));
        memcpy(p + kLin, &lin, 4);
        memcpy(p + kVel, &vel, 4);
        memcpy(p + kPos, &pos, 4);
    }
    // No attitude without a successful begin() (the zeroed object's
    // pendingFlags_ is 0: the state says it instead).
    r.flags = (uint16_t)(pendingFlags_ | (state_ == PipelineState::Idle ? MG_INITIALISING : 0));
    pendingFlags_ = 0;
    return r;
}

StoreStatus MPU6050Gravity::saveCalibration(uint16_t address) const
{
    return ::saveCalibration(device_.calibration(), address);
}

StoreStatus MPU6050Gravity::loadCalibration(uint16_t address)
{
    Mpu6050Calibration cal;
    const StoreStatus st = ::loadCalibration(cal, address);
    if (st != StoreStatus::Ok) return st;
    device_.setCalibration(cal);
    estimator_.reset();
    haveFeed_ = false;
    pendingFlags_ |= MG_INITIALISING;
    return StoreStatus::Ok;
}
