// The per-sample pipeline: bus -> raw sample -> estimate -> compensation ->
// velocity and displacement.
//
//     MPU6050Gravity imu;
//     void setup() { imu.begin(); }
//     void loop()  { if (imu.update()) { const MotionResult &r = imu.result(); ... } }
//
// The MPU-6050's data-ready pulse (INT pin on Arduino pin 2, pin 7 on the
// Leonardo and Micro: MPU6050_INT_PIN) starts the
// 14-byte burst read from its interrupt; the bytes shift on the
// interrupt-driven TWI while the sketch runs; update() takes the finished
// sample and does the arithmetic outside any interrupt:
//   1. subtract the calibration (gyro bias, accelerometer offset);
//   2. the angle estimator (complementary filter) updates roll, pitch, yaw,
//      using the previous sample's gravity-free acceleration to decide
//      whether the accelerometer can be trusted;
//   3. the compensation: equations (28)-(30) of Glebov-Avilov and Polevoda
//      (GcMode::Paper) or the exact tilt levelling (GcMode::Exact), with
//      alpha = roll, beta = -pitch, mu = 0 (or yaw, on request);
//   4. the integrator: velocity and displacement in world axes, with
//      zero-velocity updates while still.
// Nothing is lost silently: samples the sketch was too slow to take are
// counted (droppedSamples()) and flag the next result; a failed read counts
// an error and flags it.
//
// Resources: the TWI unit and TWI_vect (no Wire in the same sketch), the
// external interrupt of pin 2 (INT0 on the UNO and Nano, INT4 on the Mega;
// pin 7, INT6, on the ATmega32U4), whose vector the library defines
// (pipeline_int_pin.cpp). With the INT wire on pin 3 (config.sensor.intPin
// = 3, UNO, Nano and Mega) the sketch defines that pin's vector, once:
// MPU6050_DATA_READY_ISR_PIN3(imu.device()) (begin() returns NoHandler
// without it). No timer. No heap.
//
// A sketch that uses attachInterrupt() (for anything, on any pin) cannot
// have the library's handler: the Arduino core then defines every external
// interrupt vector, and the link fails ("multiple definition of
// `__vector_1'"). Such a sketch defines MPU6050_ATTACH_INTERRUPT before it
// includes this header, and hands the INT wire's pin to the library:
//     #define MPU6050_ATTACH_INTERRUPT
//     #include <MPU6050Gravity.h>
//     ... attachInterrupt(digitalPinToInterrupt(MPU6050_INT_PIN), MPU6050Gravity::dataReady, RISING);
// (pin 3 likewise, with config.sensor.intPin = 3 and no
// MPU6050_DATA_READY_ISR_PIN3). Without that attachInterrupt() call the
// pulse never reaches the library, which polls instead (MG_NO_INT on every
// result); with no attachInterrupt() in the sketch at all, nothing defines
// the pin's vector and begin() returns NoHandler. Define the macro in every
// file of the sketch that includes this header. The library's handler is
// left out only because the library is an archive (library.properties:
// dot_a_linkage); a build that links its objects one by one (PlatformIO's
// lib_archive = no) links the handler, and the conflict, anyway.
#ifndef MPU6050GRAVITY_PIPELINE_H
#define MPU6050GRAVITY_PIPELINE_H

#include <stdint.h>
#include "mpu6050.h"
#include "estimator.h"
#include "compensation.h"
#include "integrator.h"

// Which begin() hook makes a pipeline the one the pulses go to: with the
// library's own handler of the INT pin (linked by that reference), or
// without it for a sketch that uses attachInterrupt() (see above).
#ifdef MPU6050_ATTACH_INTERRUPT
#define MPU6050GRAVITY_ACTIVATE (&MPU6050Gravity::activate)
#else
#define MPU6050GRAVITY_ACTIVATE (&MPU6050Gravity::activateWithPinHandler)
#endif
#include "calibration_store.h"

// Flags of a result: every condition seen in a sample since the previous
// result() (they accumulate while the sketch does not read).
static const uint16_t MG_INITIALISING = 0x0001;    // estimator has no attitude yet
static const uint16_t MG_ACCEL_REJECTED = 0x0002;  // accelerometer ignored: body accelerating
static const uint16_t MG_RECOVERING = 0x0004;      // accelerometer used again after a long rejection
static const uint16_t MG_GIMBAL = 0x0008;          // |pitch| > 85 deg: roll and yaw ill-defined
static const uint16_t MG_STILL = 0x0010;           // at rest (zero-velocity update, bias tracking)
static const uint16_t MG_GYRO_SATURATED = 0x0020;  // a gyro axis at full scale
static const uint16_t MG_CLAMPED = 0x0040;         // paper model: an angle beyond 85 deg was clamped
static const uint16_t MG_SATURATED = 0x0080;       // an accelerometer axis at full scale, or an output clamped
static const uint16_t MG_DROPPED = 0x0100;         // a sample was lost before this result
static const uint16_t MG_SENSOR_ERROR = 0x0200;    // a read failed (bus error, NACK, time-out), or the
                                                   // sensor is lost, reset, frozen, of another ID, warming up
