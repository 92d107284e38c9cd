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

// round(v / 2^14) (halves up) clamped to int16, INT_SATURATED in flags when
// clamped: with x = v + 2^13, floor(x / 2^14) fits int16 exactly when
// -2^29 <= x < 2^29, and then it is the high half of 4x (two shifts and a
// byte move, no 14-step loop).
inline int16_t q14ToCountsSat(int32_t v, uint8_t &flags)
{
    const int32_t x = v + 8192;
    if (x >= 536870912L) {
        flags |= INT_SATURATED;
        return INT16_MAX;
    }
    if (x < -536870912L) {
        flags |= INT_SATURATED;
        return INT16_MIN;
    }
    return (int16_t)(((uint32_t)x << 2) >> 16);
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
    velShift1_ = 15;
    velHi_ = 0;
    velLo_ = 0;
    posMode_ = POS_GENERAL;
    posShift2_ = 0;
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
    if (v.shift > 32) {   // below 2^-32 um/s per count: not reachable from valid settings
        v.mant = 0;
        v.shift = 16;
    }
    velGain_ = v;
    velShift1_ = v.shift ? (uint8_t)(v.shift - 1) : 0xFF;
    {
        // M = mant 2^(16 - shift) for the byte-aligned step (velStep).
        const uint32_t m = v.shift >= 9 && v.shift <= 16 ? (uint32_t)v.mant << (16 - v.shift) : 0;
        velHi_ = (uint16_t)(m >> 16);
        velLo_ = (uint16_t)m;
    }
    // The per-sample position step's fast form needs 17 <= shift <= 32
    // (T of 125 us .. 256 ms gives 28 .. 20); anything else takes
    // fxMulGain itself.
    if (p.shift > 16 && p.shift <= 32) {
        posMode_ = POS_SHIFT_SMALL;
        posShift2_ = (uint8_t)(p.shift - 16);
    } else {
        posMode_ = POS_GENERAL;
        posShift2_ = 0;
    }
    reset();
    return IntStatus::Ok;
}

void MotionIntegrator::reset()
{
    for (uint8_t i = 0; i < 3; ++i) vel_[i] = pos_[i] = accWorld_[i] = 0;
    flags_ = 0;
}

inline __attribute__((always_inline)) int32_t MotionIntegrator::velStep(int16_t acc) const
{
    // round(acc * mant / 2^shift), halves up, for any shift: the exact
    // product fits an int32; the shift goes by whole bytes first (fxShrVar)
    // and the rounding bit is the last one shifted out (nested floors), so
    // nothing overflows.
    const int32_t p = fxMulSU(acc, velGain_.mant);
    if (velShift1_ == 0xFF) return p;
    const int32_t u = fxShrVar(p, velShift1_);
    return (u >> 1) + (u & 1);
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
    // gives |sin| and |cos| in Q15 (fxSinCosMagInline).
    uint16_t sm, cm;
    const uint8_t neg = fxSinCosMagInline((uint16_t)yaw, sm, cm);
    // Q15 magnitudes up to 32768 do not fit int16: halve them (Q14).
    const int16_t sy = (int16_t)((neg & FX_SIN_NEGATIVE) ? -(int16_t)((sm + 1u) >> 1) : (int16_t)((sm + 1u) >> 1));
    const int16_t cy = (int16_t)((neg & FX_COS_NEGATIVE) ? -(int16_t)((cm + 1u) >> 1) : (int16_t)((cm + 1u) >> 1));
    // Q14 products rounded back to counts (|sum| <= 2^30: no overflow).
    int16_t acc[3];
    acc[0] = q14ToCountsSat(fxMulSS(lx, cy) - fxMulSS(ly, sy), flags);
    acc[1] = q14ToCountsSat(fxMulSS(lx, sy) + fxMulSS(ly, cy), flags);
    acc[2] = lz;

    // Velocity, then position (semi-implicit Euler: the position takes the
    // updated velocity). The form of each step is chosen once per sample,
    // outside the loops, with the gain in registers: short loops that keep
    // few 32-bit values live, so nothing spills to the stack.
    for (uint8_t i = 0; i < 3; ++i) accWorld_[i] = acc[i];
    if (still) {
        for (uint8_t i = 0; i < 3; ++i) vel_[i] = 0;
        flags |= INT_ZERO_VELOCITY;
    } else if (velShift1_ >= 8 && velShift1_ <= 15) {
        // Gain shift 9..16 (0.5 to 64 um/s per count: 1 and 2 ms at +-2 g
        // and the usual rates): with M = mant 2^(16 - shift) = velHi_ 2^16 +
        // velLo_ (velHi_ <= 127), acc * mant / 2^shift = acc * M / 2^16 and
        // rounding that by 2^16 is a byte move: two 16x16-bit products, no
        // bit loop, the same bits. acc * velLo_ + 2^15 < 2^31: no overflow.
        const uint16_t hi = velHi_, lo = velLo_;
        for (uint8_t i = 0; i < 3; ++i) {
            const int32_t dv = fxMulSU(acc[i], hi) + ((fxMulSU(acc[i], lo) + 32768L) >> 16);
            vel_[i] = addSat(vel_[i], dv, flags);
        }
    } else {
        for (uint8_t i = 0; i < 3; ++i) vel_[i] = addSat(vel_[i], velStep(acc[i]), flags);
    }
    if (posMode_ == POS_SHIFT_SMALL) {
        // Gain shift 17..32, which every valid period gives (125 us ..
        // 256 ms: 28 .. 17): fxMulGainShr, one assembly block on the AVR.
        const uint16_t m = posGain_.mant;
        const uint8_t s2 = posShift2_;
        for (uint8_t i = 0; i < 3; ++i) {
            const int32_t v = vel_[i];
            if (v != 0) pos_[i] = addSat(pos_[i], fxMulGainShr(v, m, s2), flags);
        }
    } else {
        for (uint8_t i = 0; i < 3; ++i) pos_[i] = addSat(pos_[i], fxMulGain(vel_[i], posGain_), flags);
    }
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
