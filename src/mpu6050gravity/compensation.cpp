// Gravity compensation, fixed point: equations (6)-(30) of Glebov-Avilov and
// Polevoda (2024) in their sin/cos form, and the exact tilt levelling. See
// compensation.h for the model, the angle convention, ranges and flags.
#include "compensation.h"
#include "fixed_mul.h"

#include <stddef.h>

#ifdef __AVR__
// The assembly below addresses these fields by fixed offsets.
static_assert(offsetof(GcMatrix, ones) == 18 && offsetof(GcMatrix, mode) == 20 &&
                  offsetof(GcMatrix, flags) == 21,
              "gcApply and gcComputeMatrixMu0 address ones, mode, flags at 18, 20, 21");
static_assert(sizeof(GcVector) == 12 && offsetof(GcVector, y) == 4 && offsetof(GcVector, z) == 8,
              "the assembly stores x, y, z as consecutive int32");
static_assert(offsetof(GcResult, linear) == 12 && offsetof(GcResult, flags) == 24,
              "fx_gc_exact writes linear at offset 12 and flags at 24");
#endif

// 1/sqrt for the column normalisation, quadratic interpolation (Newton's
// forward form through entries j, j + 1, j + 2): round(32768 / sqrt(x)) -
// 32768 at x = 1/4 + j/64, j = 0..48 (x in [1/4, 1]). The error grows as
// h^3 x^-3.5: 3e-5 (relative) at x = 1/4, far less above. Entries 49, 50
// are only read for x = 1 exactly, with weight 0.
extern "C" __attribute__((used, externally_visible)) const uint16_t gc_rsqrt_quad[51] FX_OWN_FLASH("gc_rsqrt_quad") = {
    32768, 30811, 29020, 27372, 25849, 24437, 23121, 21893, 20742, 19661, 18643, 17682,
    16773, 15911, 15093, 14314, 13573, 12865, 12189, 11542, 10923, 10328, 9757, 9209,
    8681, 8172, 7682, 7209, 6752, 6310, 5883, 5470, 5069, 4681, 4305, 3940,
    3585, 3240, 2905, 2579, 2262, 1954, 1653, 1360, 1075, 796, 524, 259,
    0, 0, 0,
};

// Products of the compensation go through fixed_mul.h: 16x16-bit products
// only (the libgcc widening helpers, or inline MUL in gcApply), never a
// 32x32-bit __mulsi3. The diagnostic projections (gcProjectionsX/Y/Z,
// gcElementQ15) are in compensation_proj.cpp: the compensation itself does
// not link them.

#ifndef __AVR__
// Clamp an angle of the paper model to +-85 deg (GC_ANGLE_LIMIT), flagging it.
static bangle_t clampAngle(bangle_t a, uint8_t bit, uint8_t &flags)
{
    if (a > GC_ANGLE_LIMIT) { flags |= bit; return GC_ANGLE_LIMIT; }
    if (a < -GC_ANGLE_LIMIT) { flags |= bit; return (bangle_t)-GC_ANGLE_LIMIT; }
    return a;
}
#endif

#ifndef __AVR__
// The C forms (host) of what the assembly does on the AVR.
// Store element idx = 3 r + c (row-major) from its Q15 magnitude (0..32768)
// and sign; bit is 1 << idx, passed in by the caller (a constant there: a
// variable shift is a bit loop on the AVR). mat.ones must have been cleared
// by the caller: +1.0 only sets its bit.
static void setEl(GcMatrix &mat, uint8_t idx, uint16_t bit, uint16_t mag, bool negative)
{
    q15_t v;
    if (mag >= 32768u) {
        if (negative) {
            v = INT16_MIN;
        } else {
            mat.ones |= bit;
            v = 0;
        }
    } else {
        v = negative ? (q15_t) - (int16_t)mag : (q15_t)mag;
    }
    (&mat.m[0][0])[idx] = v;
}

// Round a Q30 product of two Q15 magnitudes (at most 2^30) to Q15:
// (v + 2^14) >> 15 as ((v + 2^14) << 1) >> 16 (byte moves; v + 2^14 < 2^31).
static uint16_t roundQ30(uint32_t v)
{
    return (uint16_t)(((v + 0x4000UL) << 1) >> 16);
}

// Product of two Q15 magnitudes, rounded to Q15.
static uint16_t mulQ15(uint16_t a, uint16_t b)
{
    return roundQ30(fxMulUU(a, b));
}

#endif

// Column normalisation: out[i] = (f[2i] f[2i+1]) / |v| in Q15 (0..32768),
// v = (f0 f1, f2 f3, f4 f5), for Q15 magnitudes f of sines and cosines.
// Sab^2 = (ca cb)^2 + (sa cb)^2 + (sb ca)^2 is exactly 1 - sa^2 sb^2 (and
// likewise for Sam, Sbm), so this is the sin/cos form of (6)-(8), (14)-(16),
// (22)-(24); it never subtracts nearly equal numbers, and the length comes
// from the same rounded components it divides, so the column has unit length
// to the rounding of its elements. Steps:
//   n = f f' (Q30); block scaling r = round((n << k) / 2^16), k in 1..4 so
//   that the largest r lies in [2^14, 2^15] (15 significant bits whatever the
//   length); len2 = sum r^2 in [2^28, 3 * 2^30], divided by 4 if above 2^30
//   (up = 0, else up = 1); y = 1/sqrt(len2 / 2^30) in Q15 by rsqrtQuad;
//   out = round(((r y) << up) / 2^16).
// Precondition: the largest product is at least 2^26 (true for |angles| <=
// 85 deg: the length is at least sqrt(1 - sin^4 85deg) = 0.123, the largest
// component at least 0.123 / sqrt 3 = 0.071 > 2^-4).
#ifndef __AVR__
// 1/sqrt(x / 2^30) in Q15 for x in [2^28, 2^30], by quadratic interpolation
// in gc_rsqrt_quad: y = 1 + t0 - (f d1 + g2 d2 / 256) with the position f in
// the interval (16 bits), d1 = t0 - t1, d2 = t0 - 2 t1 + t2 (8 bits: at most
// 166) and g2 = s (1 - s) / 2 in Q8 from the top byte of f. No Newton step:
// the table's 3e-5 and the 0.5 LSB rounding keep the compensation within
// its 8 counts (test_compensation prints the worst, about 4.4). Result
// [32767, 65535] (2.0 at x = 2^28 is clamped to 65535).
static uint16_t rsqrtQuad(uint32_t x)
{
    const uint8_t j = (uint8_t)((uint8_t)(x >> 24) - 0x10);
    const uint16_t f = (uint16_t)(x >> 8);  // position in the interval, 2^-16
    const uint16_t *t = &gc_rsqrt_quad[j];
    const uint16_t t0 = t[0], t1 = t[1];
    const uint8_t t2 = (uint8_t)t[2];
    const uint16_t d1 = (uint16_t)(t0 - t1);                       // falls: d1 >= 0
    const uint8_t d2 = (uint8_t)((uint8_t)t0 + t2 - (uint8_t)(2 * t1));  // second difference
    const uint8_t fh = (uint8_t)(f >> 8);
    const uint8_t g2 = (uint8_t)((uint16_t)(fh * (uint8_t)(0u - fh)) >> 9);   // s (1 - s) / 2, Q8
    const uint16_t corr =
        (uint16_t)((fxMulUU(f, d1) + ((uint32_t)(uint16_t)(g2 * d2) << 8) + 0x8000UL) >> 16);
    const uint32_t y = 32768UL + t0 - corr;
    return y > 65535UL ? (uint16_t)65535 : (uint16_t)y;
}

static void normalise(const uint16_t f[6], uint16_t out[3])
{
    uint32_t n[3];
    uint8_t top = 0;
    for (uint8_t i = 0; i < 3; ++i) {
        n[i] = fxMulUU(f[2 * i], f[2 * i + 1]);   // Q30
        top |= (uint8_t)(n[i] >> 24);
    }
    const uint8_t k = top >= 0x20 ? 1 : top >= 0x10 ? 2 : top >= 0x08 ? 3 : 4;
    uint16_t r[3];
    uint32_t len2 = 0;
    for (uint8_t i = 0; i < 3; ++i) {
        r[i] = (uint16_t)(((n[i] << k) + 0x8000UL) >> 16);
        len2 += fxMulUU(r[i], r[i]);
    }
    uint8_t up = 1;
    if (len2 > (1UL << 30)) {
        len2 >>= 2;
        up = 0;
    }
    const uint16_t y = rsqrtQuad(len2);
    for (uint8_t i = 0; i < 3; ++i)
        out[i] = (uint16_t)(((fxMulUU(r[i], y) << up) + 0x8000UL) >> 16);
}

// One normalised column c (elements c, c + 3, c + 6) from three factor
// pairs; bit = 1 << c; signs in bits 0..2 of neg.
static void normColumn(GcMatrix &mat, uint8_t c, uint16_t bit, const uint16_t f[6], uint8_t neg)
{
    uint16_t m[3];
    normalise(f, m);
    setEl(mat, c, bit, m[0], neg & 1);
    setEl(mat, (uint8_t)(c + 3), (uint16_t)(bit << 3), m[1], neg & 2);
    setEl(mat, (uint8_t)(c + 6), (uint16_t)(bit << 6), m[2], neg & 4);
}
#endif

#ifndef __AVR__
static bool sinNeg(uint8_t s) { return (s & FX_SIN_NEGATIVE) != 0; }
static bool cosNeg(uint8_t s) { return (s & FX_COS_NEGATIVE) != 0; }
#endif

// Paper mode, (6)-(30): mu == 0 takes the short path (columns x and y need no
// normalisation). One body for both entry points, so that they agree bit for
// bit.
// Elements that need no normalisation, for |angle| <= 85 deg: a cosine
// (positive; +1.0 at 0 deg sets its bit) and a sine (|sin| <= sin 85deg =
// 32643 / 32768: never +-1.0). Same results as setEl.
static inline void putCos(GcMatrix &mat, uint8_t idx, uint16_t bit, uint16_t c)
{
    if (c >= 32768u) {
        mat.ones |= bit;
        c = 0;
    }
    (&mat.m[0][0])[idx] = (q15_t)c;
}

static inline void putSin(GcMatrix &mat, uint8_t idx, uint16_t s, bool negative)
{
    (&mat.m[0][0])[idx] = negative ? (q15_t) - (int16_t)s : (q15_t)s;
}

// Paper mode, mu = 0: columns x and y need no normalisation.
#ifndef __AVR__
uint8_t gcComputeMatrixMu0(GcMatrix &mat, bangle_t alpha, bangle_t beta)
{
    uint8_t flags = 0;
    alpha = clampAngle(alpha, GC_ALPHA_CLAMPED, flags);
    beta = clampAngle(beta, GC_BETA_CLAMPED, flags);
    // Column z, (6)-(8): (1/Dz)(-tg beta, -tg alpha, 1) = (-sb ca, -sa cb, ca cb) / Sab:
    // the factor pairs fz = (sb, ca, sa, cb, ca, cb), filled by fxSinCosMag
    // in place. Within +-85 deg the cosines are positive: only the sine
    // signs matter.
    uint16_t fz[6];
    const bool na = sinNeg(fxSinCosMag(alpha, fz[2], fz[1]));
    const bool nb = sinNeg(fxSinCosMag(beta, fz[0], fz[3]));
    fz[4] = fz[1];
    fz[5] = fz[3];
    mat.ones = 0;
    // Column x with mu = 0: Sbm = 1, so (1/Dx)(1, -tg mu, tg beta) = (cb, 0, sb).
    // Column y with mu = 0: (1/Dy)(-tg mu, 1, tg alpha) = (0, ca, sa).
    putCos(mat, 0, 0x001, fz[3]);
    mat.m[1][0] = 0;
    putSin(mat, 6, fz[0], nb);
    mat.m[0][1] = 0;
    putCos(mat, 4, 0x010, fz[1]);
    putSin(mat, 7, fz[2], na);
    normColumn(mat, 2, 0x004, fz, (uint8_t)((nb ? 0 : 1) | (na ? 0 : 2)));
    mat.mode = GcMode::Paper;
    mat.flags = flags;
    return flags;
}