static const uint16_t MG_STALE = 0x0400;           // no new valid sample went into this result: none arrived
                                                   // for a sample period, or it was an exact repeat (frozen
                                                   // data) or an outlier (an axis at full scale); outputs held
static const uint16_t MG_NO_INT = 0x0800;          // the data-ready pulse is missing: samples are polled over
                                                   // the bus (valid data, timing within a quarter period);
                                                   // never with sensor.intPin 0 (no INT wire: polling is the
                                                   // configuration there, not a fault)
// A result with any of these is not a measurement to trust.
static const uint16_t MG_BAD = MG_INITIALISING | MG_GIMBAL | MG_GYRO_SATURATED | MG_CLAMPED |
                               MG_SATURATED | MG_SENSOR_ERROR | MG_STALE;
// Any sensor or bus fault in this result (MG_NO_INT alone is not MG_BAD).
static const uint16_t MG_FAULT = MG_SENSOR_ERROR | MG_STALE | MG_NO_INT;

// Fault handling (update()), with a clock (PipelineConfig::clock_us; by
// default Arduino's micros() when the core is linked). Times for the default
// 500 Hz (period T = 2 ms); all scale with T where T is named.
//  - Bus: every transaction is bounded (twi_master.h: a 1-byte register
//    read or write within twiTimeoutBound_us(1) = 725 us at 400 kHz, the
//    14-byte burst started by the interrupt is aborted when two probes a
//    period apart both find it in flight: about 4 T after the last sample). One update() call blocks at most about 8 ms
//    (a re-initialisation whose 11 transactions all time out); usually
//    < 0.1 ms.
//  - Failed reads (absent, NACKed data, time-out): MG_SENSOR_ERROR at once;
//    two in a row, or a failed probe, and the sensor is "lost".
//  - Missing samples: no sample for 3 T -> probe: PWR_MGMT_1 read back (a
//    value other than expectedPwrMgmt1(), e.g. the 0x40 reset default:
//    sensor reset -> lost; as written: the part runs, the pulse is
//    missing -> polled mode, each sample flagged MG_NO_INT).
//    Polled mode: a poll every T/4 on the interrupt-driven TWI (a 1-byte
//    INT_STATUS read, and when DATA_RDY_INT is set the 14-byte burst from
//    its completion interrupt: MPU6050Device::startPolledRead()), so
//    update() never waits for the bus. It ends when a pulse-started read
//    completes again; no sample for 10 T in polled mode -> lost.
//  - Health check every 25 samples (50 ms), started right after a burst on
//    the interrupt-driven TWI (MPU6050Device::startHealthRead(): no wait
//    for the bus) and judged with the next sample: WHO_AM_I (not accepted:
//    lost) and PWR_MGMT_1 (not as written: reset, lost). Off in AutoRead
//    mode where its reads do not fit between two bursts (a 100 kHz bus at
//    a period under 2.7 ms, so 500 Hz and above at the 1 kHz rate; a reset
//    is then found by the missing samples).
//  - Lost: a re-initialisation (MPU6050Device::restore(), configuration
//    and calibration kept) is tried at once and then every 10 ms; when it
//    succeeds the attitude restarts from the accelerometer (MG_INITIALISING
//    on the next result; yaw continues from its last value), after a 30 ms
//    gyro start-up (PS 6.1) when the part had been asleep (reset). The
//    first good result follows the fault's end within 10 ms + 30 ms + 2 T
//    (without the pulse: polled mode begins when the 30 ms are over, and
//    the first polled sample follows within 3 T more).
//  - Outliers: a sample with one of the six axes at -32768 or +32767 (a
//    spike, or a saturated sensor) is kept out of the estimator and the
//    integrator (MG_STALE plus MG_SATURATED or MG_GYRO_SATURATED).
//  - Frozen data: once the sensor has shown noise (16 still samples whose
//    gyro differs from the previous one: a real MPU-6050 always does, a
//    noise-free simulation never does, so there the rule is off), a
//    sample equal to the previous one in all seven words is a repeat:
//    skipped (MG_STALE); 10 repeats in a row (20 ms) is a freeze
//    (MG_SENSOR_ERROR until the data change).
//  - After 25 skipped samples in a row (50 ms), or a freeze, the attitude
//    restarts from the accelerometer with the next good sample.
//  - Output never stops: while no sample arrives, update() returns true
//    once per sample period with a held, MG_STALE result (t_ms advancing),
//    so rows keep their rate.
// Without a clock none of the time-based rules run (failed reads are still
// flagged and the re-initialisation is tried every 64 update() calls).

