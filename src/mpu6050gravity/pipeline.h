// The per-sample pipeline: bus -> raw sample -> estimate -> compensation ->
// velocity and displacement.
//
//     MPU6050Gravity imu;
//     void setup() { imu.begin(); }
//     void loop()  { if (imu.update()) { const MotionResult &r = imu.result(); ... } }
//
// The MPU-6050's data-ready pulse (INT pin on Arduino pin 2) starts the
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
// external interrupt of pin 2 (INT0 on the UNO and Nano, INT4 on the Mega),
// whose vector this file defines: a sketch using this class cannot also
// attachInterrupt() that pin. No timer. No heap.
#ifndef MPU6050GRAVITY_PIPELINE_H
#define MPU6050GRAVITY_PIPELINE_H

#include <stdint.h>
#include "mpu6050.h"
#include "estimator.h"
#include "compensation.h"
#include "integrator.h"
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
static const uint16_t MG_SENSOR_ERROR = 0x0200;    // a read failed (bus error, NACK, time-out)
// A result with any of these is not a measurement to trust.
static const uint16_t MG_BAD = MG_INITIALISING | MG_GIMBAL | MG_GYRO_SATURATED | MG_CLAMPED |
                               MG_SATURATED | MG_SENSOR_ERROR;

// One output sample, in the units of the names.
struct MotionResult {
    uint32_t sample;        // samples processed since begin()
    uint32_t t_ms;          // sample times the sample period, ms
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
    bool calibrateAccel;            // also take the accelerometer offset (sensor flat, Z up) [true]
    bool useStoredCalibration;      // begin() loads the EEPROM record instead, when there is one [false]
    uint16_t eepromAddress;         // where that record lives [0]
    EstimatorSettings estimator;    // time constant, rejection, stillness (period and scales are set by begin())
    PipelineConfig()
        : mode(GcMode::Exact), muFromYaw(false), calibrationSamples(512), calibrateAccel(true),
          useStoredCalibration(false), eepromAddress(0)
    {
        // 500 Hz: DLPF 2 (94 Hz accelerometer bandwidth), divider 1.
        sensor.dlpf = 2;
        sensor.sampleRateDivider = 1;
    }
};

class MPU6050Gravity {
public:
    MPU6050Gravity();

    // Bring the sensor up (MPU6050Device::begin), calibrate it at rest (or
    // load the stored calibration), set up the estimator and integrator, and
    // start the interrupt-driven reads. Returns Ok, or the MpuStatus of the
    // step that failed (NoAck: nothing at the address; BadWhoAmI: see
    // device().whoAmI(); Timeout; ...); nothing runs after a failure.
    // BadArgument when an estimator setting is out of range.
    MpuStatus begin();
    MpuStatus begin(const PipelineConfig &config);

    // Process the newest sample if one has arrived: true when a sample was
    // processed (result() is new), false otherwise (no sample yet, or a read
    // error, counted in errorCount() and flagged in the next result). Call
    // it often: a sample is 2 ms at the default 500 Hz; samples the loop is
    // too slow for are counted as dropped.
    bool update();

    // The latest result, converted to units (divisions: call at the rate
    // you print, not necessarily every sample). Reading it clears the
    // accumulated flags.
    const MotionResult &result();

    // Velocity and position back to zero (e.g. when the body is placed at a
    // known point).
    void resetMotion() { integrator_.reset(); }

    // Counters since begin(): samples processed, samples lost (the sensor
    // made them, nobody read them in time), reads that failed.
    uint32_t processedSamples() const { return processed_; }
    uint32_t droppedSamples() const;
    uint16_t errorCount() const { return device_.errorCount(); }

    // Calibration: the one in use, and EEPROM storage of it.
    const Mpu6050Calibration &calibration() const { return device_.calibration(); }
    StoreStatus saveCalibration(uint16_t eepromAddress = 0) const;
    // Load it and use it from the next sample on (the attitude restarts).
    StoreStatus loadCalibration(uint16_t eepromAddress = 0);

    MPU6050Device &device() { return device_; }
    const AngleEstimator &estimator() const { return estimator_; }
    const MotionIntegrator &integrator() const { return integrator_; }
    // The last compensation result in counts (x_sum, y_sum, z_sum; linear).
    const GcResult &compensation() const { return comp_; }
    GcMode mode() const { return config_.mode; }

    // For the INT pin's interrupt (defined in pipeline.cpp).
    static MPU6050Gravity *active_;

private:
    void process(const Mpu6050Raw &s);

    PipelineConfig config_;
    MPU6050Device device_;
    AngleEstimator estimator_;
    MotionIntegrator integrator_;
    GcMatrix matrix_;
    GcResult comp_;
    int32_t feedLinear_[3];   // gravity-free acceleration fed to the next estimate
    bool haveFeed_;
    uint16_t lsbPerG_;
    uint32_t period_us_;
    uint32_t processed_;
    uint32_t t_ms_;
    uint16_t t_frac_us_;
    uint16_t pendingFlags_;
    uint16_t lastDropped_;
    MotionResult result_;
};

#endif