// Paper mode, mu != 0: three normalised columns.
static uint8_t computePaperGeneral(GcMatrix &mat, bangle_t alpha, bangle_t beta, bangle_t mu)
{
    uint8_t flags = 0;
    alpha = clampAngle(alpha, GC_ALPHA_CLAMPED, flags);
    beta = clampAngle(beta, GC_BETA_CLAMPED, flags);
    mu = clampAngle(mu, GC_MU_CLAMPED, flags);
    uint16_t fz[6];
    const bool na = sinNeg(fxSinCosMag(alpha, fz[2], fz[1]));
    const bool nb = sinNeg(fxSinCosMag(beta, fz[0], fz[3]));
    fz[4] = fz[1];
    fz[5] = fz[3];
    const uint16_t sa = fz[2], ca = fz[1], sb = fz[0], cb = fz[3];
    uint16_t sm, cm;
    const bool nm = sinNeg(fxSinCosMag(mu, sm, cm));
    mat.ones = 0;
    // Column x, (22)-(24): (1/Dx)(1, -tg mu, tg beta) = (cb cm, -sm cb, sb cm) / Sbm.
    const uint16_t fx[6] = {cb, cm, sm, cb, sb, cm};
    normColumn(mat, 0, 0x001, fx, (uint8_t)((nm ? 0 : 2) | (nb ? 4 : 0)));
    // Column y, (14)-(16): (1/Dy)(-tg mu, 1, tg alpha) = (-sm ca, ca cm, sa cm) / Sam.
    const uint16_t fy[6] = {sm, ca, ca, cm, sa, cm};
    normColumn(mat, 1, 0x002, fy, (uint8_t)((nm ? 0 : 1) | (na ? 4 : 0)));
    // Column z, (6)-(8): (1/Dz)(-tg beta, -tg alpha, 1) = (-sb ca, -sa cb, ca cb) / Sab.
    normColumn(mat, 2, 0x004, fz, (uint8_t)((nb ? 0 : 1) | (na ? 0 : 2)));
    mat.mode = GcMode::Paper;
    mat.flags = flags;
    return flags;
}

// Paper mode, (6)-(30): mu == 0 takes the short path. One body per case for
// both entry points, so that gcComputeMatrix(..., 0) and gcComputeMatrixMu0
// agree bit for bit.
static inline uint8_t computePaper(GcMatrix &mat, bangle_t alpha, bangle_t beta, bangle_t mu)
{
    if (mu == 0) return gcComputeMatrixMu0(mat, alpha, beta);
    return computePaperGeneral(mat, alpha, beta, mu);
}

#else
// Paper mode on the AVR: one assembly routine for both cases (mu = 0: only
// column z is normalised; otherwise all three), so that gcComputeMatrixMu0
// and gcComputeMatrix(..., 0) agree bit for bit by construction. Same steps
// as computePaperGeneral / gcComputeMatrixMu0 and normalise() above (host),
// bit-identical (test/math/test_avr_identity.py).
// ABI (avr-gcc): &mat r25:r24, alpha r23:r22, beta r21:r20, mu r19:r18;
// flags in r24. Registers while the columns are formed: sa r3:r2, ca r5:r4,
// sb r7:r6, cb r9:r8, sm r11:r10, cm r13:r12 (Q15 magnitudes, kept across the
// columns), flags r16, zero r17, Y = mat. The sign bytes of columns x and y
// wait in mat.mode / mat.flags until the end.

// Clamp RL:RH to +-GC_ANGLE_LIMIT (15474), OR-ing BIT into r16 if it was
// beyond (clampAngle): in range iff a + 15474 < 30949 as uint16; beyond,
// gc_clamp gives the limit of its sign. r26:r27 scratch.
#define GC_CLAMP(RL, RH, BIT)                                                   \
    "movw r26, " RL "\n\t"                                                    \
    "subi r26, lo8(-15474)\n\t"                                               \
    "sbci r27, hi8(-15474)\n\t"                                               \
    "cpi  r26, lo8(30949)\n\t"                                                \
    "ldi  r26, hi8(30949)\n\t"                                                \
    "cpc  r27, r26\n\t"                                                       \
    "brlo 2f\n\t"                                                             \
    "ori  r16, " BIT "\n\t"                                                   \
    "mov  r26, " RH "\n\t"                                                    \
    "rcall gc_clamp\n\t"                                                      \
    "movw " RL ", r26\n"                                                      \
    "2:\n\t"

// Bytes 1..3 of the product of two Q15 magnitudes AL:AH, BL:BH: B1, and
// B2:B3 (an even register pair). r17 is zero. Byte 0 is not needed: only
// bits 11 and up reach the rounded result (block scaling shifts by 4 at most)
// and nothing else is added at byte 0, so no carry is lost.
#define GC_PROD(AL, AH, BL, BH, B1, B2, B3)                                     \
    "mul  " AL ", " BL "\n\t"                                                 \
    "mov  " B1 ", r1\n\t"                                                     \
    "mul  " AH ", " BH "\n\t"                                                 \
    "movw " B2 ", r0\n\t"                                                     \
    "mul  " AL ", " BH "\n\t"                                                 \
    "add  " B1 ", r0\n\t"                                                     \
    "adc  " B2 ", r1\n\t"                                                     \
    "adc  " B3 ", r17\n\t"                                                    \
    "mul  " AH ", " BL "\n\t"                                                 \
    "add  " B1 ", r0\n\t"                                                     \
    "adc  " B2 ", r1\n\t"                                                     \
    "adc  " B3 ", r17\n\t"

// len2 (r14, r15, r18, r19) += RL:RH squared.
#define GC_SQACC(RL, RH)                                                        \
    "mul  " RL ", " RL "\n\t"                                                 \
    "add  r14, r0\n\t"                                                        \
    "adc  r15, r1\n\t"                                                        \
    "adc  r18, r17\n\t"                                                       \
    "adc  r19, r17\n\t"                                                       \
    "mul  " RH ", " RH "\n\t"                                                 \
    "add  r18, r0\n\t"                                                        \
    "adc  r19, r1\n\t"                                                        \
    "mul  " RL ", " RH "\n\t"                                                 \
    "add  r15, r0\n\t"                                                        \
    "adc  r18, r1\n\t"                                                        \
    "adc  r19, r17\n\t"                                                       \
    "add  r15, r0\n\t"                                                        \
    "adc  r18, r1\n\t"                                                        \
    "adc  r19, r17\n\t"

// One output of the column: m = round(((RL:RH * y) << up) / 2^16), y =
// r25:r24, up = T; bytes 1..3 of the product in r15, r19:r18. Stored at
// Z+OFF as setEl does: +-m with sign bit K of r16; m >= 32768 jumps out of
// line to label N (GC_OUT_ONE) and comes back at N1 with the element.
#define GC_OUT(RL, RH, OFF, K, IDX, N)                                          \
    "mul  " RL ", r24\n\t"                                                    \
    "mov  r15, r1\n\t"                                                        \
    "mul  " RH ", r25\n\t"                                                    \
    "movw r18, r0\n\t"                                                        \
    "mul  " RL ", r25\n\t"                                                    \
    "add  r15, r0\n\t"                                                        \
    "adc  r18, r1\n\t"                                                        \
    "adc  r19, r17\n\t"                                                       \
    "mul  " RH ", r24\n\t"                                                    \
    "add  r15, r0\n\t"                                                        \
    "adc  r18, r1\n\t"                                                        \
    "adc  r19, r17\n\t"                                                       \
    "brtc 1f\n\t"                                                             \
    "lsl  r15\n\t"                                                            \
    "rol  r18\n\t"                                                            \
    "rol  r19\n"                                                              \
    "1:\n\t"                                                                  \
    "lsl  r15\n\t"                                                            \
    "adc  r18, r17\n\t"                                                       \
    "adc  r19, r17\n\t"                                                       \
    "sbrc r19, 7\n\t"                                                         \
    "rjmp " #N "f\n\t"                                                        \
    "sbrs r16, " K "\n\t"                                                     \
    "rjmp " #N "1f\n\t"                                                       \
    "com  r19\n\t"                                                            \
    "neg  r18\n\t"                                                            \
    "sbci r19, 0xFF\n"                                                        \
    #N "1:\n\t"                                                               \
    "std  Z+" OFF ", r18\n\t"                                                 \
    "std  Z+" OFF "+1, r19\n\t"

// m >= 32768 for GC_OUT N: -1.0 (INT16_MIN) if negative, else +1.0: its
// bit (element IDX of the column) in mat.ones and 0 in the element.
#define GC_OUT_ONE(K, IDX, N)                                                   \
    #N ":\n\t"                                                                \
    "ldi  r18, 0\n\t"                                                         \
    "ldi  r19, 0x80\n\t"                                                      \
    "sbrc r16, " K "\n\t"                                                     \
    "rjmp " #N "1b\n\t"                                                       \
    "ldi  r19, " IDX "\n\t"                                                   \
    "rcall gc_one\n\t"                                                        \
    "rjmp " #N "1b\n\t"