// FIFO mode (PipelineConfig::useFifo): for sketches whose loop is busy
// for longer than the 4-sample queue of the interrupt-driven reads covers
// (4 ms at 1 kHz). The sensor writes accel + gyro (12-byte frames, no
// temperature: Mpu6050Raw::temp is 0) to its FIFO (RM 4.7, 4.27); the
// data-ready pulse only counts (MpuIntMode::CountOnly, no bus traffic in the
// interrupt). update(), when pulses came since the last frame it accounted
// for: reads FIFO_COUNT (RM 4.30), then pops up to fifoFramesPerRead frames
// in one burst of FIFO_R_W (RM 4.31; 4 frames: 51 bytes on the bus, about
// 1.2 ms at 400 kHz) into a buffer, and returns one sample per call, oldest
// first, so a backlog is drained at the speed of the loop, every sample in
// order (t_ms one period apart). Both reads run on the interrupt-driven TWI
// (MPU6050Device::startFifoCountRead, startFifoRead): update() starts one
// and returns, and a later call takes its result, so the loop keeps the CPU
// while the bytes shift; no probe or held result is made while a read is on
// the bus (one that hangs ends in the time-out, as a failed read).
// Overflow: 1024 bytes are 85 whole frames and 4 bytes; the part drops the
// oldest bytes to make room (RM 4.17 FIFO_OFLOW_INT), after which frames no
// longer start where they should. A count that is not a whole number of
// frames, or more than 84 frames (the next one could overflow while the
// burst is on the bus), is taken as an overflow: the FIFO is reset
// (USER_CTRL.FIFO_RESET), its overflow flag cleared, and every sample it
// held or lost is counted in droppedSamples(): the data-ready pulses since
// the last frame taken (within one sample of the truth: a pulse during the
// reset's own transaction), and MG_DROPPED flags the next result. At 1 kHz
// the FIFO holds 84 ms: a loop blocked for longer loses that much, counted.
// Lost samples (FIFO overflows, or overruns of the 4-sample queue) do not
// lose time: the next sample processed moves t_ms on by the lost periods,
// and the integrator holds its acceleration over up to 64 of them
// (velocity and displacement go on); the attitude is not bridged (yaw
// misses a turn made during the gap).
// Without pulses (MG_NO_INT, polled mode) FIFO_COUNT is polled every T/4
// and a loss is counted from the time since the last sample taken.

#define MPU6050_PIPELINE_FIFO_FRAMES 4

// Fault counters since begin() (each wraps at 65536).
struct PipelineFaults {
    uint16_t busErrors;    // failed bus operations: burst reads, probes, health checks, re-inits
    uint16_t lost;         // times the sensor was declared lost
    uint16_t recoveries;   // successful re-initialisations
    uint16_t resets;       // sensor resets seen (PWR_MGMT_1 not as written)
    uint16_t badId;        // WHO_AM_I not accepted (health check or re-init)
    uint16_t freezes;      // frozen-data episodes
    uint16_t repeats;      // samples skipped as exact repeats
    uint16_t outliers;     // samples skipped with an axis at full scale
    uint16_t noInt;        // times the data-ready pulse was found missing
    uint16_t polled;       // samples taken without the pulse (INT_STATUS polled; FIFO mode: FIFO_COUNT)
    uint16_t stale;        // held results made because no sample arrived in time
    uint16_t timeouts;     // bursts aborted by the pipeline
};

// Where the pipeline is (state()).
enum class PipelineState : uint8_t {
    Idle = 0,    // begin() not (yet) successful
    Running,     // samples from the data-ready interrupt
    Polled,      // pulse missing: samples by polling INT_STATUS
    Lost,        // sensor not usable: re-initialisation tried every 10 ms
    Warmup       // re-initialised after a reset: 30 ms gyro start-up
};

