// Complementary-filter angle estimator, in fixed point.
//
// Angles: Z-Y-X Euler angles of the body (the MPU-6050's axes) in a world
// frame with Z up: R = Rz(yaw) Ry(pitch) Rx(roll), body to world. The
// compensation of Glebov-Avilov and Polevoda takes alpha = roll (about X) and
// beta = -pitch (about Y, the paper's sign); alpha() and beta() give those.
// Roll covers +-180 deg, pitch +-90 deg, yaw +-180 deg (integrated gyro,
// relative to the start: an MPU-6050 has no magnetometer).
//
// Each sample:
//  1. the gyro (minus its bias) is integrated through the Euler-angle
//     kinematics, so a rotation about any axis at any attitude is followed
//     (a plain per-axis sum is wrong as soon as two axes turn);
//  2. roll and pitch are pulled toward the accelerometer's tilt: pitch on
//     every fourth sample, roll two samples later, each with the gain of the
//     same filter at a quarter of the rate, 4T / (tau + 4T) (T the sample
//     period, tau the time constant); the
//     tilt error is measured by turning the reading into the estimate's
//     frame (small-angle form of the error, exact at equilibrium), so no
//     atan2 runs per sample;
//  3. unless the body is accelerating: the gravity-free acceleration of the
//     previous sample, from the compensation module, is the test. Above the
//     threshold, and for a hold time after it, the accelerometer is not used
//     (rejection); after a time-out it is used again (recovery), so a long
//     acceleration cannot leave the filter on the gyro alone for ever;
//  4. while the sensor is still (gyro and linear acceleration small for a
//     while) the gyro bias is tracked, one axis at a time on the samples
//     that carry no tilt correction, so yaw drift at rest stays small;
//  5. the sines and cosines of the new roll and pitch (and the secant) are
//     kept for the next sample's steps 1 and 2, and for the exact levelling
//     of the same sample (tilt(), gcCompensateTilt): the pipeline computes
//     them once per sample, not twice.
//
// Cost on the ATmega328P (make bench, 16 MHz, worst case): about 1,650
// cycles a sample in motion or at rest. update() is
// one assembly routine on the AVR (estimator.cpp) with a C twin that the
// host runs; both give the same bits (test/pipeline/
// test_filter_identity.py).
//
// Settings are physical units (ms, mg, centi-deg/s) converted once in
// begin(); update() does no division. State: 32-bit binary angles (2^32 per
// turn: one unit is 8.4e-8 deg, so 1 kHz integration loses nothing), caller
// owned; no static RAM.
#ifndef MPU6050GRAVITY_ESTIMATOR_H
#define MPU6050GRAVITY_ESTIMATOR_H

#include <stdint.h>
#include <string.h>
#include "fixed_point.h"
#include "fixed_wide.h"

// Flags of the estimate (bit set = condition holds for this sample).
static const uint8_t EST_INITIALISING = 0x01;   // no attitude yet: call initFromAccel() or update()
static const uint8_t EST_ACCEL_REJECTED = 0x02; // accelerometer not used (linear acceleration above threshold)
static const uint8_t EST_RECOVERING = 0x04;     // rejection timed out: accelerometer used although accelerating
static const uint8_t EST_GIMBAL = 0x08;         // |pitch| > 85 deg: roll and yaw are ill-defined
static const uint8_t EST_STILL = 0x10;          // at rest (gyro bias is being tracked)
static const uint8_t EST_GYRO_SATURATED = 0x20; // a gyro axis at full scale: the rate is unknown

enum class EstStatus : uint8_t {
    Ok = 0,
    BadArgument   // a setting out of range; the estimator is unchanged
};