// fx_gc_pm_body: the paper matrix without register saves (r2..r17, Y are
// clobbered; Y = mat on return), for gcComputeMatrix and fx_gc_paper.
extern "C" __attribute__((naked, used, externally_visible, noinline)) FX_OWN_TEXT("fx_gc_pm_body") void fx_gc_pm_body()
{
    __asm__ volatile(
        "movw r28, r24\n\t"            // Y = mat
        "clr  r16\n\t"                 // flags
        "clr  r17\n\t"                 // zero
        GC_CLAMP("r22", "r23", "1")    // GC_ALPHA_CLAMPED
        GC_CLAMP("r20", "r21", "2")    // GC_BETA_CLAMPED
        GC_CLAMP("r18", "r19", "4")    // GC_MU_CLAMPED (0 stays 0)
        "push r16\n\t"                 // the flags, until the end
        "movw r6, r20\n\t"             // beta, mu: kept over the calls
        "movw r10, r18\n\t"
        // fx_sincos_r (fixed_point.cpp: fxSinCosMag with the results in
        // registers: |sin| r21:r20, |cos| r23:r22, the quadrant in r19,
        // bit 7 set when sin < 0; it keeps r2..r17 and Y) for alpha, beta
        // and, unless it is 0, mu.
        "movw r24, r22\n\t"
        "call fx_sincos_r\n\t"
        "movw r2, r20\n\t"            // sa
        "movw r4, r22\n\t"            // ca
        "mov  r12, r19\n\t"           // alpha's quadrant (bit 7: sin < 0)
        "movw r24, r6\n\t"
        "call fx_sincos_r\n\t"
        "movw r6, r20\n\t"            // sb
        "movw r8, r22\n\t"            // cb
        "mov  r13, r19\n\t"           // beta's
        // Signs (bit i: element i negative). Column z (-sb ca, -sa cb,
        // ca cb): bit 0 unless sin beta < 0, bit 1 unless sin alpha < 0.
        // Column x (cb cm, -sm cb, sb cm): bit 1 unless sin mu < 0, bit 2 if
        // sin beta < 0. Column y (-sm ca, ca cm, sa cm): bit 0 unless sin mu
        // < 0, bit 2 if sin alpha < 0. x and y wait in mat.mode, mat.flags.
        // Bits 4..7: 2 c, the column's offset in mat (gc_norm's Z).
        "ldi  r25, 0x43\n\t"
        "sbrc r13, 7\n\t"
        "andi r25, 0xFE\n\t"
        "sbrc r12, 7\n\t"
        "andi r25, 0xFD\n\t"
        "push r25\n\t"
        "cp   r10, r17\n\t"
        "cpc  r11, r17\n\t"
        "breq 1f\n\t"
        "movw r24, r10\n\t"
        "call fx_sincos_r\n\t"
        "movw r10, r20\n\t"           // sm
        "ldi  r25, 0x02\n\t"           // column x
        "sbrc r19, 7\n\t"
        "clr  r25\n\t"
        "sbrc r13, 7\n\t"
        "ori  r25, 0x04\n\t"
        "std  Y+20, r25\n\t"
        "ldi  r25, 0x21\n\t"           // column y
        "sbrc r19, 7\n\t"
        "andi r25, 0xFE\n\t"
        "sbrc r12, 7\n\t"
        "ori  r25, 0x04\n\t"
        "std  Y+21, r25\n\t"
        "movw r12, r22\n"              // cm
        "1:\n\t"
        "std  Y+18, r17\n\t"           // ones = 0
        "std  Y+19, r17\n\t"
        // Column z, (6)-(8): (sb ca, sa cb, ca cb), normalised.
        GC_PROD("r6", "r7", "r4", "r5", "r18", "r20", "r21")
        GC_PROD("r2", "r3", "r8", "r9", "r19", "r22", "r23")
        GC_PROD("r4", "r5", "r8", "r9", "r24", "r26", "r27")
        "pop  r16\n\t"
        "rcall gc_norm\n\t"
        "cp   r10, r17\n\t"
        "cpc  r11, r17\n\t"
        "brne 2f\n\t"
        // mu = 0: column x (cb, 0, sb), column y (0, ca, sa) as they are:
        // (0,0) = cb, +1.0 at 0 deg (bit 0); (1,1) = ca (bit 4); the sines
        // never reach 1.0 within +-85 deg.
        "std  Y+2, r17\n\t"
        "std  Y+3, r17\n\t"
        "std  Y+6, r17\n\t"
        "std  Y+7, r17\n\t"
        "movw r30, r28\n\t"
        "movw r18, r8\n\t"
        "sbrs r19, 7\n\t"
        "rjmp 3f\n\t"
        "ldi  r19, 0\n\t"
        "rcall gc_one\n"
        "3:\n\t"
        "std  Y+0, r18\n\t"
        "std  Y+1, r19\n\t"
        "movw r18, r4\n\t"
        "sbrs r19, 7\n\t"
        "rjmp 3f\n\t"
        "ldi  r19, 4\n\t"
        "rcall gc_one\n"
        "3:\n\t"
        "std  Y+8, r18\n\t"
        "std  Y+9, r19\n\t"
        "movw r18, r6\n\t"             // (2,0) = +-sb
        "sbrs r13, 7\n\t"
        "rjmp 3f\n\t"
        "com  r19\n\t"
        "neg  r18\n\t"
        "sbci r19, 0xFF\n"
        "3:\n\t"
        "std  Y+12, r18\n\t"
        "std  Y+13, r19\n\t"
        "movw r18, r2\n\t"             // (2,1) = +-sa
        "sbrs r12, 7\n\t"
        "rjmp 3f\n\t"
        "com  r19\n\t"
        "neg  r18\n\t"
        "sbci r19, 0xFF\n"
        "3:\n\t"
        "std  Y+14, r18\n\t"
        "std  Y+15, r19\n\t"
        "rjmp 9f\n"
        "2:\n\t"
        // Column x, (22)-(24): (cb cm, sm cb, sb cm), normalised.
        GC_PROD("r8", "r9", "r12", "r13", "r18", "r20", "r21")
        GC_PROD("r10", "r11", "r8", "r9", "r19", "r22", "r23")
        GC_PROD("r6", "r7", "r12", "r13", "r24", "r26", "r27")
        "ldd  r16, Y+20\n\t"
        "rcall gc_norm\n\t"
        // Column y, (14)-(16): (sm ca, ca cm, sa cm), normalised.
        GC_PROD("r10", "r11", "r4", "r5", "r18", "r20", "r21")
        GC_PROD("r4", "r5", "r12", "r13", "r19", "r22", "r23")
        GC_PROD("r2", "r3", "r12", "r13", "r24", "r26", "r27")
        "ldd  r16, Y+21\n\t"
        "rcall gc_norm\n"
        "9:\n\t"
        "std  Y+20, r17\n\t"           // mode = GcMode::Paper
        "pop  r24\n\t"
        "std  Y+21, r24\n\t"           // flags
        "clr  r1\n\t"
        "ret\n"

        // gc_clamp: r27:r26 = 15474, or -15474 if bit 7 of r26 is set.
        "gc_clamp:\n\t"
        "sbrc r26, 7\n\t"
        "rjmp 1f\n\t"
        "ldi  r26, lo8(15474)\n\t"
        "ldi  r27, hi8(15474)\n\t"
        "ret\n"
        "1:\n\t"
        "ldi  r26, lo8(-15474)\n\t"
        "ldi  r27, hi8(-15474)\n\t"
        "ret\n"

        // gc_one: element Z + 2 r19 of mat (Y) is +1.0: set its bit,
        // (Z - Y) / 2 + r19, in mat.ones; r19:r18 = 0 (the element itself
        // holds 0). Uses r15, r18, r19.
        "gc_one:\n\t"
        "mov  r18, r30\n\t"
        "sub  r18, r28\n\t"
        "lsr  r18\n\t"
        "add  r18, r19\n\t"
        "ldi  r19, 1\n\t"
        "clr  r15\n"
        "1:\n\t"
        "subi r18, 1\n\t"
        "brcs 2f\n\t"
        "lsl  r19\n\t"
        "rol  r15\n\t"
        "rjmp 1b\n"
        "2:\n\t"
        "ldd  r18, Y+18\n\t"
        "or   r18, r19\n\t"
        "std  Y+18, r18\n\t"
        "ldd  r18, Y+19\n\t"
        "or   r18, r15\n\t"
        "std  Y+19, r18\n\t"
        "ldi  r18, 0\n\t"
        "ldi  r19, 0\n\t"
        "ret\n"

        // gc_norm: one normalised column (normalise() and setEl above).
        // In: products n0 (r18; r21:r20), n1 (r19; r23:r22), n2 (r24;
        // r27:r26) as bytes 1..3, signs r16 (bits 0..2) and 2 c (bits 4..7)
        // for column c; keeps r2..r13, r16, r17, Y; clobbers r0, r1, r14,
        // r15, r18..r27, r30, r31 (Z = &m[0][c] on return).
        "gc_norm:\n\t"
        // Block scaling: shift by k = 1 if the largest product is at least
        // 2^29, 2 if 2^28, 3 if 2^27, else 4: until the OR of the top
        // bytes, shifted along, reaches 0x40, at most 4 times.
        "mov  r30, r21\n\t"
        "or   r30, r23\n\t"
        "or   r30, r27\n\t"
        "ldi  r31, 4\n"
        "2:\n\t"
        "lsl  r18\n\t"
        "rol  r20\n\t"
        "rol  r21\n\t"
        "lsl  r19\n\t"
        "rol  r22\n\t"
        "rol  r23\n\t"
        "lsl  r24\n\t"
        "rol  r26\n\t"
        "rol  r27\n\t"
        "lsl  r30\n\t"
        "cpi  r30, 0x40\n\t"
        "brsh 3f\n\t"
        "dec  r31\n\t"
        "brne 2b\n"
        "3:\n\t"
        // r = high word + bit 15: r21:r20, r23:r22, r27:r26.
        "lsl  r18\n\t"
        "adc  r20, r17\n\t"
        "adc  r21, r17\n\t"
        "lsl  r19\n\t"
        "adc  r22, r17\n\t"
        "adc  r23, r17\n\t"
        "lsl  r24\n\t"
        "adc  r26, r17\n\t"
        "adc  r27, r17\n\t"
        // len2 = sum of r^2 in r19:r18:r15:r14.
        "mul  r20, r20\n\t"
        "movw r14, r0\n\t"
        "mul  r21, r21\n\t"
        "movw r18, r0\n\t"
        "mul  r20, r21\n\t"
        "add  r15, r0\n\t"
        "adc  r18, r1\n\t"
        "adc  r19, r17\n\t"
        "add  r15, r0\n\t"
        "adc  r18, r1\n\t"
        "adc  r19, r17\n\t"
        GC_SQACC("r22", "r23")
        GC_SQACC("r26", "r27")
        // len2 > 2^30: / 4 and up = 0 (T clear); else up = 1 (T set).
        "set\n\t"
        "cpi  r19, 0x40\n\t"
        "brlo 3f\n\t"
        "brne 6f\n\t"
        "mov  r24, r14\n\t"
        "or   r24, r15\n\t"
        "or   r24, r18\n\t"
        "breq 3f\n"
        "6:\n\t"
        "lsr  r19\n\t"
        "ror  r18\n\t"
        "ror  r15\n\t"
        "ror  r14\n\t"
        "lsr  r19\n\t"
        "ror  r18\n\t"
        "ror  r15\n\t"
        "ror  r14\n\t"
        "clt\n"
        "3:\n\t"
        // rsqrtQuad: j = top byte - 0x10, f = r18:r15.
        "ldi  r30, lo8(gc_rsqrt_quad - 32)\n\t"
        "ldi  r31, hi8(gc_rsqrt_quad - 32)\n\t"
        "add  r30, r19\n\t"
        "adc  r31, r17\n\t"
        "add  r30, r19\n\t"
        "adc  r31, r17\n\t"
        "lpm  r24, Z+\n\t"             // t0 (r25:r24)
        "lpm  r25, Z+\n\t"
        "lpm  r14, Z+\n\t"             // t1 (r19:r14)
        "lpm  r19, Z+\n\t"
        "lpm  r0, Z\n\t"               // t2, low byte
        "add  r0, r24\n\t"             // d2 = t0 + t2 - 2 t1 (8 bits)
        "sub  r0, r14\n\t"
        "sub  r0, r14\n\t"
        "mov  r30, r0\n\t"
        "sub  r14, r24\n\t"            // d1 = t0 - t1 (r19:r14)
        "sbc  r19, r25\n\t"
        "com  r19\n\t"
        "neg  r14\n\t"
        "sbci r19, 0xFF\n\t"
        "mov  r31, r18\n\t"            // g2 = (fh (256 - fh)) >> 9
        "neg  r31\n\t"
        "mul  r18, r31\n\t"
        "lsr  r1\n\t"
        "mul  r1, r30\n\t"             // g2 d2 at byte 1
        "movw r30, r0\n\t"
        "mul  r15, r14\n\t"            // + f d1 (bytes 1..3: r30, r31, r14)
        "add  r30, r1\n\t"
        "adc  r31, r17\n\t"
        "mul  r18, r14\n\t"
        "clr  r14\n\t"
        "add  r30, r0\n\t"
        "adc  r31, r1\n\t"
        "adc  r14, r17\n\t"
        "mul  r15, r19\n\t"
        "add  r30, r0\n\t"
        "adc  r31, r1\n\t"
        "adc  r14, r17\n\t"
        "mul  r18, r19\n\t"
        "add  r31, r0\n\t"
        "adc  r14, r1\n\t"
        "lsl  r30\n\t"                 // + 2^15, >> 16: corr = r14:r31
        "adc  r31, r17\n\t"
        "adc  r14, r17\n\t"
        "sub  r24, r31\n\t"            // y = 32768 + t0 - corr, at most 65535
        "sbc  r25, r14\n\t"
        "subi r25, 0x80\n\t"
        "brne 5f\n\t"
        "ldi  r24, 0xFF\n\t"
        "ldi  r25, 0xFF\n"
        "5:\n\t"
        "mov  r30, r16\n\t"            // Z = Y + 2 c
        "swap r30\n\t"
        "andi r30, 0x0F\n\t"
        "add  r30, r28\n\t"
        "mov  r31, r29\n\t"
        "adc  r31, r17\n\t"
        GC_OUT("r20", "r21", "0", "0", "0", 6)
        GC_OUT("r22", "r23", "6", "1", "3", 7)
        GC_OUT("r26", "r27", "12", "2", "6", 8)
        "ret\n\t"
        GC_OUT_ONE("0", "0", 6)
        GC_OUT_ONE("1", "3", 7)
        // No ret after the last GC_OUT_ONE: it ends in a jump, and GNU ld
        // 2.26's --relax deletes an unreachable ret after a jump; at the end
        // of this routine that deletion crashes it (signal 11, seen linking
        // for the ATmega2560).
        GC_OUT_ONE("2", "6", 8));
}

