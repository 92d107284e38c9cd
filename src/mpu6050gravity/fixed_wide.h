// Wide fixed-point products for 32-bit state scaled by 16-bit gains.
//
// The angle estimator and the integrator keep their state in 32 bits (binary
// angles of 2^32 per turn, micrometres) and scale it by gains that are set
// once from physical settings. A gain is stored as a 16-bit mantissa and a
// right shift (FxGain: value = mant / 2^shift), so that every product is two
// 16x16-bit multiplies on the AVR (its MUL instruction is 8x8) instead of a
// 32x32-bit or 64-bit one, and gives the same bits on the host.
//
// All functions here are exact integer formulas: no rounding other than the
// one stated, identical on the AVR and the host (right shifts of negative
// values are arithmetic in GCC on both targets; nothing shifts a negative
// value left).
#ifndef MPU6050GRAVITY_FIXED_WIDE_H
#define MPU6050GRAVITY_FIXED_WIDE_H

#include <stdint.h>
#include "fixed_mul.h"

// A positive gain mant / 2^shift. mant in [32768, 65535] when normalised by
// fxGainFromRatio (16 significant bits: relative error at most 2^-16 =
// 1.5e-5), shift in [0, 62]; mant = 0 is the gain 0.
struct FxGain {
    uint16_t mant;
    uint8_t shift;
};

// round(a * m / 2^shift) with halves rounded toward +infinity, for any int32
// a and any uint16 m. The exact product needs 48 bits; it is formed from two
// 16x16-bit products. shift in [16, 62]: exact to that rounding (the result
// always fits: |a| * m / 2^16 < 2^31). shift in [0, 15] (gains of 1 or
// more): exact to the same rounding, saturated at the int32 limits instead
// of wrapping (this case uses a 64-bit sum: keep it off per-sample paths
// where speed matters).
int32_t fxMulGain(int32_t a, FxGain g);

// round(a * m / 2^shift) (halves up) for a 16-bit a: the exact product fits
// 32 bits, so any shift in [0, 62] is exact and cheap (one 16x16 product and
// one shift).
int32_t fxMulGain16(int16_t a, FxGain g);

// Same with a signed 16-bit factor: round(a * b / 2^shift), b in
// [-32767, 32767] (INT16_MIN is taken as -32767), shift in [16, 62]: the
// product with |b| rounded half up, negated when b < 0.
int32_t fxMulS16(int32_t a, int16_t b, uint8_t shift);

// v >> s (arithmetic: floor) for s in [0, 31], by whole bytes first: a
// variable shift is a loop of one bit per pass on the AVR (about 7 cycles a
// bit for an int32), a constant shift by 8 is a register move.
static inline __attribute__((always_inline)) int32_t fxShrVar(int32_t v, uint8_t s)
{
    if (s & 16) v >>= 16;
    if (s & 8) v >>= 8;
    return v >> (s & 7);
}

