// Velocity and displacement (see integrator.h).
#include "integrator.h"
#include "fixed_mul.h"

namespace {

int32_t addSat(int32_t a, int32_t b, uint8_t &flags)
{
    uint8_t sat = 0;
    const int32_t r = fxAddSat32(a, b, sat);
    if (sat) flags |= INT_SATURATED;
    return r;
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
    int16_t lx, ly, lz;
    {
        uint8_t sat = 0;
        lx = fxSat16(lin[0], sat);
        ly = fxSat16(lin[1], sat);
        lz = fxSat16(lin[2], sat);
        if (sat) flags |= INT_SATURATED;
    }
    // Levelled frame to world: turn by the heading, Rz(yaw). One table walk
    // gives |sin| and |cos| in Q15 (fxSinCosMag).
    uint16_t sm, cm;
    const uint8_t neg = fxSinCosMag(yaw, sm, cm);
    // Q15 magnitudes up to 32768 do not fit int16: halve them (Q14).
    const int16_t sy = (int16_t)((neg & FX_SIN_NEGATIVE) ? -(int16_t)((sm + 1u) >> 1) : (int16_t)((sm + 1u) >> 1));
    const int16_t cy = (int16_t)((neg & FX_COS_NEGATIVE) ? -(int16_t)((cm + 1u) >> 1) : (int16_t)((cm + 1u) >> 1));
    // Q14 products rounded back to counts: (v + 2^13) >> 14 (floor).
    int16_t acc[3];
    {
        uint8_t sat = 0;
        acc[0] = fxSat16((fxMulSS(lx, cy) - fxMulSS(ly, sy) + 8192) >> 14, sat);
        acc[1] = fxSat16((fxMulSS(lx, sy) + fxMulSS(ly, cy) + 8192) >> 14, sat);
        acc[2] = lz;
        if (sat) flags |= INT_SATURATED;
    }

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