uint8_t gcComputeMatrixMu0(GcMatrix &mat, bangle_t alpha, bangle_t beta)
{
    return gcComputeMatrix(mat, GcMode::Paper, alpha, beta, 0);
}
#endif

// level = Ry(pitch) Rx(roll) f with roll = alpha, pitch = -beta:
//   Rx f  = (fx, cr fy - sr fz, sr fy + cr fz)
//   Ry v  = (cp vx + sp vz, vy, -sp vx + cp vz)
// so with sp = -sb, cp = cb, sr = sa, cr = ca:
//   E = [[cb, -sb sa, -sb ca], [0, ca, -sa], [sb, cb sa, cb ca]].
// Its last row is gravity's direction in sensor axes. Each element is the
// rounded product of two of f = (sa, ca, sb, cb, 1.0, 0) (a product with 1.0
// is the factor itself, bit for bit: mulQ15(x, 32768) = x), signed by the
// parity of some of the four sign bits, inverted for the minus signs of E;
// one table row per element, read in a loop (smaller than nine calls).
// Row k: factor indices i | j << 4, then the sign bits that count (bit 0..3:
// sa, ca, sb, cb negative) | 0x10 to invert.
extern "C" __attribute__((used, externally_visible)) const uint8_t gc_exact_elements[9][2] FX_OWN_FLASH("gc_exact_elements") = {
    {0x43, 0x08}, {0x02, 0x15}, {0x12, 0x16},   // cb, -sb sa, -sb ca
    {0x55, 0x00}, {0x41, 0x02}, {0x40, 0x11},   // 0, ca, -sa
    {0x42, 0x04}, {0x30, 0x09}, {0x31, 0x0A},   // sb, cb sa, cb ca
};

#ifndef __AVR__
static uint8_t flashByte(const uint8_t *p)
{
#ifdef __AVR__
    return pgm_read_byte(p);
#else
    return *p;
#endif
}

static uint8_t computeExact(GcMatrix &mat, bangle_t alpha, bangle_t beta)
{
    uint16_t f[6];
    const uint8_t ga = fxSinCosMag(alpha, f[0], f[1]);
    const uint8_t gb = fxSinCosMag(beta, f[2], f[3]);
    f[4] = 32768u;
    f[5] = 0;
    const uint8_t neg = (uint8_t)(ga | (uint8_t)(gb << 2));
    mat.ones = 0;
    for (uint8_t k = 0; k < 9; ++k) {
        const uint8_t ij = flashByte(&gc_exact_elements[k][0]);
        const uint8_t sg = flashByte(&gc_exact_elements[k][1]);
        uint8_t x = (uint8_t)((neg & sg) ^ (sg >> 4));   // parity in bit 0
        x ^= (uint8_t)(x >> 2);
        x ^= (uint8_t)(x >> 1);
        setEl(mat, k, (uint16_t)(1u << k), mulQ15(f[ij & 15], f[ij >> 4]), x & 1);
    }
    mat.mode = GcMode::Exact;
    mat.flags = 0;
    return 0;
}

uint8_t gcComputeMatrix(GcMatrix &mat, GcMode mode, bangle_t alpha, bangle_t beta, bangle_t mu)
{
    if (mode == GcMode::Exact) return computeExact(mat, alpha, beta);
    return computePaper(mat, alpha, beta, mu);
}
#else
// The exact matrix in assembly, computeExact's loop step for step
// (bit-identical): f = (sa, ca, sb, cb, 1.0, 0) in r3:r2 .. r13:r12, read
// by index through the data space (the ATmega328P maps r0..r31 at data
// addresses 0..31: f[i] is at address 2 + 2 i), one table row of
// gc_exact_elements per element. ABI: &mat r25:r24, alpha r23:r22, beta
// r21:r20; returns 0.
extern "C" __attribute__((naked, used, externally_visible, noinline)) FX_OWN_TEXT("fx_gc_em_body") void fx_gc_em_body()
{
    __asm__ volatile(
        "movw r28, r24\n\t"            // Y = mat
        "movw r16, r20\n\t"            // beta
        "movw r24, r22\n\t"
        "call fx_sincos_r\n\t"
        "movw r2, r20\n\t"             // sa
        "movw r4, r22\n\t"             // ca
        "mov  r14, r19\n\t"            // alpha's quadrant
        "movw r24, r16\n\t"
        "call fx_sincos_r\n\t"
        "movw r6, r20\n\t"             // sb
        "movw r8, r22\n\t"             // cb
        "clr  r10\n\t"                 // 1.0
        "ldi  r24, 0x80\n\t"
        "mov  r11, r24\n\t"
        "clr  r12\n\t"                 // 0
        "clr  r13\n\t"
        // Sign bits in r15 (bit 0..3: sa, ca, sb, cb negative) from the
        // quadrants (sin < 0: bit 7; cos < 0: bits 7 and 6 differ).
        "clr  r24\n\t"
        "sbrc r14, 7\n\t"
        "ori  r24, 0x01\n\t"
        "mov  r0, r14\n\t"
        "lsl  r0\n\t"
        "eor  r0, r14\n\t"
        "sbrc r0, 7\n\t"
        "ori  r24, 0x02\n\t"
        "sbrc r19, 7\n\t"
        "ori  r24, 0x04\n\t"
        "mov  r0, r19\n\t"
        "lsl  r0\n\t"
        "eor  r0, r19\n\t"
        "sbrc r0, 7\n\t"
        "ori  r24, 0x08\n\t"
        "mov  r15, r24\n\t"
        "std  Y+18, r1\n\t"            // ones = 0
        "std  Y+19, r1\n\t"
        "ldi  r16, 1\n\t"              // bit of element k in ones (r17:r16)
        "clr  r17\n\t"
        "clr  r14\n\t"                 // 2 k
        "ldi  r30, lo8(gc_exact_elements)\n\t"
        "ldi  r31, hi8(gc_exact_elements)\n"
        "1:\n\t"
        "lpm  r18, Z+\n\t"             // i | j << 4
        "lpm  r19, Z+\n\t"             // sign bits | 0x10 to invert
        "ldi  r26, 2\n\t"              // X = &f[i]: A = r21:r20
        "clr  r27\n\t"
        "mov  r0, r18\n\t"
        "andi r18, 0x0F\n\t"
        "add  r26, r18\n\t"
        "add  r26, r18\n\t"
        "ld   r20, X+\n\t"
        "ld   r21, X\n\t"
        "ldi  r26, 2\n\t"              // X = &f[j]: B = r23:r22
        "swap r0\n\t"
        "mov  r18, r0\n\t"
        "andi r18, 0x0F\n\t"
        "add  r26, r18\n\t"
        "add  r26, r18\n\t"
        "ld   r22, X+\n\t"
        "ld   r23, X\n\t"
        // mag = roundQ30(A B) in r25:r24: bytes 1..3 of the product,
        // + 2^14, shifted left once.
        "mul  r20, r22\n\t"
        "mov  r18, r1\n\t"
        "mul  r21, r23\n\t"
        "movw r24, r0\n\t"
        "clr  r26\n\t"
        "mul  r20, r23\n\t"
        "add  r18, r0\n\t"
        "adc  r24, r1\n\t"
        "adc  r25, r26\n\t"
        "mul  r21, r22\n\t"
        "add  r18, r0\n\t"
        "adc  r24, r1\n\t"
        "adc  r25, r26\n\t"
        "clr  r1\n\t"
        "subi r18, 0xC0\n\t"
        "sbci r24, 0xFF\n\t"
        "sbci r25, 0xFF\n\t"
        "lsl  r18\n\t"
        "rol  r24\n\t"
        "rol  r25\n\t"
        // Negative: the parity of (sign bits & mask) ^ invert, bit 0.
        "mov  r18, r19\n\t"
        "and  r18, r15\n\t"
        "swap r19\n\t"
        "eor  r18, r19\n\t"
        "mov  r19, r18\n\t"
        "lsr  r19\n\t"
        "lsr  r19\n\t"
        "eor  r18, r19\n\t"
        "mov  r19, r18\n\t"
        "lsr  r19\n\t"
        "eor  r18, r19\n\t"
        // setEl: mag >= 32768 is -1.0 (INT16_MIN) or +1.0 (its bit r17:r16
        // in ones, at Y + 18 - 2 k, r14 = 2 k; 0 stored); otherwise +-mag.
        "sbrs r25, 7\n\t"
        "rjmp 3f\n\t"
        "ldi  r24, 0\n\t"
        "ldi  r25, 0x80\n\t"
        "sbrc r18, 0\n\t"
        "rjmp 4f\n\t"
        "movw r26, r28\n\t"
        "sub  r26, r14\n\t"
        "sbc  r27, r1\n\t"
        "adiw r26, 18\n\t"
        "ld   r0, X\n\t"
        "or   r0, r16\n\t"
        "st   X+, r0\n\t"
        "ld   r0, X\n\t"
        "or   r0, r17\n\t"
        "st   X, r0\n\t"
        "clr  r25\n\t"
        "rjmp 4f\n"
        "3:\n\t"
        "sbrs r18, 0\n\t"
        "rjmp 4f\n\t"
        "com  r25\n\t"
        "neg  r24\n\t"
        "sbci r25, 0xFF\n"
        "4:\n\t"
        "st   Y+, r24\n\t"
        "st   Y+, r25\n\t"
        "lsl  r16\n\t"
        "rol  r17\n\t"
        "inc  r14\n\t"
        "inc  r14\n\t"
        "cpi  r30, lo8(gc_exact_elements + 18)\n\t"
        "breq 7f\n\t"
        "rjmp 1b\n"
        "7:\n\t"
        "sbiw r28, 18\n\t"
        "ldi  r24, 1\n\t"              // mode = GcMode::Exact, flags = 0
        "std  Y+20, r24\n\t"
        "std  Y+21, r1\n\t"
        "clr  r24\n\t"
        "ret\n\t");
}