// Settings, in physical units. Defaults in brackets.
struct EstimatorSettings {
    uint32_t samplePeriod_us;      // from MPU6050Device::samplePeriod_us(), 125..256000 [1000]
    uint16_t accelLsbPerG;         // 16384, 8192, 4096, 2048 [16384]
    uint16_t gyroLsbPerDps_x10;    // 10 x LSB per deg/s: 1310, 655, 328, 164 [1310]
    uint16_t timeConstant_ms;      // tau of the blend, 10..60000 [500]
    uint16_t rejectThreshold_mg;   // accelerometer rejected above this linear acceleration; 0 = never [50]
    uint16_t rejectHold_ms;        // ... and for this long after the last sample above it [200]
    uint16_t rejectTimeout_ms;     // recovery after rejecting this long [5000]
    uint16_t stillGyro_cdps;       // still: |gyro - bias| below this on each axis [100 = 1 deg/s]
    uint16_t stillAccel_mg;        // ... and linear acceleration below this [20]
    uint16_t stillTime_ms;         // ... for this long [80]
    uint16_t biasTimeConstant_s;   // bias tracking time constant while still; 0 = off [8]
    __attribute__((always_inline)) EstimatorSettings()
        : samplePeriod_us(1000), accelLsbPerG(16384), gyroLsbPerDps_x10(1310),
          timeConstant_ms(500), rejectThreshold_mg(50), rejectHold_ms(200), rejectTimeout_ms(5000),
          stillGyro_cdps(100), stillAccel_mg(20), stillTime_ms(80), biasTimeConstant_s(8) {}
};

class AngleEstimator {
public:
    // constexpr and, on the AVR, every byte zero: a global estimator (or
    // one inside a global MPU6050Gravity) needs neither constructor code
    // nor initial data in flash. Zero is a valid state: no attitude yet
    // (EST_INITIALISING), no settings (begin() gives them).
    constexpr AngleEstimator()
        :
#ifndef __AVR__
          rateGain_{0, 16}, errGain_{0, 16}, rollErrGain_{0, 16},
#endif
          roll_(0), pitch_(0), yaw_(0), tilt_{0, 0, 0, 0}, sec_(0),
          rateMant_(0), rateS2_(0), errS2_(0), rollErrS2_(0), phase_(0), errMant_(0),
          rejectCounts_(0), stillAccel_(0), rejectSamples_(0), holdSamples_(0), rejectCount_(0),
          holdCount_(0), stillGyro_(0), stillSamples_(0), stillCount_(0), biasShift_(0), biasAxis_(0),
          flags_(0), bias_q16_(), biasStep_(), attitude_(false)
    {
    }

    // Convert the settings (a few divisions: set-up only) and reset().
    // Ok, or BadArgument (period 0 or above 256000 us, a scale of 0, tau
    // below 10 ms) leaving everything as it was.
    EstStatus begin(const EstimatorSettings &settings);

    // Forget the attitude (EST_INITIALISING) and the stillness count; the
    // gyro bias is kept.
    void reset();

    // Gyro bias in counts (e.g. Mpu6050Calibration::gyroBias), subtracted
    // from every sample and refined while still.
    void setGyroBias(const int16_t biasCounts[3]);
    // The tracked bias, in 1/256 count.
    int32_t gyroBias_q8(uint8_t axis) const;

    // Set roll and pitch from a gravity reading (counts, bias-free: e.g. the
    // mean of the calibration samples), yaw to 0; ends EST_INITIALISING.
    void initFromAccel(int16_t ax, int16_t ay, int16_t az);

    // One sample. accel: accelerometer counts with offsets removed; gyro: raw
    // gyro counts (the bias is removed here); linearPrev: the gravity-free
    // acceleration of the previous sample in counts (any axes: only its size
    // is used), or nullptr to disable rejection for this sample. A sample
    // taken while EST_INITIALISING sets the attitude from the accelerometer
    // alone. Returns the flags of the new estimate (also flags()).
    uint8_t update(const int16_t accel[3], const int16_t gyro[3], const int32_t *linearPrev);

    // The estimate. Binary angles (65536 per turn, fixed_point.h) and
    // centi-degrees (rounded): roll -18000..18000, pitch -9000..9000, yaw
    // -18000..18000.
    bangle_t roll() const { return upperHalf(roll_); }
    bangle_t pitch() const { return upperHalf(pitch_); }
    bangle_t yaw() const { return upperHalf(yaw_); }
    int16_t roll_cdeg() const { return fxAngleToCentideg(roll()); }
    int16_t pitch_cdeg() const { return fxAngleToCentideg(pitch()); }
    int16_t yaw_cdeg() const { return fxAngleToCentideg(yaw()); }
    // The paper's angles: alpha = roll, beta = -pitch (binary angles).
    bangle_t alpha() const { return roll(); }
    bangle_t beta() const { return (bangle_t)(0u - (uint16_t)pitch()); }
    // Full-resolution angles: 2^32 per turn.
    uint32_t roll32() const { return roll_; }
    uint32_t pitch32() const { return pitch_; }
    uint32_t yaw32() const { return yaw_; }

