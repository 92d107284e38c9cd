// Velocity and displacement from the gravity-free acceleration.
//
// The paper's purpose (Glebov-Avilov and Polevoda 2024, introduction): with
// gravity removed from the axes, integrating the accelerometer gives a more
// accurate velocity and displacement. This module integrates the linear
// acceleration of the compensation module (levelled frame, counts) twice, in
// world axes: the levelled frame is turned by the estimator's yaw, so X and
// Y stay those of the start however the body turns.
//
// Integration drifts: any leftover acceleration error grows linearly in
// velocity and quadratically in position. Zero-velocity updates contain it:
// whenever the estimator says the sensor is still, velocity is set to zero
// (a body at rest does not move). A body moving at constant speed without
// any rotation or vibration looks still too and is stopped: an IMU alone
// cannot tell the two apart.
//
// Units inside: micrometres per second and micrometres in int32 (+-2147 m/s,
// +-2147 m), rounded to nearest on every step (no systematic drift from
// truncation). Gains come from the sample period once, in begin().
// Cost on the ATmega328P (make bench, worst case): about 1,200 cycles a
// sample.
#ifndef MPU6050GRAVITY_INTEGRATOR_H
#define MPU6050GRAVITY_INTEGRATOR_H

#include <stdint.h>
#include "fixed_point.h"
#include "fixed_wide.h"

static const uint8_t INT_ZERO_VELOCITY = 0x01;   // velocity set to zero this sample (still)
static const uint8_t INT_SATURATED = 0x02;       // velocity or position reached the int32 limit

enum class IntStatus : uint8_t {
    Ok = 0,
    BadArgument   // period 0 or above 256000 us, or scale 0; unchanged
};

class MotionIntegrator {
public:
    // constexpr and every byte zero: a global integrator needs neither
    // constructor code nor initial data in flash. Until begin() its gains
    // are zero: update() integrates nothing.
    constexpr MotionIntegrator()
        : velGain_{0, 0}, posGain_{0, 0}, velShift1_(0), velHi_(0), velLo_(0), velMode_(VEL_ALIGNED),
          posShift2_(0), vel_(), pos_(), accWorld_(), flags_(0)
    {
    }

    // samplePeriod_us: 125..256000; accelLsbPerG: counts per g (16384 at
    // +-2 g). Ok or BadArgument. Calls reset().
    IntStatus begin(uint32_t samplePeriod_us, uint16_t accelLsbPerG);

    // Velocity and position back to zero.
    void reset();

    // One sample. linearLevel: gravity-free acceleration in the levelled
    // frame (GcResult::linear), counts; yaw: heading of that frame (the
    // estimator's yaw); still: the sensor is at rest (zero-velocity update).
    // Returns INT_* flags.
    uint8_t update(const int32_t linearLevel[3], bangle_t yaw, bool still);

    // World-frame values (X, Y of the start heading, Z up).
    int32_t velocity_um_s(uint8_t axis) const { return axis < 3 ? vel_[axis] : 0; }
    int32_t position_um(uint8_t axis) const { return axis < 3 ? pos_[axis] : 0; }
    // Rounded to mm/s and mm (a division each: call at the output rate).
    int32_t velocity_mm_s(uint8_t axis) const;
    int32_t position_mm(uint8_t axis) const;
    // The last world-frame acceleration integrated, counts (each axis
    // clamped to int16, INT_SATURATED when it was).
    int32_t accelWorld(uint8_t axis) const { return axis < 3 ? accWorld_[axis] : 0; }
    uint8_t flags() const { return flags_; }

private:
    FxGain velGain_;   // counts per sample -> um/s
    FxGain posGain_;   // um/s per sample -> um
    // Per-sample forms of the gains, from begin(). Velocity, by its shift:
    // 0..16 (VEL_ALIGNED): velHi_, velLo_ = the halves of mant 2^(16 -
    // shift) (velHi_ up to 65535 at shift 0); 17..32 (VEL_SHIFT): velLo_ =
    // mant, velHi_ = shift - 16. Position: its shift is 17..35 for every
    // valid period (posShift2_ = shift - 16, 1..19).
    static const uint8_t VEL_ALIGNED = 0;
    static const uint8_t VEL_SHIFT = 2;   // bit 1: bit 0 is the still flag in fx_int_update
    uint8_t velShift1_;   // velGain_.shift - 1 (0xFF: shift 0)
    uint16_t velHi_, velLo_;
    uint8_t velMode_;
    uint8_t posShift2_;
#ifndef __AVR__
    // The C form of the velocity and position steps (the AVR's is
    // fx_int_update, integrator.cpp).
    int32_t velStep(int16_t acc) const;
    uint8_t steps(bool still, uint8_t flags) __attribute__((noinline));
#endif
    int32_t vel_[3];
    int32_t pos_[3];
    int32_t accWorld_[3];
    uint8_t flags_;
};

#endif