// gcComputeMatrix: the register saves (r2..r17, Y) for both bodies, and a
// branch on mode with the arguments moved into place (mat r25:r24, alpha
// r23:r22, beta r21:r20, mu r19:r18).
__attribute__((naked, used, externally_visible, noinline)) FX_OWN_TEXT("gcComputeMatrix") uint8_t gcComputeMatrix(GcMatrix &, GcMode, bangle_t, bangle_t, bangle_t)
{
    __asm__ volatile(
        "push r2\n\t"
        "push r3\n\t"
        "push r4\n\t"
        "push r5\n\t"
        "push r6\n\t"
        "push r7\n\t"
        "push r8\n\t"
        "push r9\n\t"
        "push r10\n\t"
        "push r11\n\t"
        "push r12\n\t"
        "push r13\n\t"
        "push r14\n\t"
        "push r15\n\t"
        "push r16\n\t"
        "push r17\n\t"
        "push r28\n\t"
        "push r29\n\t"
        "cpi  r22, 1\n\t"              // GcMode::Exact
        "movw r22, r20\n\t"            // alpha
        "movw r20, r18\n\t"            // beta
        "movw r18, r16\n\t"            // mu
        "breq 1f\n\t"
        "call fx_gc_pm_body\n\t"
        "rjmp 2f\n"
        "1:\n\t"
        "call fx_gc_em_body\n"
        "2:\n\t"
        "pop  r29\n\t"
        "pop  r28\n\t"
        "pop  r17\n\t"
        "pop  r16\n\t"
        "pop  r15\n\t"
        "pop  r14\n\t"
        "pop  r13\n\t"
        "pop  r12\n\t"
        "pop  r11\n\t"
        "pop  r10\n\t"
        "pop  r9\n\t"
        "pop  r8\n\t"
        "pop  r7\n\t"
        "pop  r6\n\t"
        "pop  r5\n\t"
        "pop  r4\n\t"
        "pop  r3\n\t"
        "pop  r2\n\t"
        "ret\n\t");
}
#endif

// gcApply, row by row: round(sum of a_c m_c / 2^15), c = 0..2, as
//   floor((sum of floor(a_c m_c / 2) + 2^13) / 2^14)
// where an element with its bit set in mat.ones is +1.0 and gives a_c * 2^14
// instead. Each product is at most 2^30 in magnitude; halving each first
// keeps the sum of three inside int32 (3 * 2^29 < 2^31).
#ifdef __AVR__
// gcApply in assembly, a naked function with fixed registers: as inline
// assembly with operands it could not be register-allocated once link-time
// optimisation inlined it into a larger caller. ABI (avr-gcc): &mat
// r25:r24, ax r23:r22, ay r21:r20, az r19:r18, &sum r17:r16. Z walks the
// elements, X the outputs; r25:r24 = mat.ones (shifted 3 per row), r16:r17
// = the element (MULSU takes r16..r23 only: so are the inputs), r8..r11 the
// term, r12..r15 the sum, r7 = 0 (r1 is busy with MUL results), r6 the row
// count.
// One element: the signed 16x16-bit product (MUL/MULS/MULSU, sign
// extension by SBC of MULSU's carry) halved by ASR/ROR, added into the sum;
// an element marked +1.0 jumps out of line (label N) for a * 2^14 from byte
// moves and comes back (label N + 1).
#define GC_TERM(AL, AH, BIT, N, ACC)                                            \
    "ld   r16, Z+\n\t"                                                        \
    "ld   r17, Z+\n\t"                                                        \
    "sbrc r24, " BIT "\n\t"                                                   \
    "rjmp " #N "f\n\t"                                                        \
    "mul  " AL ", r16\n\t"                                                    \
    "movw r8, r0\n\t"                                                         \
    "muls " AH ", r17\n\t"                                                    \
    "movw r10, r0\n\t"                                                        \
    "mulsu " AH ", r16\n\t"                                                   \
    "sbc  r11, r7\n\t"                                                        \
    "add  r9, r0\n\t"                                                         \
    "adc  r10, r1\n\t"                                                        \
    "adc  r11, r7\n\t"                                                        \
    "mulsu r17, " AL "\n\t"                                                   \
    "sbc  r11, r7\n\t"                                                        \
    "add  r9, r0\n\t"                                                         \
    "adc  r10, r1\n\t"                                                        \
    "adc  r11, r7\n\t"                                                        \
    "asr  r11\n\t"                                                            \
    "ror  r10\n\t"                                                            \
    "ror  r9\n\t"                                                             \
    "ror  r8\n"                                                               \
    #N "1:\n\t"                                                               \
    ACC
// The sum r15..r12: the first term of a row sets it, the others add.
#define GC_ACC_FIRST "movw r12, r8\n\t" "movw r14, r10\n\t"
#define GC_ACC_NEXT "add  r12, r8\n\t" "adc  r13, r9\n\t" "adc  r14, r10\n\t" "adc  r15, r11\n\t"

// The +1.0 term of GC_TERM N: a * 2^14 in r11..r8, back to N1.
#define GC_TERM_ONE(AL, AH, N)                                                  \
    #N ":\n\t"                                                                \
    "movw r10, " AL "\n\t"                                                    \
    "clr  r9\n\t"                                                             \
    "clr  r8\n\t"                                                             \
    "asr  r11\n\t"                                                            \
    "ror  r10\n\t"                                                            \
    "ror  r9\n\t"                                                             \
    "asr  r11\n\t"                                                            \
    "ror  r10\n\t"                                                            \
    "ror  r9\n\t"                                                             \
    "rjmp " #N "1b\n\t"

// fx_gc_apply_body: gcApply without its register saves (r6..r17 are
// clobbered), for gcApply and fx_gc_paper. Same registers as gcApply.
extern "C" __attribute__((naked, used, externally_visible, noinline)) FX_OWN_TEXT("fx_gc_apply_body") void fx_gc_apply_body()
{
    __asm__ volatile(
        "movw r30, r24\n\t"            // Z = mat.m
        "movw r26, r16\n\t"            // X = &sum.x (x, y, z: consecutive int32)
        "ldd  r24, Z+18\n\t"           // mat.ones (offset 18 in GcMatrix)
        "ldd  r25, Z+19\n\t"
        "clr  r7\n\t"
        "ldi  r16, 3\n\t"
        "mov  r6, r16\n"
        "1:\n\t"
        GC_TERM("r22", "r23", "0", 5, GC_ACC_FIRST)
        GC_TERM("r20", "r21", "1", 6, GC_ACC_NEXT)
        GC_TERM("r18", "r19", "2", 7, GC_ACC_NEXT)
        // floor((s + 2^13) / 2^14): add 2^13, shift the top three bytes left
        // by 2 into a fifth byte (after the first shift it is all copies of
        // the sign bit, which SBC makes from the carry), keep bytes 2..4
        // (|result| < 2^17) and extend their sign (the carry of the last
        // ROL).
        "ldi  r16, 0x20\n\t"
        "add  r13, r16\n\t"
        "adc  r14, r7\n\t"
        "adc  r15, r7\n\t"
        "lsl  r13\n\t"
        "rol  r14\n\t"
        "rol  r15\n\t"
        "sbc  r8, r8\n\t"
        "lsl  r13\n\t"
        "rol  r14\n\t"
        "rol  r15\n\t"
        "rol  r8\n\t"
        "sbc  r9, r9\n\t"
        "st   X+, r14\n\t"
        "st   X+, r15\n\t"
        "st   X+, r8\n\t"
        "st   X+, r9\n\t"
        // Next row: its +1.0 bits down to bits 0..2.
        "lsr  r25\n\t"
        "ror  r24\n\t"
        "lsr  r25\n\t"
        "ror  r24\n\t"
        "lsr  r25\n\t"
        "ror  r24\n\t"
        "dec  r6\n\t"
        "breq 4f\n\t"
        "rjmp 1b\n"
        GC_TERM_ONE("r22", "r23", 5)
        GC_TERM_ONE("r20", "r21", 6)
        GC_TERM_ONE("r18", "r19", 7)
        "4:\n\t"
        "clr  r1\n\t"
        "ret\n\t");
}

__attribute__((naked, used, externally_visible, noinline)) FX_OWN_TEXT("gcApply") void gcApply(const GcMatrix &, int16_t,
                                                                       int16_t, int16_t, GcVector &)
{
    __asm__ volatile(
        "push r6\n\t"
        "push r7\n\t"
        "push r8\n\t"
        "push r9\n\t"
        "push r10\n\t"
        "push r11\n\t"
        "push r12\n\t"
        "push r13\n\t"
        "push r14\n\t"
        "push r15\n\t"
        "push r16\n\t"
        "push r17\n\t"
        "call fx_gc_apply_body\n\t"
        "pop  r17\n\t"
        "pop  r16\n\t"
        "pop  r15\n\t"
        "pop  r14\n\t"
        "pop  r13\n\t"
        "pop  r12\n\t"
        "pop  r11\n\t"
        "pop  r10\n\t"
        "pop  r9\n\t"
        "pop  r8\n\t"
        "pop  r7\n\t"
        "pop  r6\n\t"
        "ret\n\t");
}
#else
void gcApply(const GcMatrix &mat, int16_t ax, int16_t ay, int16_t az, GcVector &sum)
{
    // Rows (28), (29), (30) into sum.x, sum.y, sum.z.
    const int16_t a[3] = {ax, ay, az};
    int32_t r[3];
    for (uint8_t row = 0; row < 3; ++row) {
        int32_t s = 0;
        for (uint8_t c = 0; c < 3; ++c) {
            if (mat.ones & (1u << (3 * row + c))) s += (int32_t)a[c] * 16384;
            else s += fxMulSS(a[c], mat.m[row][c]) >> 1;   // arithmetic shift (GCC): floor
        }
        r[row] = (s + 8192) >> 14;
    }
    sum.x = r[0];
    sum.y = r[1];
    sum.z = r[2];
}
#endif

uint8_t gcLinear(const GcVector &sum, int16_t lsbPerG, GcVector &linear)
{
    linear = sum;
    if (lsbPerG <= 0) return GC_BAD_SCALE;
    linear.z = sum.z - lsbPerG;
    return 0;
}

// Exact mode without forming the matrix: level = Ry(pitch) Rx(roll) f, with
// E as in computeExact, factored through w = sa fy + ca fz:
//   level.x = cb fx - sb w,  level.y = ca fy - sa fz,  level.z = sb fx + cb w
// Eight 16x16-bit products instead of the matrix's four plus gcApply's nine.
// w is rounded once to counts (w17, |w17| <= 46341, 17 bits: 2 h + l with
// h = w17 >> 1 in int16), so sb w17 = 2 sb h + l sb stays a 16x16 product;
// that rounding adds at most 0.5 count. The sums are formed modulo 2^32:
// each true value is within 2^31 (|level| <= |f| < 2^16 counts).
// m = (sa, ca, sb, cb) magnitudes, neg bit 0..3 = their signs.
#ifdef __AVR__
// In assembly: the C form below spent most of its 900 cycles on the signs,
// register saves and moves. Same arithmetic, step for step (bit-identical);
// the offsets below follow GcResult: sum at 0, linear at 12, flags at 24.

// P (r27:r24) = F (signed, r16..r21 pair) times m at Z+MOFF (unsigned, into
// r22:r23), negated when bit NEGBIT of r11 is set. r10 is zero.
#define GC_SPROD(FL, FH, MOFF, NEGBIT)                                          \
    "ldd  r22, Z+" MOFF "\n\t"                                                \
    "ldd  r23, Z+" MOFF "+1\n\t"                                              \
    "mul  " FL ", r22\n\t"                                                    \
    "movw r24, r0\n\t"                                                        \
    "mulsu " FH ", r23\n\t"                                                   \
    "movw r26, r0\n\t"                                                        \
    "mul  " FL ", r23\n\t"                                                    \
    "add  r25, r0\n\t"                                                        \
    "adc  r26, r1\n\t"                                                        \
    "adc  r27, r10\n\t"                                                       \
    "mulsu " FH ", r22\n\t"                                                   \
    "sbc  r27, r10\n\t"                                                       \
    "add  r25, r0\n\t"                                                        \
    "adc  r26, r1\n\t"                                                        \
    "adc  r27, r10\n\t"                                                       \
    "sbrs r11, " NEGBIT "\n\t"                                                \
    "rjmp 1f\n\t"                                                             \
    "com  r27\n\t"                                                            \
    "com  r26\n\t"                                                            \
    "com  r25\n\t"                                                            \
    "neg  r24\n\t"                                                            \
    "sbci r25, 0xFF\n\t"                                                      \
    "sbci r26, 0xFF\n\t"                                                      \
    "sbci r27, 0xFF\n"                                                        \
    "1:\n\t"

