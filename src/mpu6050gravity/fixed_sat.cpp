// Saturating arithmetic (declared in fixed_point.h): clamp instead of wrap,
// with a sticky flag the caller owns. Kept out of fixed_point.cpp because the
// compensation does not use it (its own narrowing, gcSat16, is in
// compensation.cpp).
#include "fixed_point.h"

int16_t fxSat16(int32_t v, uint8_t &sat)
{
    if (v > INT16_MAX) { sat |= FX_SATURATED; return INT16_MAX; }
    if (v < INT16_MIN) { sat |= FX_SATURATED; return INT16_MIN; }
    return (int16_t)v;
}

int16_t fxAddSat16(int16_t a, int16_t b, uint8_t &sat)
{
    return fxSat16((int32_t)a + b, sat);
}

int32_t fxAddSat32(int32_t a, int32_t b, uint8_t &sat)
{
    // Unsigned addition is defined modulo 2^32; overflow happened when both
    // operands have the same sign and the sum has the other one.
    const uint32_t s = (uint32_t)a + (uint32_t)b;
    if ((int32_t)((~((uint32_t)a ^ (uint32_t)b)) & ((uint32_t)a ^ s)) < 0) {
        sat |= FX_SATURATED;
        return a < 0 ? INT32_MIN : INT32_MAX;
    }
    return (int32_t)s;   // modulo conversion (GCC); in range here
}

int32_t fxMacSat32(int32_t acc, int16_t a, int16_t b, uint8_t &sat)
{
    return fxAddSat32(acc, (int32_t)a * b, sat);   // |a * b| <= 2^30: exact
}

int16_t fxMacQ14Sat16(int16_t acc, int16_t a, q14_t b, uint8_t &sat)
{
    // |a * b| <= 2^30; arithmetic shift (GCC): floor, +2^13 rounds half up.
    const int32_t p = ((int32_t)a * b + 8192) >> 14;
    return fxSat16((int32_t)acc + p, sat);
}

q14_t fxMulQ14Sat(q14_t a, q14_t b, uint8_t &sat)
{
    return fxSat16(((int32_t)a * b + 8192) >> 14, sat);
}
