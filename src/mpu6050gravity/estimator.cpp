// Complementary-filter angle estimator (see estimator.h).
#include "estimator.h"

namespace {

// 90 and 180 deg in 2^32-per-turn units.
const uint32_t kAngle90 = 0x40000000UL;
const uint32_t kAngle180 = 0x80000000UL;
// cos(85 deg) and cos(80 deg) in Q14: the secant is clamped at 85 deg (its
// value there, 11.5, keeps every product in range), and above 80 deg the
// accelerometer's roll (atan2 of two small components) is not used.
const q14_t kCos85 = 1428;
const q14_t kCos80 = 2845;

int32_t absSat(int32_t v) { return v < 0 ? (v == INT32_MIN ? INT32_MAX : -v) : v; }

// A binary angle of 65536 per turn as 2^32 per turn.
uint32_t widen(bangle_t a) { return (uint32_t)(uint16_t)a << 16; }

// Settings -> counts: value * lsb / divisor, rounded, for set-up only.
int32_t scaleSetting(uint32_t value, uint32_t lsb, uint32_t divisor)
{
    return (int32_t)((value * lsb + divisor / 2) / divisor);
}

}  // namespace

AngleEstimator::AngleEstimator()
    : rejectCounts_(0), rejectSamples_(0), stillGyroQ8_(0), stillAccel_(0), stillSamples_(0),
      biasShift_(0), roll_(0), pitch_(0), yaw_(0), rejectCount_(0), stillCount_(0),
      flags_(EST_INITIALISING)
{
    rateGain_.mant = 0;
    rateGain_.shift = 16;
    blendGain_ = rateGain_;
    for (uint8_t i = 0; i < 3; ++i) bias_q16_[i] = 0;
}

EstStatus AngleEstimator::begin(const EstimatorSettings &s)
{
    if (s.samplePeriod_us == 0 || s.samplePeriod_us > 256000UL || s.accelLsbPerG == 0 ||
        s.gyroLsbPerDps_x10 == 0 || s.timeConstant_ms < 10) {
        return EstStatus::BadArgument;
    }
    // Gyro counts (in 1/256) per sample to 2^32-per-turn units:
    //   2^32 / 360 deg * T / (LSB per deg/s) / 256
    // = T_us * 2^24 / (36e6 * lsb_x10) = T_us * 2^16 / (140625 * lsb_x10),
    // since 36e6 = 2^8 * 140625.
    FxGain rate;
    if (!fxGainFromRatio(s.samplePeriod_us, 140625UL * s.gyroLsbPerDps_x10, -16, rate)) {
        return EstStatus::BadArgument;
    }
    // Blend gain k = T / (tau + T) (the discrete first-order filter whose
    // time constant is tau).
    FxGain blend;
    fxGainFromRatio(s.samplePeriod_us, (uint32_t)s.timeConstant_ms * 1000UL + s.samplePeriod_us, 0,
                    blend);
    rateGain_ = rate;
    blendGain_ = blend;

    const uint32_t perMs = s.samplePeriod_us;   // samples = ms * 1000 / T
    rejectCounts_ = scaleSetting(s.rejectThreshold_mg, s.accelLsbPerG, 1000);
    uint32_t n = ((uint32_t)s.rejectTimeout_ms * 1000UL + perMs / 2) / perMs;
    rejectSamples_ = n > 65535UL ? 65535u : (uint16_t)n;
    // cdps * (lsb_x10 / 10) / 100 counts, in 1/256 count.
    stillGyroQ8_ = scaleSetting((uint32_t)s.stillGyro_cdps * 256UL, s.gyroLsbPerDps_x10, 1000);
    stillAccel_ = scaleSetting(s.stillAccel_mg, s.accelLsbPerG, 1000);
    n = ((uint32_t)s.stillTime_ms * 1000UL + perMs / 2) / perMs;
    stillSamples_ = n == 0 ? 1u : (n > 65535UL ? 65535u : (uint16_t)n);
    // EMA weight 2^-shift with 2^shift samples ~ the bias time constant.
    biasShift_ = 0;
    if (s.biasTimeConstant_s) {
        const uint32_t samples = (uint32_t)s.biasTimeConstant_s * 1000000UL / perMs;
        uint8_t sh = 1;
        while (sh < 20 && ((uint32_t)1 << (sh + 1)) <= samples) ++sh;
        biasShift_ = sh;
    }
    reset();
    return EstStatus::Ok;
}

void AngleEstimator::reset()
{
    roll_ = pitch_ = yaw_ = 0;
    rejectCount_ = 0;
    stillCount_ = 0;
    flags_ = EST_INITIALISING;
}

void AngleEstimator::setGyroBias(const int16_t b[3])
{
    for (uint8_t i = 0; i < 3; ++i) bias_q16_[i] = (int32_t)b[i] * 65536L;
}

int32_t AngleEstimator::gyroBias_q8(uint8_t axis) const
{
    return axis < 3 ? bias_q16_[axis] / 256 : 0;
}

void AngleEstimator::initFromAccel(int16_t ax, int16_t ay, int16_t az)
{
    // Still sensor: f = g (-sin pitch, sin roll cos pitch, cos roll cos pitch).
    const bangle_t r = fxAtan2(ay, az);
    const q14_t sr = fxSinQ14(r), cr = fxCosQ14(r);
    const int32_t den = ((int32_t)ay * sr + (int32_t)az * cr) / 16384;   // |f_yz| >= 0
    roll_ = widen(r);
    pitch_ = widen(fxAtan2(-(int32_t)ax, den));
    yaw_ = 0;
    flags_ = (uint8_t)(flags_ & ~EST_INITIALISING);
}