// One output sample, in the units of the names.
struct MotionResult {
    uint32_t sample;        // samples processed since begin()
    uint32_t t_ms;          // the sensor's samples (processed, lost, held) times the sample period, ms
    // Z-Y-X Euler angles, centi-degrees: roll +-18000, pitch +-9000, yaw +-18000.
    int16_t roll_cdeg, pitch_cdeg, yaw_cdeg;
    // The angles fed to the compensation: alpha = roll, beta = -pitch, mu.
    int16_t alpha_cdeg, beta_cdeg, mu_cdeg;
    // x_sum, y_sum, z_sum of (28)-(30) (or the exactly levelled reading), mg.
    int32_t xSum_mg, ySum_mg, zSum_mg;
    // Gravity-free acceleration in world axes (X, Y of the start heading, Z up), mg.
    int32_t linX_mg, linY_mg, linZ_mg;
    // Velocity (mm/s) and displacement (mm) in world axes since begin() or resetMotion().
    int32_t velX_mm_s, velY_mm_s, velZ_mm_s;
    int32_t posX_mm, posY_mm, posZ_mm;
    uint16_t flags;         // MG_* bits
};

struct PipelineConfig {
    Mpu6050Config sensor;           // bus address, ranges, DLPF, divider (defaults below)
    GcMode mode;                    // compensation model [Exact]
    bool muFromYaw;                 // feed yaw as the paper's mu (not advised, see compensation.h) [false]
    uint16_t calibrationSamples;    // at-rest calibration in begin(); 0: none [512]
    bool calibrateAccel;            // also take the accelerometer offset, against 1 g on the axis that
                                    // is up (calibrationUp()); none when the board is tilted [true]
    bool useStoredCalibration;      // begin() loads the EEPROM record instead, when there is one [false]
    uint8_t calibrationStill_dps;   // begin() returns Moved when a gyro reading strays more than this
                                    // from the first during the calibration; 0: no test, for a
                                    // platform that vibrates [MPU6050_CALIBRATION_STILL_DPS: 5]
    uint16_t eepromAddress;         // where that record lives [0]
    EstimatorSettings estimator;    // time constant, rejection, stillness (period and scales are set by begin())
    // Microsecond clock for the fault handling (wraps at 2^32), e.g.
    // Arduino's micros(); nullptr: micros() when the program links one,
    // else no clock (see the fault handling above). [nullptr]
    uint32_t (*clock_us)();
    // FIFO mode (see "FIFO mode" above): the sensor queues accel + gyro
    // frames (12 bytes) in its 1024-byte FIFO and update() reads them in
    // bursts of up to fifoFramesPerRead frames (1..MPU6050_PIPELINE_FIFO_FRAMES,
    // else begin() returns BadArgument). [false, 4]
    bool useFifo;
    uint8_t fifoFramesPerRead;
    __attribute__((always_inline)) PipelineConfig()
        : mode(GcMode::Exact), muFromYaw(false), calibrationSamples(512), calibrateAccel(true),
          useStoredCalibration(false), calibrationStill_dps(MPU6050_CALIBRATION_STILL_DPS), eepromAddress(0),
          clock_us(nullptr), useFifo(false),
          fifoFramesPerRead(4)
    {
        // 500 Hz: DLPF 2 (94 Hz accelerometer bandwidth), divider 1.
        sensor.dlpf = 2;
        sensor.sampleRateDivider = 1;
    }
};

class MPU6050Gravity {
public:
    // constexpr and every byte zero (its parts' too): a global
    // MPU6050Gravity needs no constructor code (about a kilobyte) and no
    // initial data in flash (its bytes, about 430, go with the zeroed
    // variables); begin() sets everything it uses. Before a successful
    // begin(), update() returns false and result() is flagged
    // MG_INITIALISING.
    constexpr MPU6050Gravity()
        : state_(PipelineState::Idle), paperMode_(false), haveClock_(false), haveFeed_(false),
          noiseSeen_(false), restartPending_(false), pendingSeen_(false), pollFound_(false), skipCalls_(0), errorRun_(0),
          repeatRun_(0), skipRun_(0), healthCount_(0), healthPending_(false), healthOff_(false), noiseCount_(0), accelShift_(0), pendingFlags_(0),
          lastDropped_(0), prev_(), lastSample_us_(0), lastSlot_us_(0), gap_us_(0), twoPeriods_us_(0),
          processed_(0), fifo_(nullptr), paperStep_(nullptr), clock_us_(nullptr), lsbPerG_(0), yawOffset_(0),
          t_ms_(0), t_frac_us_(0), periodWhole_ms_(0), periodRem_us_(0), muFromYaw_(false),
          fifoStatus_(MpuStatus::Ok), fifoFramesPerRead_(0), lostCalls_(0), period_us_(0), polledLost_us_(0),
          droppedBase_(0), lastProbe_us_(0), pulsesAtPoll_(0), warmStart_us_(0), device_(), estimator_(), integrator_(), comp_(),
          feedLinear_(), faults_(), fifoDropped_(0), fifoTaken_(0), fifoFill_(0), fifoPos_(0),
          fifoIo_(FifoIoNone), fifoReading_(0), fifoPulses_(0), bridge_(0), heldSince_(0)
    {
    }

