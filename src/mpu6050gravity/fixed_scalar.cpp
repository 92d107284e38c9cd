// fxSinCosMag, single-value sin/cos (Q15, Q14) and 1/sqrt with its table
// (declared in fixed_point.h): the trigonometry of the angle estimator's
// set-up and of the host's C forms, and fxRsqrt. Kept out of fixed_point.cpp
// because the compensation links none of it on the AVR (it calls
// fx_sincos_r itself, and its 1/sqrt is part of the column normalisation in
// compensation.cpp, with a table of its own).
#include "fixed_point.h"
#include "fixed_mul.h"

// 32768 / sqrt(j / 32) - 32768 for j = 8..32 (1/sqrt on [1/4, 1] in steps of
// 1/32, offset by 1.0). Entry j = 8 would be 32768 (2.0 in all): it holds
// 32767 so that the start value stays below 2.0 in a uint16; Newton's step
// removes that 3e-5. Linear interpolation error at most 3 h^2 = 2.9e-3
// (relative 1.5e-3, at 1/4); one Newton step (rsqrtNormalised) takes it to
// 1.5 * (1.5e-3)^2 = 3.4e-6. Read by fxRsqrt (below; declared in
// fixed_mul.h); the compensation's column normalisation has its own
// table (gc_rsqrt_quad, compensation.cpp) and does not use this one.
extern "C" __attribute__((used, externally_visible)) const uint16_t fx_rsqrt_table[25] FX_OWN_FLASH("fx_rsqrt_table") = {
    32767, 29020, 25849, 23121, 20742, 18643, 16773, 15093, 13573, 12189, 10923, 9757,
    8681, 7682, 6752, 5883, 5069, 4305, 3585, 2905, 2262, 1653, 1075, 524,
    0,
};

#ifdef __AVR__
// fxSinCosMag: fx_sincos_r, then the two stores.
// Naked: the body below is the whole function (its own prologue,
// epilogue and ret); a real C++ definition, so that the symbol is
// visible to the linker under LTO too (symbols defined in top-level
// assembly are not).
__attribute__((naked, used, externally_visible, noinline)) FX_OWN_TEXT("fxSinCosMag") uint8_t fxSinCosMag(bangle_t, uint16_t &, uint16_t &)
{
    __asm__ volatile(
        "push r28\n\t"
        "push r29\n\t"
        "push r20\n\t"             // &cosMag
        "push r21\n\t"
        "movw r28, r22\n\t"        // Y = &sinMag
        "call fx_sincos_r\n\t"
        // Signs: sin < 0 in quadrants 2, 3 (bit 7); cos < 0 in 1, 2
        // (bit 7 xor bit 6).
        "clr  r24\n\t"
        "sbrc r19, 7\n\t"
        "ldi  r24, 1\n\t"          // FX_SIN_NEGATIVE
        "mov  r18, r19\n\t"
        "lsl  r18\n\t"
        "eor  r18, r19\n\t"
        "sbrc r18, 7\n\t"
        "ori  r24, 2\n\t"          // FX_COS_NEGATIVE
        "st   Y, r20\n\t"
        "std  Y+1, r21\n\t"
        "pop  r31\n\t"
        "pop  r30\n\t"
        "st   Z, r22\n\t"
        "std  Z+1, r23\n\t"
        "pop  r29\n\t"
        "pop  r28\n\t"
        "ret\n\t");
}
#else
uint8_t fxSinCosMag(bangle_t a, uint16_t &sinMag, uint16_t &cosMag)
{
    const uint16_t u = (uint16_t)a;
    const uint8_t quadrant = (uint8_t)((uint8_t)(u >> 8) >> 6);
    // Quadrants: sin(q*90 + x), cos(q*90 + x) from sin x, cos x.
    //   q=0: ( s,  c)   q=1: ( c, -s)   q=2: (-s, -c)   q=3: (-c,  s)
    uint16_t *toS = &sinMag, *toC = &cosMag;
    if (quadrant & 1) {
        toS = &cosMag;
        toC = &sinMag;
    }
    const uint16_t x = u & 0x3FFFu;
    *toS = fxQuarterSin(x);                        // sin x
    *toC = fxQuarterSin((uint16_t)(16384u - x));   // cos x = sin(90deg - x)
    // Sign bits per quadrant: none, cos, both, sin. sin is negative in
    // quadrants 2, 3 (bit 1 of q); cos in 1, 2 (bit 1 of q + 1).
    uint8_t neg = (quadrant & 2) ? FX_SIN_NEGATIVE : 0;
    if ((uint8_t)(quadrant + 1) & 2) neg |= FX_COS_NEGATIVE;
    return neg;
}
#endif

// ---- sin / cos --------------------------------------------------------------------

// |sin a| in Q15 from the angle's low 15 bits: quadrants 1 and 3 mirror the
// position in the quadrant (sin(90deg + x) = sin(90deg - x)).
static uint16_t sinMagnitude(uint16_t u)
{
    uint16_t x = u & 0x3FFFu;
    if (u & 0x4000u) x = (uint16_t)(16384u - x);
    return fxQuarterSin(x);
}

void fxSinCosQ15(bangle_t a, q15l_t &s, q15l_t &c)
{
    uint16_t sm, cm;
    const uint8_t neg = fxSinCosMag(a, sm, cm);
    s = (neg & FX_SIN_NEGATIVE) ? -(int32_t)sm : (int32_t)sm;
    c = (neg & FX_COS_NEGATIVE) ? -(int32_t)cm : (int32_t)cm;
}

