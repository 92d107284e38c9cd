// Velocity and displacement (see integrator.h).
#include "integrator.h"
#include "fixed_mul.h"

namespace {

// a + b saturated at the int32 limits, INT_SATURATED in flags when it is.
inline int32_t addSat(int32_t a, int32_t b, uint8_t &flags)
{
    int32_t r;
    if (__builtin_add_overflow(a, b, &r)) {
        flags |= INT_SATURATED;
        return a < 0 ? INT32_MIN : INT32_MAX;
    }
    return r;
}

// v clamped to int16, INT_SATURATED in flags when it is.
inline int16_t sat16(int32_t v, uint8_t &flags)
{
    if (v > INT16_MAX) {
        flags |= INT_SATURATED;
        return INT16_MAX;
    }
    if (v < INT16_MIN) {
        flags |= INT_SATURATED;
        return INT16_MIN;
    }
    return (int16_t)v;
}

// round(v / 2^14) (halves up) for |v| < 2^31 - 2^13: a byte move and a
// 2-bit shift instead of a 14-step loop (floor(x / 2^14) = 4 floor(x / 2^16)
// + floor((x mod 2^16) / 2^14)).
inline int32_t roundQ14(int32_t v)
{
    const int32_t x = v + 8192;
    return (x >> 16) * 4 + (int32_t)((uint16_t)x >> 14);
}

int32_t divRound1000(int32_t v)
{
    return (v >= 0 ? v + 500 : v - 500) / 1000;
}

}  // namespace

MotionIntegrator::MotionIntegrator() : flags_(0)
{
    velGain_.mant = 0;
    velGain_.shift = 16;
    posGain_ = velGain_;
    reset();
}

IntStatus MotionIntegrator::begin(uint32_t period_us, uint16_t lsbPerG)
{
    if (period_us == 0 || period_us > 256000UL || lsbPerG == 0) return IntStatus::BadArgument;
    // dv [um/s] = counts / lsbPerG * 9.80665 m/s^2 * T
    //           = counts * 980665 * T_us / (lsbPerG * 100000).
    // (standard gravity, 9.80665 m/s^2: the MPU-6050's g is the standard one.)
    FxGain v, p;
    fxGainFromRatio((uint64_t)980665UL * period_us, (uint32_t)lsbPerG * 100000UL, 0, v);
    // dx [um] = v [um/s] * T_us / 1e6.
    fxGainFromRatio(period_us, 1000000UL, 0, p);
    velGain_ = v;
    posGain_ = p;
    reset();
    return IntStatus::Ok;
}

void MotionIntegrator::reset()
{
    for (uint8_t i = 0; i < 3; ++i) vel_[i] = pos_[i] = accWorld_[i] = 0;
    flags_ = 0;
}

uint8_t MotionIntegrator::update(const int32_t lin[3], bangle_t yaw, bool still)
{
    uint8_t flags = 0;
    // The horizontal components as 16-bit counts (+-2 g at the +-2 g range,
    // where the sensor's own axes saturate; clamped and flagged beyond), so
    // the turn below is four 16x16-bit products.
    const int16_t lx = sat16(lin[0], flags);
    const int16_t ly = sat16(lin[1], flags);
    const int16_t lz = sat16(lin[2], flags);
    // Levelled frame to world: turn by the heading, Rz(yaw). One table walk
    // gives |sin| and |cos| in Q15 (fxSinCosMag).
    uint16_t sm, cm;
    const uint8_t neg = fxSinCosMag(yaw, sm, cm);
    // Q15 magnitudes up to 32768 do not fit int16: halve them (Q14).
    const int16_t sy = (int16_t)((neg & FX_SIN_NEGATIVE) ? -(int16_t)((sm + 1u) >> 1) : (int16_t)((sm + 1u) >> 1));
    const int16_t cy = (int16_t)((neg & FX_COS_NEGATIVE) ? -(int16_t)((cm + 1u) >> 1) : (int16_t)((cm + 1u) >> 1));
    // Q14 products rounded back to counts (|sum| <= 2^30: no overflow).
    int16_t acc[3];
    acc[0] = sat16(roundQ14(fxMulSS(lx, cy) - fxMulSS(ly, sy)), flags);
    acc[1] = sat16(roundQ14(fxMulSS(lx, sy) + fxMulSS(ly, cy)), flags);
    acc[2] = lz;

    for (uint8_t i = 0; i < 3; ++i) {
        accWorld_[i] = acc[i];
        if (still) {
            vel_[i] = 0;
        } else {
            vel_[i] = addSat(vel_[i], fxMulGain16(acc[i], velGain_), flags);
        }
        // Semi-implicit Euler: the position takes the updated velocity.
        pos_[i] = addSat(pos_[i], fxMulGainInline(vel_[i], posGain_), flags);
    }
    if (still) flags |= INT_ZERO_VELOCITY;
    flags_ = flags;
    return flags;
}

int32_t MotionIntegrator::velocity_mm_s(uint8_t axis) const
{
    return divRound1000(velocity_um_s(axis));
}

int32_t MotionIntegrator::position_mm(uint8_t axis) const
{
    return divRound1000(position_um(axis));
}