    // Sine and cosine of roll and pitch of the estimate (Q14, as fxSinQ14
    // and fxCosQ14 give them for roll() and pitch()), valid after
    // initFromAccel() or update(): the exact levelling reuses them
    // (gcCompensateTilt) instead of computing them again.
    const FxTilt &tilt() const { return tilt_; }

    uint8_t flags() const { return attitude_ ? flags_ : (uint8_t)(flags_ | EST_INITIALISING); }
    bool still() const { return (flags_ & EST_STILL) != 0; }

private:
    // The upper 16 bits of an angle: on the AVR (little-endian) two byte
    // loads; avr-gcc loads all four bytes for v >> 16 (about 4 cycles more
    // for each angle the pipeline reads per sample).
    static bangle_t upperHalf(const uint32_t &v)
    {
#ifdef __AVR__
        bangle_t h;
        memcpy(&h, reinterpret_cast<const uint8_t *>(&v) + 2, sizeof h);
        return h;
#else
        return (bangle_t)(v >> 16);
#endif
    }
    void splitBias();
    void stepC(struct EstKinIO &io, const int16_t g[3]);
    uint8_t updateC(const int16_t a[3], const int16_t g[3], const int32_t *lin) __attribute__((noinline));
    uint8_t initStep(const int16_t a[3]) __attribute__((noinline));

    // Settings, converted, for the C form of the step (the host's; the
    // assembly's own forms of them follow: no RAM for these on the AVR).
#ifndef __AVR__
    FxGain rateGain_;        // Q10 counts per sample -> binary-angle-32 units
    FxGain errGain_;         // 4T / (tau + 4T), from a Q14-count tilt error (each angle is corrected every fourth sample)
    FxGain rollErrGain_;     // the same for a Q10-count error
#endif

    // Everything update() reads per sample, in this order: the assembly
    // step of estimator.cpp reaches it through one pointer (&roll_) at
    // fixed offsets (in brackets; checked there).
    uint32_t roll_, pitch_, yaw_;   // [0, 4, 8] 2^32 per turn
    // The trigonometry of the estimate (sec: Q12, clamped at 85 deg),
    // computed at the end of each update() for the next one's kinematics
    // and tilt correction (and the pipeline's levelling: tilt()).
    FxTilt tilt_;                   // [12, 14, 16, 18] sin, cos roll, sin, cos pitch
    uint16_t sec_;                  // [20]
    uint16_t rateMant_;             // [22] rateGain_.mant ...
    uint8_t rateS2_;                // [24] ... and its shift - 16; 0: a gain outside the assembly's range
    uint8_t errS2_;                 // [25] errGain_.shift - 16
    uint8_t rollErrS2_;             // [26] rollErrGain_.shift - 16 (-2 = 0xFE, -1 and 0 taken too)
    uint8_t phase_;                 // [27] 0..3, advanced every sample: 1 corrects pitch, 3 roll
    uint16_t errMant_;              // [28] errGain_.mant = rollErrGain_.mant
    int32_t rejectCounts_;          // [30] linear-acceleration threshold, counts (0: off)
    int32_t stillAccel_;            // [34] stillness threshold, counts
    uint16_t rejectSamples_;        // [38] recovery after this many rejected samples
    uint16_t holdSamples_;          // [40] rejection held this many samples after the threshold
    uint16_t rejectCount_;          // [42]
    uint16_t holdCount_;            // [44]
    int16_t stillGyro_;             // [46] stillness threshold, counts
    uint16_t stillSamples_;         // [48]
    uint16_t stillCount_;           // [50]
    uint8_t biasShift_;             // [52] EMA of the bias: 2^-biasShift per update, one axis per even-phase still sample (0: off)
    uint8_t biasAxis_;              // [53] the axis whose bias the next update changes
    uint8_t flags_;                 // [54]
    int32_t bias_q16_[3];           // [55] gyro bias, 1/65536 count
    // The bias per axis as the per-sample step uses it, side by side so that
    // one pointer walks all three axes.
    struct BiasStep {
        int16_t whole;              // the bias as whole counts (floor) ...
        uint8_t frac;               // ... plus this many 1/256 count
        uint8_t acc;                // sigma-delta remainder of the bias, 1/256 count
    };
    BiasStep biasStep_[3];          // [67]
    bool attitude_;                 // false: EST_INITIALISING (the next update() initialises)
};

#endif