    // Bring the sensor up (MPU6050Device::begin), calibrate it at rest (or
    // load the stored calibration), set up the estimator and integrator, and
    // start the interrupt-driven reads. Returns Ok, or the MpuStatus of the
    // step that failed (NoAck: nothing at the address; BadWhoAmI: see
    // device().whoAmI(); Moved: the board turned during the calibration,
    // call again with it still; Timeout; ...); nothing runs after a failure.
    // BadArgument when an estimator setting is out of range. BusTooSlow, with
    // nothing written, when the sample rate asks more of the bus than it
    // carries: each sample's 14-byte read (0.45 ms at 400 kHz, 1.6 ms at
    // 100 kHz) within 90 % of a period, so at 100 kHz 500 Hz at most (a
    // divider of 1 or more with the DLPF on), at 400 kHz 2 kHz at most
    // (the DLPF off: a divider of 3 or more).
    //
    // begin() takes the defaults and links only what they use: not the
    // FIFO mode's code (about 2 KB of flash) nor the paper model's
    // (GcMode::Paper, about 2.3 KB). begin(config) brings them in for
    // config.useFifo and config.mode, and only for those where the
    // compiler sees the configuration in the sketch (fifoFor(), paperFor():
    // a local PipelineConfig set just before the call); one it cannot see
    // through (read from EEPROM, or a call between setting it and begin())
    // links both (make bench: flash_config_bytes, flash_fifo_bytes and
    // flash_paper_bytes against flash_bytes).
    MpuStatus begin() { return beginWith(PipelineConfig(), nullptr, nullptr, nullptr, nullptr, MPU6050GRAVITY_ACTIVATE); }
    __attribute__((always_inline)) MpuStatus begin(const PipelineConfig &config)
    {
        const FifoHook fifo = fifoFor(config);   // see fifoFor()
        const PaperSetup paper = paperFor(config);
        const PipelineConfig c = config;
        return beginWith(c, fifo, paper, nullptr, nullptr, MPU6050GRAVITY_ACTIVATE);
    }
    // begin(config) with the factory self-test (MPU6050Device::selfTest(),
    // self_test.h: keep the sensor still) run once the sensor is up, before
    // the calibration, its outcome in selfTest. begin() goes on whether the
    // part passed or not: selfTest.passed() is the verdict, for the sketch
    // to act on (stop, or warn and go on). Returns what begin(config)
    // returns, or the self-test's bus error or Timeout, or BadWhoAmI for a
    // clone that config.sensor.acceptIds let in (the MPU-6050's self-test
    // does not apply to it: use begin(config)); selfTest is then untouched
    // and nothing started. About 0.45 s longer; links the self-test (2.6 KB
    // of flash against begin(config): make bench, flash_selftest_bytes),
    // which the other begin()s do not.
    __attribute__((always_inline)) MpuStatus begin(const PipelineConfig &config, Mpu6050SelfTest &selfTest)
    {
        const FifoHook fifo = fifoFor(config);   // see fifoFor()
        const PaperSetup paper = paperFor(config);
        const PipelineConfig c = config;
        return beginWith(c, fifo, paper, &MPU6050Gravity::selfTestHook, &selfTest, MPU6050GRAVITY_ACTIVATE);
    }

    // Process the newest sample if one has arrived: true when result() is
    // new: a sample was processed, or (with a clock) no sample arrived for a
    // sample period and a held result flagged MG_STALE stands in for it;
    // false otherwise (no sample yet, or a read error, counted in
    // errorCount() and flagged in the next result). Never blocks for long
    // (see the fault handling above: at most about 8 ms, usually < 0.1 ms).
    // Call it often: a sample is 2 ms at the default 500 Hz; samples the
    // loop is too slow for are counted as dropped.
    bool update();