uint8_t AngleEstimator::update(const int16_t a[3], const int16_t g[3], const int32_t *lin)
{
    if (flags_ & EST_INITIALISING) {
        initFromAccel(a[0], a[1], a[2]);
        flags_ = 0;
        return flags_;
    }
    uint8_t flags = 0;

    // Body rates p, q, r in 1/256 count (bias in 1/65536 count).
    int32_t w[3];
    for (uint8_t i = 0; i < 3; ++i) {
        if (g[i] == INT16_MAX || g[i] == INT16_MIN) flags |= EST_GYRO_SATURATED;
        w[i] = (int32_t)g[i] * 256L - (bias_q16_[i] + 128) / 256;
    }

    // Trigonometry of the current estimate (16-bit angles: 0.0055 deg).
    const q14_t sr = fxSinQ14(roll()), cr = fxCosQ14(roll());
    const q14_t sp = fxSinQ14(pitch());
    q14_t cp = fxCosQ14(pitch());      // >= 0: |pitch| <= 90 deg
    if (cp < kCos85) {
        cp = kCos85;
        flags |= EST_GIMBAL;
    }
    // sec(pitch) = 1 / cp: fxRsqrt of cp^2 (Q28 -> uq30) gives the mantissa
    // m (Q15) and shift with sec = m / 2^(15 - shift), shift in [0, 3].
    int8_t sh;
    const uint16_t secM = fxRsqrt((uint32_t)((int32_t)cp * cp) * 4u, sh);

    // Euler-angle kinematics of R = Rz(yaw) Ry(pitch) Rx(roll):
    //   yaw'   = (q sin roll + r cos roll) / cos pitch
    //   roll'  = p + sin pitch * yaw'
    //   pitch' = q cos roll - r sin roll
    const int32_t t = fxMulQ14(w[1], sr) + fxMulQ14(w[2], cr);
    // t * sec = (16 t) * m / 2^(19 - shift): the factor 16 keeps the shift
    // at 16 or more (the exact 16x16-bit path); |16 t| < 2^28.
    FxGain sec;
    sec.mant = secM;
    sec.shift = (uint8_t)(19 - sh);
    const int32_t yawRate = fxMulGain(t * 16, sec);
    const int32_t rollRate = w[0] + fxMulQ14(yawRate, sp);
    const int32_t pitchRate = fxMulQ14(w[1], cr) - fxMulQ14(w[2], sr);

    roll_ += (uint32_t)fxMulGain(rollRate, rateGain_);
    pitch_ += (uint32_t)fxMulGain(pitchRate, rateGain_);
    yaw_ += (uint32_t)fxMulGain(yawRate, rateGain_);
    // Pitch past +-90 deg: the same attitude is (roll + 180, 180 - pitch,
    // yaw + 180) with |pitch| <= 90 deg.
    if ((int32_t)pitch_ > (int32_t)kAngle90 || (int32_t)pitch_ < -(int32_t)kAngle90) {
        pitch_ = kAngle180 - pitch_;
        roll_ += kAngle180;
        yaw_ += kAngle180;
    }

    // Is the body accelerating? The previous sample's gravity-free
    // acceleration answers (largest axis: no squares, no overflow).
    bool useAccel = true;
    int32_t linMax = 0;
    if (lin) {
        for (uint8_t i = 0; i < 3; ++i) {
            const int32_t m = absSat(lin[i]);
            if (m > linMax) linMax = m;
        }
        if (rejectCounts_ && linMax > rejectCounts_) {
            if (rejectCount_ < rejectSamples_) {
                ++rejectCount_;
                useAccel = false;
                flags |= EST_ACCEL_REJECTED;
            } else {
                flags |= EST_RECOVERING;
            }
        } else {
            rejectCount_ = 0;
        }
    }

    if (useAccel) {
        // Tilt from the accelerometer: roll = atan2(f_y, f_z); pitch =
        // atan2(-f_x, f_y sin roll + f_z cos roll), the second with the
        // estimate's roll (the denominator is |f_yz| when the roll is right,
        // without a square root).
        const int32_t den = (int32_t)a[1] * sr + (int32_t)a[2] * cr;   // Q14
        if (den > 0) {
            const uint32_t pitchAcc = widen(fxAtan2(-(int32_t)a[0] * 16384L, den));
            pitch_ += (uint32_t)fxMulGain((int32_t)(pitchAcc - pitch_), blendGain_);
        }
        if (cp >= kCos80) {
            const uint32_t rollAcc = widen(fxAtan2(a[1], a[2]));
            roll_ += (uint32_t)fxMulGain((int32_t)(rollAcc - roll_), blendGain_);
        }
    }

    // Stillness: every body rate and the linear acceleration small for
    // stillSamples_ samples in a row. Then track the bias (EMA).
    bool quiet = lin != nullptr && linMax < stillAccel_;
    for (uint8_t i = 0; i < 3 && quiet; ++i) quiet = absSat(w[i]) < stillGyroQ8_;
    if (!quiet) {
        stillCount_ = 0;
    } else if (stillCount_ < stillSamples_) {
        ++stillCount_;
    }
    if (stillCount_ >= stillSamples_) {
        flags |= EST_STILL;
        if (biasShift_) {
            for (uint8_t i = 0; i < 3; ++i) {
                // w is small here (below the stillness threshold), so the
                // difference in 1/65536 count cannot overflow.
                const int32_t d = (int32_t)g[i] * 65536L - bias_q16_[i];
                bias_q16_[i] += d >> biasShift_;   // arithmetic shift: floor
            }
        }
    }
    flags_ = flags;
    return flags;
}