#define GC_ACC_SET "movw r12, r24\n\t" "movw r14, r26\n\t"
#define GC_ACC_ADD "add  r12, r24\n\t" "adc  r13, r25\n\t" "adc  r14, r26\n\t" "adc  r15, r27\n\t"
#define GC_ACC_SUB "sub  r12, r24\n\t" "sbc  r13, r25\n\t" "sbc  r14, r26\n\t" "sbc  r15, r27\n\t"
#define GC_P_TWICE "lsl  r24\n\t" "rol  r25\n\t" "rol  r26\n\t" "rol  r27\n\t"
// P = the magnitude at Z+MOFF as an int32 (0..32768).
#define GC_P_MAG(MOFF)                                                          \
    "ldd  r24, Z+" MOFF "\n\t"                                                \
    "ldd  r25, Z+" MOFF "+1\n\t"                                              \
    "clr  r26\n\t"                                                            \
    "clr  r27\n\t"

// floor((acc + 2^14) / 2^15): bytes r14, r15 and the sign in r25, r24
// (the result fits 17 bits, |w| <= 46341: bit 16 is the sign; after the
// shift the fifth byte is all copies of the sign bit, which SBC makes from
// the carry).
#define GC_ROUND15                                                              \
    "ldi  r24, 0x40\n\t"                                                      \
    "add  r13, r24\n\t"                                                       \
    "adc  r14, r10\n\t"                                                       \
    "adc  r15, r10\n\t"                                                       \
    "lsl  r13\n\t"                                                            \
    "rol  r14\n\t"                                                            \
    "rol  r15\n\t"                                                            \
    "sbc  r25, r25\n\t"                                                       \
    "mov  r24, r25\n\t"

#define GC_STORE(OFF)                                                           \
    "std  Y+" OFF ", r14\n\t"                                                 \
    "std  Y+" OFF "+1, r15\n\t"                                               \
    "std  Y+" OFF "+2, r25\n\t"                                               \
    "std  Y+" OFF "+3, r24\n\t"

// gcCompensate in Exact mode, in assembly, with gcCompensate's own argument
// registers (out r25:r24, mode r22, ax r21:r20, ay r19:r18, az r17:r16,
// alpha r15:r14, beta r13:r12, mu r11:r10, lsbPerG r9:r8), so that
// gcCompensate reaches it by a jump. The levelling is two rotations by one
// subroutine (gc_rot): (y, w) from (fy, fz) by alpha, then (x, z) from
// (fx, w) by beta. *out holds the work (no stack frame): sa, ca at bytes
// 0..3, sb, cb at 8..11, f at 12..17, each read before it is overwritten.
// Naked: the body below is the whole function (its own prologue,
// epilogue and ret); a real C++ definition, so that the symbol is
// visible to the linker under LTO too (symbols defined in top-level
// assembly are not).
// (gcCompensateExact: its symbol is fx_gc_exact, compensation.h.)
__attribute__((naked, used, externally_visible, noinline)) FX_OWN_TEXT("fx_gc_exact") uint8_t gcCompensateExact(GcResult &, GcMode, int16_t, int16_t, int16_t, bangle_t, bangle_t, bangle_t, int16_t)
{
    __asm__ volatile(
        "push r10\n\t"
        "push r11\n\t"
        "push r12\n\t"
        "push r13\n\t"
        "push r14\n\t"
        "push r15\n\t"
        "push r16\n\t"
        "push r17\n\t"
        "push r28\n\t"
        "push r29\n\t"
        "movw r28, r24\n\t"            // Y = out
        "std  Y+12, r20\n\t"           // f = (ax, ay, az)
        "std  Y+13, r21\n\t"
        "std  Y+14, r18\n\t"
        "std  Y+15, r19\n\t"
        "std  Y+16, r16\n\t"
        "std  Y+17, r17\n\t"
        // fx_sincos_r (fxSinCosMag with register results, fixed_point.cpp;
        // it keeps r2..r17 and Y) for alpha and beta.
        "movw r24, r14\n\t"
        "call fx_sincos_r\n\t"
        "std  Y+0, r20\n\t"            // sa
        "std  Y+1, r21\n\t"
        "std  Y+2, r22\n\t"            // ca
        "std  Y+3, r23\n\t"
        "mov  r11, r19\n\t"            // alpha's quadrant
        "movw r24, r12\n\t"
        "call fx_sincos_r\n\t"
        "std  Y+8, r20\n\t"            // sb
        "std  Y+9, r21\n\t"
        "std  Y+10, r22\n\t"           // cb
        "std  Y+11, r23\n\t"
        // Sign bits in r11 (bit 0..3: sa, ca, sb, cb negative) from the
        // quadrants q (bits 7..6): sin < 0 when bit 7 is set, cos < 0 when
        // bits 7 and 6 differ.
        "clr  r24\n\t"
        "sbrc r11, 7\n\t"
        "ori  r24, 0x01\n\t"
        "mov  r0, r11\n\t"
        "lsl  r0\n\t"
        "eor  r0, r11\n\t"
        "sbrc r0, 7\n\t"
        "ori  r24, 0x02\n\t"
        "sbrc r19, 7\n\t"
        "ori  r24, 0x04\n\t"
        "mov  r0, r19\n\t"
        "lsl  r0\n\t"
        "eor  r0, r19\n\t"
        "sbrc r0, 7\n\t"
        "ori  r24, 0x08\n\t"
        "mov  r11, r24\n\t"
        "call fx_gc_level\n\t"
        "pop  r29\n\t"
        "pop  r28\n\t"
        "pop  r17\n\t"
        "pop  r16\n\t"
        "pop  r15\n\t"
        "pop  r14\n\t"
        "pop  r13\n\t"
        "pop  r12\n\t"
        "pop  r11\n\t"
        "pop  r10\n\t"
        "ret\n\t");
}


// fx_gc_level: the levelling itself, for fx_gc_exact and fx_gc_tilt (no
// register saves: r10..r21, r24..r27, Z are clobbered). In: Y = out with f
// at Y+12..17 and the magnitudes (sa, ca) at Y+0..3, (sb, cb) at Y+8..11
// (Q15, 0..32768), their signs in bits 0..3 of r11, lsbPerG in r9:r8. Out:
// *out written, the flags in r24, r1 = 0.
extern "C" __attribute__((naked, used, externally_visible, noinline)) FX_OWN_TEXT("fx_gc_level") void fx_gc_level()
{
    __asm__ volatile(
        "clr  r10\n\t"
        "ldd  r16, Y+12\n\t"           // fx
        "ldd  r17, Y+13\n\t"
        "ldd  r18, Y+14\n\t"           // u = fy
        "ldd  r19, Y+15\n\t"
        "ldd  r20, Y+16\n\t"           // v = fz
        "ldd  r21, Y+17\n\t"
        // Rx: y = ca fy - sa fz to sum.y and linear.y, w = sa fy + ca fz.
        "movw r30, r28\n\t"            // Z = (sa, ca)
        "clt\n\t"
        "rcall 5f\n\t"
        // w rounded to counts, as 2 h + l: h = w >> 1 (int16), l in T.
        "bst  r14, 0\n\t"
        "asr  r25\n\t"
        "ror  r15\n\t"
        "ror  r14\n\t"
        "movw r20, r14\n\t"            // v = h
        "movw r18, r16\n\t"            // u = fx
        // Ry: x = cb fx - sb w to sum.x and linear.x (Y moved back by 4),
        // z = sb fx + cb w. Sign bits of sb, cb down to bits 0, 1; bit 7:
        // v is h (its products doubled, plus l).
        "lsr  r11\n\t"
        "lsr  r11\n\t"
        "ldi  r24, 0x80\n\t"
        "or   r11, r24\n\t"
        "adiw r30, 8\n\t"              // Z = (sb, cb)
        "sbiw r28, 4\n\t"
        "rcall 5f\n\t"
        "adiw r28, 4\n\t"
        GC_STORE("8")
        // linear.z = z - lsbPerG; lsbPerG <= 0: GC_BAD_SCALE, z kept.
        "clr  r18\n\t"
        "cp   r10, r8\n\t"
        "cpc  r10, r9\n\t"
        "brge 8f\n\t"
        "sub  r14, r8\n\t"
        "sbc  r15, r9\n\t"
        "sbc  r25, r10\n\t"
        "sbc  r24, r10\n\t"
        "rjmp 9f\n"
        "8:\n\t"
        "ldi  r18, 0x10\n"             // GC_BAD_SCALE
        "9:\n\t"
        GC_STORE("20")
        "std  Y+24, r18\n\t"           // out->flags
        "mov  r24, r18\n\t"
        "clr  r1\n\t"
        "ret\n"
        // gc_rot: one rotation. u = r19:r18, v = r21:r20 (if bit 7 of r11:
        // v is h of 2 h + l, l in T), Z = (s, c) magnitudes with signs in
        // bits 0, 1 of r11; r10 = 0. c u - s v to Y+4 and Y+16 (rounded);
        // s u + c v rounded in r24:r25:r15:r14 (sign bytes r24, r25).
        "5:\n\t"
        GC_SPROD("r18", "r19", "2", "1")
        GC_ACC_SET
        GC_SPROD("r20", "r21", "0", "0")
        "sbrs r11, 7\n\t"
        "rjmp 1f\n\t"
        GC_P_TWICE
        "1:\n\t"
        GC_ACC_SUB
        "brtc 2f\n\t"
        GC_P_MAG("0")
        "sbrc r11, 0\n\t"
        "rjmp 3f\n\t"
        GC_ACC_SUB
        "rjmp 2f\n"
        "3:\n\t"
        GC_ACC_ADD
        "2:\n\t"
        GC_ROUND15
        GC_STORE("4")
        GC_STORE("16")
        GC_SPROD("r18", "r19", "0", "0")
        GC_ACC_SET
        GC_SPROD("r20", "r21", "2", "1")
        "sbrs r11, 7\n\t"
        "rjmp 1f\n\t"
        GC_P_TWICE
        "1:\n\t"
        GC_ACC_ADD
        "brtc 2f\n\t"
        GC_P_MAG("2")
        "sbrc r11, 1\n\t"
        "rjmp 3f\n\t"
        GC_ACC_ADD
        "rjmp 2f\n"
        "3:\n\t"
        GC_ACC_SUB
        "2:\n\t"
        GC_ROUND15
        "ret\n\t");
}

// gcCompensateTilt in assembly: out r25:r24, ax r23:r22, ay r21:r20, az
// r19:r18, &tilt r17:r16, lsbPerG r15:r14. The Q14 sines and cosines become
// fx_gc_level's Q15 magnitudes (2 |v|: 16384 -> 32768) and sign bits, with
// sb = -sin pitch and cb = cos pitch (beta = -pitch).
// GC_TILT_MAG(IN, OUT, BIT): the value at Z+IN (r25:r24 after the load
// when IN is empty: already there) -> its magnitude at Y+OUT, bit BIT of
// r11 set if negative. r1 = 0.
#define GC_TILT_MAG(OUT, BIT)                                                   \
    "sbrs r25, 7\n\t"                                                        \
    "rjmp 1f\n\t"                                                            \
    "set\n\t"                                                                \
    "bld  r11, " BIT "\n\t"                                                  \
    "neg  r25\n\t"                                                           \
    "neg  r24\n\t"                                                           \
    "sbc  r25, r1\n"                                                          \
    "1:\n\t"                                                                 \
    "lsl  r24\n\t"                                                           \
    "rol  r25\n\t"                                                           \
    "std  Y+" OUT ", r24\n\t"                                                \
    "std  Y+" OUT "+1, r25\n\t"