    // Sleep (idle mode: the timers, the TWI, the UART and the INT pin keep
    // running) until there is work for update(); call it when update()
    // returned false and the sketch has nothing else to do:
    //     void loop() { if (imu.update()) { ... } else imu.sleepIdle(); }
    // It checks for work and sleeps with interrupts off (the AVR takes no
    // interrupt between SEI and the SLEEP after it), so a read that ends or
    // a sample that arrives after update() returned cannot be slept
    // through; set_sleep_mode() and sleep_mode() after update() can miss it
    // and sleep to the next interrupt. While a read is on the bus and
    // nothing is ready, it sleeps through the read's own TWI interrupts (a
    // 14-byte read has 19) instead of returning to the sketch for each:
    // timer interrupts meanwhile do not return either (a read takes about
    // 0.4 ms at 400 kHz), and after 24 wakes it returns anyway, so that
    // update() finds a read that never ends: that needs an interrupt that
    // keeps coming, such as the Arduino core's millis() timer (a bare-metal
    // sketch without a timer must not rely on it). Returns at once before
    // a successful begin() and while the data-ready pulse is missing (polled
    // samples need update() often). Call it with interrupts on.
    void sleepIdle();

    // Run one sample through the arithmetic (calibration, estimator,
    // compensation, integrator) without the bus: for samples taken by other
    // means after begin() (e.g. read from the FIFO by your own code), and
    // for benchmarks. No fault detection runs on it; it counts as processed.
    void processSample(const Mpu6050Raw &raw);

    // The latest result, converted to units (about 2,700 cycles: call it at
    // the rate you print, not necessarily every sample). Reading it clears
    // the accumulated flags. Returned by value, into the caller's own
    // storage (`const MotionResult &r = imu.result();` keeps it for the
    // scope, as a copy would): the pipeline keeps no 70-byte copy of its
    // own in static RAM.
    MotionResult result();

    // Velocity and position back to zero (e.g. when the body is placed at a
    // known point).
    void resetMotion() { integrator_.reset(); }

    // Counters since begin(): samples processed, samples lost (the sensor
    // made them, nobody read them in time), reads that failed.
    uint32_t processedSamples() const { return processed_; }
    uint32_t droppedSamples() const;
    // Failed bus operations (faults().busErrors).
    uint16_t errorCount() const { return faults_.busErrors; }
    // Every fault counter (see PipelineFaults), and where the pipeline is.
    const PipelineFaults &faults() const { return faults_; }
    PipelineState state() const { return state_; }

    // Calibration: the one in use, and EEPROM storage of it.
    const Mpu6050Calibration &calibration() const { return device_.calibration(); }
    // The axis begin()'s calibration found up (MpuAxis::ZPlus: flat, as it
    // should be; another: the board on its side or upside down, the offset
    // taken against that axis; None: tilted, more than
    // MPU6050_LEVEL_TOLERANCE_MG off every axis, so no accelerometer
    // offset was taken: the angles are right, within the part's zero-g
    // offset of up to 50 mg, about 3 deg). Meaningful after a begin() that
    // calibrated with calibrateAccel.
    MpuAxis calibrationUp() const { return device_.calibrationUp(); }
    StoreStatus saveCalibration(uint16_t eepromAddress = 0) const;
    // Load it and use it from the next sample on (the attitude restarts).
    StoreStatus loadCalibration(uint16_t eepromAddress = 0);

    MPU6050Device &device() { return device_; }
    const AngleEstimator &estimator() const { return estimator_; }
    const MotionIntegrator &integrator() const { return integrator_; }
    // The last compensation result in counts (x_sum, y_sum, z_sum; linear).
    const GcResult &compensation() const { return comp_; }
    GcMode mode() const { return paperMode_ ? GcMode::Paper : GcMode::Exact; }

    // result()'s conversions, rounded to nearest, halves away from zero,
    // without a division: counts * 1000 / 2^shift mg (shift 11..14, the
    // accel ranges' log2 LSB per g; |counts| < 2^24), and um / 1000 mm
    // (every int32 um). Identical to the divisions (test/load/test_conv.py).
    static int32_t countsToMg(int32_t counts, uint8_t shift);
    static int32_t umToMm(int32_t um);

    // The INT pin's edge, for a sketch that uses attachInterrupt() and so
    // defines MPU6050_ATTACH_INTERRUPT (see the top of this file):
    //     attachInterrupt(digitalPinToInterrupt(MPU6050_INT_PIN), MPU6050Gravity::dataReady, RISING);
    // It goes to the pipeline begin() last started; before that it does
    // nothing. Interrupt context only.
    static void dataReady()
    {
        MPU6050Gravity *const p = active_;
        if (p) p->device_.handleDataReady();
    }