q15l_t fxSinQ15(bangle_t a)
{
    const uint16_t m = sinMagnitude((uint16_t)a);
    return a < 0 ? -(int32_t)m : (int32_t)m;   // sin < 0 in quadrants 2, 3
}

// cos a = sin(a + 90deg); uint16 addition wraps modulo one turn and the
// uint16 -> int16 conversion is modulo 2^16 (GCC, both targets).
static inline bangle_t plus90(bangle_t a)
{
    return (bangle_t)(uint16_t)((uint16_t)a + 16384u);
}

q15l_t fxCosQ15(bangle_t a)
{
    return fxSinQ15(plus90(a));
}

q14_t fxSinQ14(bangle_t a)
{
    // Q15 -> Q14 as floor((v + 1) / 2) of the signed Q15 value v = +-m:
    // (m + 1) >> 1 for v >= 0, -(m >> 1) for v < 0.
    const uint16_t m = sinMagnitude((uint16_t)a);
    return a < 0 ? (q14_t) - (int16_t)(m >> 1) : (q14_t)((m + 1u) >> 1);
}

q14_t fxCosQ14(bangle_t a)
{
    return fxSinQ14(plus90(a));
}

// ---- 1/sqrt -----------------------------------------------------------------------

// 1/sqrt(x / 2^30) in Q15 for x in (2^28, 2^30]: result in [32768, 65535].
static uint16_t rsqrtNormalised(uint32_t x)
{
    // Table: v = x - 1 in [2^28, 2^30 - 1]; interval i = v / 2^25 in 8..31
    // and the top 8 bits of the fraction (bits 17..24): the start value only
    // needs about 1e-3, Newton does the rest. Byte moves only.
    const uint16_t w = (uint16_t)((x - 1) >> 16);
    const uint8_t i = (uint8_t)((uint8_t)(w >> 8) >> 1);
    const uint8_t frac = (uint8_t)(w >> 1);
    const uint32_t pair = fxTablePair(&fx_rsqrt_table[i - 8]);
    const uint16_t t0 = (uint16_t)pair, t1 = (uint16_t)(pair >> 16);
    // The table falls with x: y0 = 1 + t0 - (t0 - t1) frac / 256, in
    // (32768, 65535] (t0 <= 32767; steps <= 3748).
    const uint16_t y0 = (uint16_t)(32768u + t0 - fxMulHi8((uint16_t)(t0 - t1), frac));

    // One Newton step for 1/sqrt: y1 = y0 + y0 (1 - x y0^2) / 2.
    // x y0^2 from 16x16-bit products with 16-bit (byte-aligned) splits:
    //   p1 = x y0 / 2^16 (Q29, about sqrt(x) <= 2^29)
    //   p2 = p1 y0 / 2^16 (Q28, about 1.0 = 2^28)
    // The low-by-low halves are taken from their high bytes only (one 8x8
    // MUL): each drops at most 2 * 255 * 255 / 256 < 510 units of 2^-28 or
    // 2^-29, a relative 2e-6 in p2 and 1e-6 in y1.
    // (The 8x8 products are formed in unsigned 16 bits: as int they could
    // exceed INT16_MAX on the AVR.)
    const uint16_t yh = (uint8_t)(y0 >> 8);
    const uint32_t p1 = fxMulUU((uint16_t)(x >> 16), y0) + (uint16_t)((uint16_t)(uint8_t)(x >> 8) * yh);
    const uint32_t p2 = fxMulUU((uint16_t)(p1 >> 16), y0) + (uint16_t)((uint16_t)(uint8_t)(p1 >> 8) * yh);
    // e = 1 - x y0^2 in Q28; |e| < 2^20 because y0 is within 1.5e-3 (so
    // |e >> 8| < 2^12 and 8 (e >> 8) fits an int16). Arithmetic shift
    // (GCC): floor.
    const int32_t e = (int32_t)((1UL << 28) - p2);
    const int16_t e5 = (int16_t)((int16_t)(e >> 8) * 8);   // ~ e / 2^5
    // y0 e / 2^29 = y0 e5 / 2^24, rounded (+2^23, floor).
    const int32_t corr = (fxMulSU(e5, y0) + ((int32_t)1 << 23)) >> 24;
    int32_t y = (int32_t)y0 + corr;
    if (y > 65535) y = 65535;
    if (y < 32768) y = 32768;
    return (uint16_t)y;
}

uint16_t fxRsqrt(uq30_t x, int8_t &shift)
{
    if (x == 0) {
        shift = 0;
        return 0;
    }
    // Normalise into (2^28, 2^30] = (1/4, 1]: 1/sqrt(x * 4^k) = 2^-k / sqrt(x).
    int8_t k = 0;
    if (x > FX_UQ30_ONE) {
        x >>= 2;       // x < 2^32, so x / 4 < 2^30 (drops 2 of 30+ bits)
        k = -1;        // x = 2^30 + 1..3 gives 2^28: the loop below fixes it
    }
    // Whole bytes first (4 steps of 4 at once: byte moves), then steps of 4:
    // at most 3 of each for any x >= 1.
    while (x <= (1UL << 22)) {
        x <<= 8;
        k = (int8_t)(k + 4);
    }
    while (x <= (FX_UQ30_ONE >> 2)) {
        x <<= 2;
        ++k;
    }
    shift = k;
    return rsqrtNormalised(x);
}