__attribute__((naked, used, externally_visible, noinline)) FX_OWN_TEXT("fx_gc_tilt") uint8_t gcCompensateTilt(GcResult &, int16_t, int16_t, int16_t, const FxTilt &, int16_t)
{
    static_assert(sizeof(FxTilt) == 8 && offsetof(FxTilt, cosRoll) == 2 && offsetof(FxTilt, sinPitch) == 4 &&
                      offsetof(FxTilt, cosPitch) == 6,
                  "fx_gc_tilt reads FxTilt at these offsets");
    __asm__ volatile(
        "push r8\n\t"
        "push r9\n\t"
        "push r10\n\t"
        "push r11\n\t"
        "push r12\n\t"
        "push r13\n\t"
        "push r14\n\t"
        "push r15\n\t"
        "push r16\n\t"
        "push r17\n\t"
        "push r28\n\t"
        "push r29\n\t"
        "movw r28, r24\n\t"            // Y = out
        "std  Y+12, r22\n\t"           // f = (ax, ay, az)
        "std  Y+13, r23\n\t"
        "std  Y+14, r20\n\t"
        "std  Y+15, r21\n\t"
        "std  Y+16, r18\n\t"
        "std  Y+17, r19\n\t"
        "movw r8, r14\n\t"             // lsbPerG
        "movw r30, r16\n\t"            // Z = tilt
        "clr  r11\n\t"                 // sign bits
        "ldd  r24, Z+0\n\t"            // sa = sin roll
        "ldd  r25, Z+1\n\t"
        GC_TILT_MAG("0", "0")
        "ldd  r24, Z+2\n\t"            // ca = cos roll
        "ldd  r25, Z+3\n\t"
        GC_TILT_MAG("2", "1")
        "ldd  r24, Z+4\n\t"            // sb = -sin pitch
        "ldd  r25, Z+5\n\t"
        "com  r25\n\t"
        "neg  r24\n\t"
        "sbci r25, 0xFF\n\t"
        GC_TILT_MAG("8", "2")
        "ldd  r24, Z+6\n\t"            // cb = cos pitch
        "ldd  r25, Z+7\n\t"
        GC_TILT_MAG("10", "3")
        "call fx_gc_level\n\t"
        "pop  r29\n\t"
        "pop  r28\n\t"
        "pop  r17\n\t"
        "pop  r16\n\t"
        "pop  r15\n\t"
        "pop  r14\n\t"
        "pop  r13\n\t"
        "pop  r12\n\t"
        "pop  r11\n\t"
        "pop  r10\n\t"
        "pop  r9\n\t"
        "pop  r8\n\t"
        "ret\n\t");
}
#undef GC_TILT_MAG

#else
// a * (+-m) for an int16 a and a Q15 magnitude m in [0, 32768] with its
// sign: exact, |result| <= 2^30.
static int32_t mulSigned(int16_t a, uint16_t m, bool negative)
{
    const int32_t p = fxMulSU(a, m);
    return negative ? -p : p;
}

// floor((v + 2^14) / 2^15) of a value given modulo 2^32 whose true value
// lies in [-2^31, 2^31): the high word times 2 plus bit 15 (uint32 -> int16
// and int32 conversions modulo 2^16 / 2^32, GCC).
static int32_t roundQ15(uint32_t v)
{
    v += 0x4000UL;
    return (int32_t)(int16_t)(uint16_t)(v >> 16) * 2 + (uint8_t)((uint8_t)(v >> 8) >> 7);
}

// The levelling from the magnitudes (Q15, 0..32768) and signs of sa, ca,
// sb, cb (fx_gc_level on the AVR).
static void levelMags(GcVector &out, int16_t fx, int16_t fy, int16_t fz, uint16_t sa, uint16_t ca, uint16_t sb,
                      uint16_t cb, bool nsa, bool nca, bool nsb, bool ncb)
{
    // Rx: y = ca fy - sa fz, w = sa fy + ca fz.
    out.y = roundQ15((uint32_t)mulSigned(fy, ca, nca) - (uint32_t)mulSigned(fz, sa, nsa));
    const int32_t w17 = roundQ15((uint32_t)mulSigned(fy, sa, nsa) + (uint32_t)mulSigned(fz, ca, nca));
    const int16_t h = (int16_t)(w17 >> 1);            // arithmetic shift (GCC): floor
    const bool l = (w17 & 1) != 0;
    // sb w17 and cb w17 as 2 (s h) + l s.
    const uint32_t sbw = (uint32_t)mulSigned(h, sb, nsb) * 2u +
                         (l ? (uint32_t)(nsb ? -(int32_t)sb : (int32_t)sb) : 0u);
    const uint32_t cbw = (uint32_t)mulSigned(h, cb, ncb) * 2u +
                         (l ? (uint32_t)(ncb ? -(int32_t)cb : (int32_t)cb) : 0u);
    // Ry: x = cb fx - sb w, z = sb fx + cb w.
    out.x = roundQ15((uint32_t)mulSigned(fx, cb, ncb) - sbw);
    out.z = roundQ15((uint32_t)mulSigned(fx, sb, nsb) + cbw);
}

static void levelExact(GcVector &out, int16_t fx, int16_t fy, int16_t fz, bangle_t alpha,
                       bangle_t beta)
{
    uint16_t sa, ca, sb, cb;
    const uint8_t ga = fxSinCosMag(alpha, sa, ca);
    const uint8_t gb = fxSinCosMag(beta, sb, cb);
    levelMags(out, fx, fy, fz, sa, ca, sb, cb, sinNeg(ga), cosNeg(ga), sinNeg(gb), cosNeg(gb));
}

// A Q14 sine or cosine as fx_gc_level's Q15 magnitude: 2 |v|.
static uint16_t magQ15(q14_t v)
{
    return (uint16_t)((uint16_t)(v < 0 ? -(int32_t)v : v) * 2u);
}
#endif

// The end of gcCompensate: linear = (sum.x, sum.y, sum.z - lsbPerG) as
// gcLinear, written out (a call and a struct copy cost more than the
// subtraction), and the flags.
static inline uint8_t finish(GcResult &out, int16_t lsbPerG, uint8_t flags)
{
    out.linear.x = out.sum.x;
    out.linear.y = out.sum.y;
    int32_t z = out.sum.z;
    if (lsbPerG > 0) z -= lsbPerG;
    else flags |= GC_BAD_SCALE;
    out.linear.z = z;
    out.flags = flags;
    return flags;
}

// gcCompensate in Paper mode.
#ifdef __AVR__
// In assembly, with gcCompensate's argument registers (out r25:r24, ax
// r21:r20, ay r19:r18, az r17:r16, alpha r15:r14, beta r13:r12, mu r11:r10,
// lsbPerG r9:r8; mode unused): the dispatcher jumps here with them in place.
// Same steps as the C form below: the matrix (fx_gc_pm_body), gcApply's body,
// then linear and the flags as finish(), with one set of register saves for
// all of them. The matrix is built in *out itself (GcMatrix, 22 bytes, fits
// the 25 of GcResult): gcApply reads row r (bytes 6r..6r+5, and mat.ones
// first) before it writes sum[r] (bytes 4r..4r+3), so every byte is read
// before it is overwritten; linear then overwrites the rest.
static_assert(sizeof(GcMatrix) <= offsetof(GcResult, flags),
              "fx_gc_paper builds the matrix in the GcResult before out->flags");
__attribute__((naked, used, externally_visible, noinline)) FX_OWN_TEXT("fx_gc_paper") uint8_t compensatePaperAsm(
    GcResult &, GcMode, int16_t, int16_t, int16_t, bangle_t, bangle_t, bangle_t, int16_t)
    __asm__("fx_gc_paper");
__attribute__((naked, used, externally_visible, noinline)) FX_OWN_TEXT("fx_gc_paper") uint8_t compensatePaperAsm(
    GcResult &, GcMode, int16_t, int16_t, int16_t, bangle_t, bangle_t, bangle_t, int16_t)
{
    __asm__ volatile(
        "push r2\n\t"
        "push r3\n\t"
        "push r4\n\t"
        "push r5\n\t"
        "push r6\n\t"
        "push r7\n\t"
        "push r8\n\t"
        "push r9\n\t"
        "push r10\n\t"
        "push r11\n\t"
        "push r12\n\t"
        "push r13\n\t"
        "push r14\n\t"
        "push r15\n\t"
        "push r16\n\t"
        "push r17\n\t"
        "push r28\n\t"
        "push r29\n\t"
        "push r8\n\t"                  // lsbPerG, az, ay, ax: over the matrix
        "push r9\n\t"
        "push r16\n\t"
        "push r17\n\t"
        "push r18\n\t"
        "push r19\n\t"
        "push r20\n\t"
        "push r21\n\t"
        "movw r22, r14\n\t"            // alpha (r25:r24 = out = the matrix)
        "movw r20, r12\n\t"            // beta
        "movw r18, r10\n\t"            // mu
        "call fx_gc_pm_body\n\t"       // Y = out on return
        "std  Y+24, r24\n\t"           // out->flags = the matrix's flags
        "pop  r23\n\t"                 // ax
        "pop  r22\n\t"
        "pop  r21\n\t"                 // ay
        "pop  r20\n\t"
        "pop  r19\n\t"                 // az
        "pop  r18\n\t"
        "movw r24, r28\n\t"            // mat = out
        "movw r16, r28\n\t"            // &out->sum
        "call fx_gc_apply_body\n\t"
        "pop  r9\n\t"                  // lsbPerG
        "pop  r8\n\t"
        // linear = (sum.x, sum.y, sum.z - lsbPerG); lsbPerG <= 0:
        // GC_BAD_SCALE and z kept.
        "ldd  r24, Y+0\n\t"
        "std  Y+12, r24\n\t"
        "ldd  r24, Y+1\n\t"
        "std  Y+13, r24\n\t"
        "ldd  r24, Y+2\n\t"
        "std  Y+14, r24\n\t"
        "ldd  r24, Y+3\n\t"
        "std  Y+15, r24\n\t"
        "ldd  r24, Y+4\n\t"
        "std  Y+16, r24\n\t"
        "ldd  r24, Y+5\n\t"
        "std  Y+17, r24\n\t"
        "ldd  r24, Y+6\n\t"
        "std  Y+18, r24\n\t"
        "ldd  r24, Y+7\n\t"
        "std  Y+19, r24\n\t"
        "ldd  r24, Y+8\n\t"
        "ldd  r25, Y+9\n\t"
        "ldd  r26, Y+10\n\t"
        "ldd  r27, Y+11\n\t"
        "ldd  r18, Y+24\n\t"
        "cp   r1, r8\n\t"
        "cpc  r1, r9\n\t"
        "brge 3f\n\t"
        "sub  r24, r8\n\t"
        "sbc  r25, r9\n\t"
        "sbc  r26, r1\n\t"
        "sbc  r27, r1\n\t"
        "rjmp 4f\n"
        "3:\n\t"
        "ori  r18, 0x10\n"             // GC_BAD_SCALE
        "4:\n\t"
        "std  Y+20, r24\n\t"
        "std  Y+21, r25\n\t"
        "std  Y+22, r26\n\t"
        "std  Y+23, r27\n\t"
        "std  Y+24, r18\n\t"
        "mov  r24, r18\n\t"
        "pop  r29\n\t"
        "pop  r28\n\t"
        "pop  r17\n\t"
        "pop  r16\n\t"
        "pop  r15\n\t"
        "pop  r14\n\t"
        "pop  r13\n\t"
        "pop  r12\n\t"
        "pop  r11\n\t"
        "pop  r10\n\t"
        "pop  r9\n\t"
        "pop  r8\n\t"
        "pop  r7\n\t"
        "pop  r6\n\t"
        "pop  r5\n\t"
        "pop  r4\n\t"
        "pop  r3\n\t"
        "pop  r2\n\t"
        "ret\n\t");
}
#else
static uint8_t compensatePaper(GcResult &out, GcMode mode, int16_t ax, int16_t ay, int16_t az,
                               bangle_t alpha, bangle_t beta, bangle_t mu, int16_t lsbPerG)
{
    (void)mode;
    GcMatrix mat;
    const uint8_t flags = computePaper(mat, alpha, beta, mu);
    gcApply(mat, ax, ay, az, out.sum);
    return finish(out, lsbPerG, flags);
}
#endif