    // The pipeline the INT pin's edges go to (begin() sets it), for the
    // pin's handler (pipeline_int_pin.cpp) and dataReady().
    static MPU6050Gravity *active_;

private:
    // One sample through the chain; the caller has screened it for full
    // scale (takeSample() sets such samples aside, processSample() flags them).
    void process(const Mpu6050Raw &s);
    bool workPending() const;
    bool takeSample(const Mpu6050Raw &s, uint32_t now, bool polled);
    void startPolling();   // polled mode (no pulse, or no INT wire) from now
    void pollIfDue(uint32_t now);
    bool heldResult(uint32_t now, uint16_t flags);
    void advanceTime();
    void addBridge(uint16_t lost);
    void advanceTimeBy(uint16_t k) __attribute__((noinline));
    uint8_t bridgeGap(bangle_t yaw, bool still) __attribute__((noinline));
    // A failure path: one copy, not one inlined into every caller.
    void busError(uint32_t now) __attribute__((noinline));
    void enterLost(uint32_t now);
    void tryRestore(uint32_t now);
    void probe(uint32_t now);
    void healthCheck(uint32_t now);
    void restartAttitude();
    uint32_t now_us() const;
    // FIFO mode, reached only through the hook begin() passes (see begin()):
    // op FifoStart starts sampling (Ok/failure in the return value, as
    // bool: true = Ok), op FifoStep is fifoUpdate().
    enum FifoOp : uint8_t { FifoStart = 0, FifoStep = 1 };
    typedef bool (*FifoHook)(MPU6050Gravity &self, FifoOp op, uint32_t now);
    static bool fifoHook(MPU6050Gravity &self, FifoOp op, uint32_t now);
    // Paper mode, reached only through the hook begin(config) passes: it
    // sets paperStep_ to paperStep, the compensation by gcCompensate and the
    // estimator's feed by gcLinearBody; a sketch that only calls begin()
    // links none of them. Exact mode calls gcCompensateTilt itself.
    typedef uint8_t (*PaperStep)(MPU6050Gravity &self, const int16_t acc[3], bangle_t yaw);
    static uint8_t paperStep(MPU6050Gravity &self, const int16_t acc[3], bangle_t yaw);
    typedef void (*PaperSetup)(MPU6050Gravity &self);
    static void paperSetup(MPU6050Gravity &self);
    // The self-test, reached only through the hook begin(config, selfTest)
    // passes.
    typedef MpuStatus (*SelfTestHook)(MPU6050Device &device, Mpu6050SelfTest &out);
    static MpuStatus selfTestHook(MPU6050Device &device, Mpu6050SelfTest &out);
    // The hooks a configuration needs, chosen in the sketch's own code
    // (these are inline): where the configuration is known there (a local
    // PipelineConfig with its fields set, as the examples do), the compiler
    // folds the choice and the FIFO mode or the paper model is not linked
    // unless asked for. Left to the link-time optimiser inside beginWith(),
    // the fold came and went with its inlining decisions (2.6 KB, make bench:
    // flash_config_bytes). always_inline, here and on the configuration's
    // constructors, because the fold must happen when the sketch is
    // compiled: the link-time optimiser starts from what that left. And
    // begin() hands beginWith() a copy: the sketch's own configuration
    // never has its address taken, so in a retry loop (while (begin(cfg)
    // != Ok)) the compiler still knows it on the second call.
    __attribute__((always_inline)) static FifoHook fifoFor(const PipelineConfig &config)
    {
        return config.useFifo ? &MPU6050Gravity::fifoHook : nullptr;
    }
    __attribute__((always_inline)) static PaperSetup paperFor(const PipelineConfig &config)
    {
        return config.mode != GcMode::Exact ? &MPU6050Gravity::paperSetup : nullptr;
    }
    // Makes this the pipeline that the INT pin's edges go to (active_):
    // activateWithPinHandler (pipeline_int_pin.cpp, linked with the pin's
    // handler it sits beside) or, with MPU6050_ATTACH_INTERRUPT, activate
    // (the sketch's attachInterrupt() calls dataReady()).
    typedef void (*Activate)(MPU6050Gravity &self);
    static void activate(MPU6050Gravity &self);
    static void activateWithPinHandler(MPU6050Gravity &self);
    MpuStatus beginWith(const PipelineConfig &config, FifoHook fifo, PaperSetup paper, SelfTestHook selfTest,
                        Mpu6050SelfTest *selfTestOut, Activate activateHook);
    MpuStatus startSampling();
    MpuStatus fifoStart();
    bool fifoUpdate(uint32_t now);
    bool fifoStartRead(uint32_t now) __attribute__((noinline));
    bool fifoReadEnded(MpuStatus st, uint32_t now) __attribute__((noinline));
    bool fifoTakeFrame(uint32_t now) __attribute__((noinline));
    void fifoOverflow(uint32_t now);