// round(a * m / 2^(16 + s2)), halves up, for any int32 a, uint16 m and s2 in
// [1, 31]: fxMulGain(a, {m, 16 + s2}), the same bits (beyond 16 the bit
// steps after the byte move just take longer). On the AVR one
// assembly block: the 48-bit product by eight unsigned MULs (only its bytes
// 1..5 are kept: byte 0 cannot carry into the result) and the sign
// correction, then a byte move when s2 >= 8,
// the remaining bits one at a time, and the last bit shifted out (bit s2 - 1)
// added back: floor(t / 2^s2) + that bit = floor((t + 2^(s2-1)) / 2^s2) with
// t = floor(a m / 2^16) (nested floors). About 75 cycles instead of about 140
// for the C form (two product blocks, fxShrVar, the rounding, and the
// register moves between them).
static inline __attribute__((always_inline)) int32_t fxMulGainShr(int32_t a, uint16_t m, uint8_t s2)
{
#ifdef __AVR__
    int32_t t;
    uint8_t lo, z;
    __asm__("clr  %[z]\n\t"
            "mul  %A[a], %A[m]\n\t"     // bytes 0-1: keep byte 1
            "mov  %[lo], r1\n\t"
            "mul  %B[a], %B[m]\n\t"     // bytes 2-3
            "movw %A[t], r0\n\t"
            "mul  %D[a], %B[m]\n\t"     // bytes 4-5 (a's top byte unsigned here)
            "movw %C[t], r0\n\t"
            "mul  %A[a], %B[m]\n\t"     // bytes 1-2
            "add  %[lo], r0\n\t"
            "adc  %A[t], r1\n\t"
            "adc  %B[t], %[z]\n\t"
            "adc  %C[t], %[z]\n\t"
            "adc  %D[t], %[z]\n\t"
            "mul  %B[a], %A[m]\n\t"     // bytes 1-2
            "add  %[lo], r0\n\t"
            "adc  %A[t], r1\n\t"
            "adc  %B[t], %[z]\n\t"
            "adc  %C[t], %[z]\n\t"
            "adc  %D[t], %[z]\n\t"
            "mul  %C[a], %A[m]\n\t"     // bytes 2-3
            "add  %A[t], r0\n\t"
            "adc  %B[t], r1\n\t"
            "adc  %C[t], %[z]\n\t"
            "adc  %D[t], %[z]\n\t"
            "mul  %C[a], %B[m]\n\t"     // bytes 3-4
            "add  %B[t], r0\n\t"
            "adc  %C[t], r1\n\t"
            "adc  %D[t], %[z]\n\t"
            "mul  %D[a], %A[m]\n\t"     // bytes 3-4
            "add  %B[t], r0\n\t"
            "adc  %C[t], r1\n\t"
            "adc  %D[t], %[z]\n\t"
            "clr  r1\n\t"
            // Unsigned so far: a negative a is a + 2^32 as unsigned, so
            // take m 2^32 back off (m 2^16 in t). Plain MULs take any
            // registers (MULS/MULSU only r16..r23: too few in big callers).
            "sbrs %D[a], 7\n\t"
            "rjmp 3f\n\t"
            "sub  %C[t], %A[m]\n\t"
            "sbc  %D[t], %B[m]\n"
            "3:\n\t"
            // t = floor(a m / 2^16); now round(t / 2^s2).
            "cpi  %[s], 8\n\t"
            "brlo 1f\n\t"
            "mov  %[lo], %A[t]\n\t"     // a whole byte: moves, sign fill
            "mov  %A[t], %B[t]\n\t"
            "mov  %B[t], %C[t]\n\t"
            "mov  %C[t], %D[t]\n\t"
            "clr  %D[t]\n\t"
            "sbrc %C[t], 7\n\t"
            "com  %D[t]\n\t"
            "subi %[s], 8\n\t"
            "brne 1f\n\t"
            "lsl  %[lo]\n\t"            // s2 = 8: C = bit 7 of the byte dropped
            "rjmp 2f\n"
            "1:\n\t"
            "asr  %D[t]\n\t"
            "ror  %C[t]\n\t"
            "ror  %B[t]\n\t"
            "ror  %A[t]\n\t"
            "dec  %[s]\n\t"            // DEC leaves C alone
            "brne 1b\n"
            "2:\n\t"
            "adc  %A[t], %[z]\n\t"      // + the last bit shifted out
            "adc  %B[t], %[z]\n\t"
            "adc  %C[t], %[z]\n\t"
            "adc  %D[t], %[z]\n\t"
            : [t] "=&r"(t), [lo] "=&r"(lo), [z] "=&r"(z), [s] "+d"(s2)
            : [a] "r"(a), [m] "r"(m));
    (void)lo;
    (void)z;
    return t;
#else
    const int32_t t = fxMulSU((int16_t)((uint32_t)a >> 16), m) + (int32_t)(fxMulUU((uint16_t)a, m) >> 16);
    const int32_t u = t >> (s2 - 1);
    return (u >> 1) + (u & 1);
#endif
}