#ifdef __AVR__
// gcCompensate: a two-way jump on mode (r22) with every argument left in
// place (avr-gcc 5.4 would not turn these calls into jumps: it saved and
// moved all nine arguments first, about 60 cycles).
// Naked: the body below is the whole function (its own prologue,
// epilogue and ret); a real C++ definition, so that the symbol is
// visible to the linker under LTO too (symbols defined in top-level
// assembly are not).
__attribute__((naked, used, externally_visible, noinline)) FX_OWN_TEXT("gcCompensate") uint8_t gcCompensate(GcResult &, GcMode, int16_t, int16_t, int16_t, bangle_t, bangle_t, bangle_t, int16_t)
{
    __asm__ volatile(
        "cpi  r22, 1\n\t"   // GcMode::Exact
        "brne 1f\n\t"
        "jmp  fx_gc_exact\n"
        "1:\n\t"
        "jmp  fx_gc_paper\n\t");
}

#else
uint8_t gcCompensateExact(GcResult &out, GcMode, int16_t ax, int16_t ay, int16_t az, bangle_t alpha,
                          bangle_t beta, bangle_t, int16_t lsbPerG)
{
    levelExact(out.sum, ax, ay, az, alpha, beta);
    return finish(out, lsbPerG, 0);
}

uint8_t gcCompensateTilt(GcResult &out, int16_t ax, int16_t ay, int16_t az, const FxTilt &tilt, int16_t lsbPerG)
{
    // beta = -pitch: sin beta = -sin pitch, cos beta = cos pitch.
    const q14_t sb = (q14_t)-tilt.sinPitch;
    levelMags(out.sum, ax, ay, az, magQ15(tilt.sinRoll), magQ15(tilt.cosRoll), magQ15(sb), magQ15(tilt.cosPitch),
              tilt.sinRoll < 0, tilt.cosRoll < 0, sb < 0, tilt.cosPitch < 0);
    return finish(out, lsbPerG, 0);
}

uint8_t gcCompensate(GcResult &out, GcMode mode, int16_t ax, int16_t ay, int16_t az,
                     bangle_t alpha, bangle_t beta, bangle_t mu, int16_t lsbPerG)
{
    if (mode == GcMode::Exact) return gcCompensateExact(out, mode, ax, ay, az, alpha, beta, mu, lsbPerG);
    return compensatePaper(out, mode, ax, ay, az, alpha, beta, mu, lsbPerG);
}
#endif

#ifdef __AVR__
// gcLinearBody in assembly (670 cycles in C, mostly register saves and
// moves around the two sin/cos calls): ABI (avr-gcc) ax r25:r24, ay r23:r22,
// az r21:r20, alpha r19:r18, beta r17:r16, lsbPerG r15:r14, &out r13:r12;
// result r24. Same arithmetic as the C form below (bit-identical): five
// rounded products by one subroutine, three outputs by another. f waits in
// the low words of out, sa, ca and alpha's quadrant in their high words.
// lsbPerG <= 0 takes the same path with g = 0 (every product 0: out = f).
// Naked: the body below is the whole function (its own prologue,
// epilogue and ret); a real C++ definition, so that the symbol is
// visible to the linker under LTO too (symbols defined in top-level
// assembly are not).
__attribute__((naked, used, externally_visible, noinline)) FX_OWN_TEXT("gcLinearBody") uint8_t gcLinearBody(int16_t, int16_t, int16_t, bangle_t, bangle_t, int16_t, GcVector &)
{
    __asm__ volatile(
        "push r2\n\t"
        "push r3\n\t"
        "push r4\n\t"
        "push r5\n\t"
        "push r6\n\t"
        "push r7\n\t"
        "push r16\n\t"
        "push r17\n\t"
        "push r28\n\t"
        "push r29\n\t"
        "movw r28, r12\n\t"            // Y = out
        "std  Y+0, r24\n\t"            // f
        "std  Y+1, r25\n\t"
        "std  Y+4, r22\n\t"
        "std  Y+5, r23\n\t"
        "std  Y+8, r20\n\t"
        "std  Y+9, r21\n\t"
        // fx_sincos_r (fixed_point.cpp; keeps r2..r17 and Y): alpha, then
        // beta (sb r21:r20, cb r23:r22, quadrant r19).
        "movw r24, r18\n\t"
        "call fx_sincos_r\n\t"
        "std  Y+2, r20\n\t"            // sa
        "std  Y+3, r21\n\t"
        "std  Y+6, r22\n\t"            // ca
        "std  Y+7, r23\n\t"
        "std  Y+10, r19\n\t"           // alpha's quadrant
        "movw r24, r16\n\t"
        "call fx_sincos_r\n\t"
        "std  Y+11, r19\n\t"           // beta's quadrant
        "clr  r19\n\t"                 // zero for mulq
        "movw r16, r14\n\t"            // g = lsbPerG, or 0 if it is <= 0
        "cp   r1, r14\n\t"
        "cpc  r1, r15\n\t"
        "brlt 1f\n\t"
        "clr  r16\n\t"
        "clr  r17\n"
        "1:\n\t"
        "movw r24, r22\n\t"            // ca cb
        "ldd  r26, Y+6\n\t"
        "ldd  r27, Y+7\n\t"
        "rcall 8f\n\t"
        "movw r2, r30\n\t"
        "ldd  r26, Y+2\n\t"            // sa cb
        "ldd  r27, Y+3\n\t"
        "rcall 8f\n\t"
        "movw r4, r30\n\t"
        "movw r24, r16\n\t"            // gx = g sb
        "movw r26, r20\n\t"
        "rcall 8f\n\t"
        "movw r6, r30\n\t"
        "movw r26, r2\n\t"             // gz = g (ca cb)
        "rcall 8f\n\t"
        "movw r2, r30\n\t"
        "movw r26, r4\n\t"             // gy = g (sa cb)
        "rcall 8f\n\t"
        "movw r4, r30\n\t"
        // Signs (quadrants q: sin < 0 when bit 7 is set, cos < 0 when bits
        // 7 and 6 differ): x adds g sb if sin beta < 0; y adds if sin alpha
        // < 0 differs from cos beta < 0; z if cos alpha < 0 differs from it.
        "ldd  r20, Y+10\n\t"           // qa
        "ldd  r21, Y+11\n\t"           // qb
        "mov  r22, r21\n\t"            // bit 7: cos beta < 0
        "lsl  r22\n\t"
        "eor  r22, r21\n\t"
        "movw r30, r28\n\t"
        "movw r18, r6\n\t"
        "bst  r21, 7\n\t"
        "rcall 9f\n\t"
        "adiw r30, 4\n\t"
        "movw r18, r4\n\t"
        "mov  r0, r20\n\t"
        "eor  r0, r22\n\t"
        "bst  r0, 7\n\t"
        "rcall 9f\n\t"
        "adiw r30, 4\n\t"
        "movw r18, r2\n\t"
        "mov  r0, r20\n\t"
        "lsl  r0\n\t"
        "eor  r0, r20\n\t"             // bit 7: cos alpha < 0
        "eor  r0, r22\n\t"
        "bst  r0, 7\n\t"
        "rcall 9f\n\t"
        "clr  r24\n\t"                 // flags: GC_BAD_SCALE if lsbPerG <= 0
        "cp   r1, r14\n\t"
        "cpc  r1, r15\n\t"
        "brlt 1f\n\t"
        "ldi  r24, 0x10\n"
        "1:\n\t"
        "pop  r29\n\t"
        "pop  r28\n\t"
        "pop  r17\n\t"
        "pop  r16\n\t"
        "pop  r7\n\t"
        "pop  r6\n\t"
        "pop  r5\n\t"
        "pop  r4\n\t"
        "pop  r3\n\t"
        "pop  r2\n\t"
        "ret\n"
        // r31:r30 = roundQ30(r25:r24 * r27:r26): bytes 1..3 of the product
        // (r18, r31:r30), + 2^14, shifted left once. r19 is zero.
        "8:\n\t"
        "mul  r24, r26\n\t"
        "mov  r18, r1\n\t"
        "mul  r25, r27\n\t"
        "movw r30, r0\n\t"
        "mul  r24, r27\n\t"
        "add  r18, r0\n\t"
        "adc  r30, r1\n\t"
        "adc  r31, r19\n\t"
        "mul  r25, r26\n\t"
        "add  r18, r0\n\t"
        "adc  r30, r1\n\t"
        "adc  r31, r19\n\t"
        "clr  r1\n\t"
        "subi r18, 0xC0\n\t"
        "sbci r30, 0xFF\n\t"
        "sbci r31, 0xFF\n\t"
        "lsl  r18\n\t"
        "rol  r30\n\t"
        "rol  r31\n\t"
        "ret\n"
        // Z[0..3] = sext(Z[0..1]) - r19:r18, or + if T is set. r1 is zero.
        "9:\n\t"
        "ld   r24, Z\n\t"
        "ldd  r25, Z+1\n\t"
        "clr  r26\n\t"
        "sbrc r25, 7\n\t"
        "com  r26\n\t"
        "mov  r27, r26\n\t"
        "brts 1f\n\t"
        "sub  r24, r18\n\t"
        "sbc  r25, r19\n\t"
        "sbc  r26, r1\n\t"
        "sbc  r27, r1\n\t"
        "rjmp 2f\n"
        "1:\n\t"
        "add  r24, r18\n\t"
        "adc  r25, r19\n\t"
        "adc  r26, r1\n\t"
        "adc  r27, r1\n"
        "2:\n\t"
        "st   Z, r24\n\t"
        "std  Z+1, r25\n\t"
        "std  Z+2, r26\n\t"
        "std  Z+3, r27\n\t"
        "ret\n\t");
}
#else
uint8_t gcLinearBody(int16_t ax, int16_t ay, int16_t az, bangle_t alpha, bangle_t beta,
                     int16_t lsbPerG, GcVector &out)
{
    out.x = ax;
    out.y = ay;
    out.z = az;
    if (lsbPerG <= 0) return GC_BAD_SCALE;
    // f - g (sb, sa cb, ca cb): the products of magnitudes rounded to Q15,
    // then scaled by g (halves away from zero) and signed. Straight-line
    // 16x16-bit products (fixed_mul.h) and 16-bit operands throughout.
    uint16_t sa, ca, sb, cb;
    const uint8_t ga = fxSinCosMag(alpha, sa, ca);
    const uint8_t gb = fxSinCosMag(beta, sb, cb);
    const uint16_t g = (uint16_t)lsbPerG;
    const uint16_t gx = roundQ30(fxMulUU(g, sb));
    const uint16_t gy = roundQ30(fxMulUU(g, roundQ30(fxMulUU(sa, cb))));
    const uint16_t gz = roundQ30(fxMulUU(g, roundQ30(fxMulUU(ca, cb))));
    const bool ncb = cosNeg(gb);
    out.x = sinNeg(gb) ? (int32_t)ax + gx : (int32_t)ax - gx;
    out.y = (sinNeg(ga) != ncb) ? (int32_t)ay + gy : (int32_t)ay - gy;
    out.z = (cosNeg(ga) != ncb) ? (int32_t)az + gz : (int32_t)az - gz;
    return 0;
}
#endif