    // What update(), takeSample(), process() and advanceTime() read or
    // write on every sample, first: within the 63-byte displacement of a
    // pointer to the object (LDD/STD), where the members beyond need an
    // address computed for each access (cycles and flash on every one).
    PipelineState state_;
    bool paperMode_;          // begin(config) asked for GcMode::Paper
    bool haveClock_;
    bool haveFeed_;
    bool noiseSeen_;          // the sensor has shown noise: the repeat rule is on
    bool restartPending_;     // restart the attitude with the next good sample
    bool pendingSeen_;        // a burst was found in flight by the previous probe
    bool pollFound_;          // polled mode: the last poll found a sample
    uint8_t skipCalls_;       // fast-path update() calls since the last sample taken
    uint8_t errorRun_;        // failed reads in a row
    uint8_t repeatRun_;       // exact repeats in a row
    uint8_t skipRun_;         // skipped samples in a row
    uint8_t healthCount_;     // samples since the last health check
    bool healthPending_;      // its reads were started (healthCheck())
    bool healthOff_;          // no room for it between two bursts (beginWith())
    uint8_t noiseCount_;
    uint8_t accelShift_;      // log2(lsbPerG_): 14 - AFS_SEL
    uint16_t pendingFlags_;
    uint16_t lastDropped_;
    Mpu6050Raw prev_;         // the previous sample, raw
    uint32_t lastSample_us_;  // when the last sample was taken
    uint32_t lastSlot_us_;    // when the last result (sample or held) was made
    uint32_t gap_us_;         // kGapPeriods, kPolledLostPeriods and 2 periods in us
    uint32_t twoPeriods_us_;
    uint32_t processed_;
    FifoHook fifo_;           // nullptr: AutoRead mode
    PaperStep paperStep_;     // Paper mode only
    uint32_t (*clock_us_)();
    uint16_t lsbPerG_;
    bangle_t yawOffset_;      // yaw carried over attitude restarts
    uint32_t t_ms_;
    uint16_t t_frac_us_;
    uint16_t periodWhole_ms_; // period_us_ split for advanceTime()
    uint16_t periodRem_us_;

    // The rest of what begin() keeps of the configuration, and the fault
    // handling's slower state.
    bool muFromYaw_;
    MpuStatus fifoStatus_;    // what the last FifoStart returned
    uint8_t fifoFramesPerRead_;
    uint8_t lostCalls_;       // update() calls since the last re-init try (no clock)
    uint32_t period_us_;
    uint32_t polledLost_us_;
    uint16_t droppedBase_;    // dropped samples of earlier interrupt sessions
    uint32_t lastProbe_us_;   // last probe, poll or re-init try
    uint16_t pulsesAtPoll_;   // dataReadyCount() when polling began (a pulse since: it is back)
    uint32_t warmStart_us_;

    MPU6050Device device_;
    AngleEstimator estimator_;
    MotionIntegrator integrator_;
    GcResult comp_;
    int32_t feedLinear_[3];   // Paper mode: gravity-free acceleration (sensor axes) fed to the next estimate
    PipelineFaults faults_;

    // FIFO mode.
    uint32_t fifoDropped_;    // samples lost to FIFO overflows
    uint16_t fifoTaken_;      // data-ready pulses accounted for (frames read or dropped)
    uint8_t fifoFill_;        // frames in the FIFO buffer
    uint8_t fifoPos_;         // next frame of the FIFO buffer to take
    uint8_t fifoIo_;          // the read on the bus: FifoIoNone, FifoIoCount, FifoIoFrames
    uint8_t fifoReading_;     // frames the FifoIoFrames read brings
    uint16_t fifoPulses_;     // dataReadyCount() when the count read started
    // Sample periods lost since the last sample processed (overruns, FIFO
    // overflows): the next one processed bridges them (bridgeGap()).
    uint16_t bridge_;
    uint16_t heldSince_;      // held results since the last sample taken (addBridge())
    enum : uint8_t { FifoIoNone = 0, FifoIoCount = 1, FifoIoFrames = 2 };
    // The FIFO buffer is the driver's AutoRead queue storage
    // (MPU6050Device::scratch(): unused in FIFO mode): the frames from byte
    // 0, FIFO_COUNT's two bytes after the last frame.
    // A frame: accelerometer and gyro, 12 bytes (fifoStart(): RM 4.7).
    static const uint8_t kFifoFrame = 12;
    static const uint8_t kFifoCountAt = kFifoFrame * MPU6050_PIPELINE_FIFO_FRAMES;
    static_assert(kFifoCountAt + 2u <= MPU6050Device::scratchBytes,
                  "FIFO frames and the count must fit the driver's queue storage");
};

#endif