// fxMulGain inlined for the per-sample path: the same result (it calls
// fxMulGain itself for shift <= 16), without a call: fxMulGainShr for
// shifts 17..32, the C form beyond.
static inline __attribute__((always_inline)) int32_t fxMulGainInline(int32_t a, FxGain g)
{
    if (g.shift <= 16) return fxMulGain(a, g);
    const uint8_t s2 = (uint8_t)(g.shift - 16);
    if (s2 <= 16) return fxMulGainShr(a, g.mant, s2);
    const int16_t hi = (int16_t)((uint32_t)a >> 16);
    const uint16_t lo = (uint16_t)a;
    const int32_t t = fxMulSU(hi, g.mant) + (int32_t)(fxMulUU(lo, g.mant) >> 16);
    if (s2 >= 32) return 0;
    const int32_t u = fxShrVar(t, (uint8_t)(s2 - 1));
    return (u >> 1) + (u & 1);
}

// fxSinCosMag (fixed_point.h) inline: |sin a|, |cos a| in Q15 and the
// FX_SIN_NEGATIVE / FX_COS_NEGATIVE bits, the same values and the same steps
// (two quarter-wave interpolations, fxQuarterSin; the quadrant swaps them and
// sets the signs). For the per-sample paths: no call, and the magnitudes stay
// in registers instead of going through memory (about 60 cycles less a
// call, 2 x 24 instructions more flash at each use).
static inline __attribute__((always_inline)) uint8_t fxSinCosMagInline(uint16_t a, uint16_t &sinMag,
                                                                       uint16_t &cosMag)
{
    const uint8_t q = (uint8_t)((uint8_t)(a >> 8) >> 6);   // quadrant 0..3
    const uint16_t x = a & 0x3FFFu;
    const uint16_t s0 = fxQuarterSin(x);                       // sin x
    const uint16_t c0 = fxQuarterSin((uint16_t)(16384u - x));  // cos x = sin(90 deg - x)
    // sin(q 90 + x), cos(q 90 + x): q=0 (s, c), 1 (c, -s), 2 (-s, -c), 3 (-c, s).
    if (q & 1) {
        sinMag = c0;
        cosMag = s0;
    } else {
        sinMag = s0;
        cosMag = c0;
    }
    uint8_t neg = (q & 2) ? 0x01 : 0;          // FX_SIN_NEGATIVE: quadrants 2, 3
    if ((uint8_t)(q + 1) & 2) neg |= 0x02;     // FX_COS_NEGATIVE: quadrants 1, 2
    return neg;
}

// round(a * b / 2^14) for any int32 a and a Q14 factor b (e.g. a sine from
// fxSinQ14, [-16384, 16384]), halves rounded toward +infinity; saturated at
// the int32 limits (only |b| > 1.0 can get there). Two 16x16-bit products:
// the per-sample form of a rotation by a Q14 sine or cosine.
int32_t fxMulQ14(int32_t a, int16_t b);

// The gain num / den for a 64-bit num = numHi 2^32 + numLo and a 32-bit den
// (den > 0), normalised to a mantissa in [32768, 65535]: mant = round(num *
// 2^shift / den). For set-up code (a bit-by-bit division: a few thousand
// cycles on the AVR). The gain is num / den / 2^extraShift (extraShift may
// be negative: a multiplication by 2^-extraShift). Returns true with {0, 16}
// for num == 0 (gain zero) and for gains below 2^-47; false for den == 0 and
// for a gain of 2^16 or more (shift would be negative), which is clamped to
// {65535, 0}. The numerator comes in 32-bit halves: on the AVR uint64_t
// shifts, compares and products are libgcc calls (__lshrdi3, __cmpdi2,
// __umulsidi3: about 0.2 KB), and callers can form their numerators from
// 32-bit products.
bool fxGainFromRatio(uint32_t numHi, uint32_t numLo, uint32_t den, int8_t extraShift, FxGain &out);

// The same for a uint64_t numerator (taking its halves needs no libgcc
// call).
static inline bool fxGainFromRatio(uint64_t num, uint32_t den, int8_t extraShift, FxGain &out)
{
    return fxGainFromRatio((uint32_t)(num >> 32), (uint32_t)num, den, extraShift, out);
}

#endif
