// Gravity compensation, fixed point: equations (6)-(30) of Glebov-Avilov and
// Polevoda (2024) in their sin/cos form, and the exact tilt levelling. See
// compensation.h for the model, the angle convention, ranges and flags.
#include "compensation.h"
#include "fixed_mul.h"

// Products of the compensation go through fixed_mul.h: 16x16-bit products
// only (the libgcc widening helpers, or inline MUL in gcApply), never a
// 32x32-bit __mulsi3. The diagnostic projections (gcProjectionsX/Y/Z,
// gcElementQ15) are in compensation_proj.cpp: the compensation itself does
// not link them.

// Clamp an angle of the paper model to +-85 deg (GC_ANGLE_LIMIT), flagging it.
static bangle_t clampAngle(bangle_t a, uint8_t bit, uint8_t &flags)
{
    if (a > GC_ANGLE_LIMIT) { flags |= bit; return GC_ANGLE_LIMIT; }
    if (a < -GC_ANGLE_LIMIT) { flags |= bit; return (bangle_t)-GC_ANGLE_LIMIT; }
    return a;
}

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

// (r y) << up, rounded to its high word: one normalised element.
static uint16_t scaleEl(uint16_t r, uint16_t y, uint8_t up)
{
    return (uint16_t)(((fxMulUU(r, y) << up) + 0x8000UL) >> 16);
}

// One column of M: the vector (f0 f1, f2 f3, f4 f5) (products of Q15
// magnitudes of sines and cosines; signs in bits 0..2 of neg) divided by its
// length, stored at elements idx, idx + 3, idx + 6.
// Sab^2 = (ca cb)^2 + (sa cb)^2 + (sb ca)^2 is exactly 1 - sa^2 sb^2 (and
// likewise for Sam, Sbm), so this is the sin/cos form of (6)-(8), (14)-(16),
// (22)-(24); it never subtracts nearly equal numbers, and the length comes
// from the same rounded components it divides, so the column has unit length
// to the rounding of its elements.
// Precondition: the largest product is at least 2^26 (true for |angles| <=
// 85 deg: the length is at least sqrt(1 - sin^4 85deg) = 0.123, the largest
// component at least 0.123 / sqrt 3 = 0.071 > 2^-4).
static void normColumn(GcMatrix &mat, uint8_t idx, uint16_t bit, uint16_t f0, uint16_t f1,
                       uint16_t f2, uint16_t f3, uint16_t f4, uint16_t f5, uint8_t neg)
{
    uint32_t n0 = fxMulUU(f0, f1), n1 = fxMulUU(f2, f3), n2 = fxMulUU(f4, f5);   // Q30
    uint32_t mx = n0 > n1 ? n0 : n1;
    if (n2 > mx) mx = n2;
    // Block scaling: r = (n << k) / 2^16 with k in 1..4 so that the largest r
    // lies in [2^14, 2^15]: 15 significant bits whatever the length.
    uint8_t k = 4;
    do {
        n0 <<= 1;
        n1 <<= 1;
        n2 <<= 1;
        mx <<= 1;
    } while (--k && mx < 0x40000000UL);
    const uint16_t r0 = (uint16_t)((n0 + 0x8000UL) >> 16);
    const uint16_t r1 = (uint16_t)((n1 + 0x8000UL) >> 16);
    const uint16_t r2 = (uint16_t)((n2 + 0x8000UL) >> 16);
    // Squared length, each square <= 2^30, the sum in [2^28, 3 * 2^30].
    const uint32_t len2 = fxMulUU(r0, r0) + fxMulUU(r1, r1) + fxMulUU(r2, r2);
    int8_t sh;
    const uint16_t y = fxRsqrt(len2, sh);   // 1/sqrt(len2 / 2^30) = y / 2^15 * 2^sh
    // r / sqrt(len2) in Q15 = r * y * 2^sh / 2^15 = (r * y) << (sh + 1) >> 16.
    // len2 >= 2^28, so sh <= 1 (sh = 1 only for len2 = 2^28: r <= 2^14);
    // every element is at most 1, so the shifted product stays below
    // 2^31 + 2^15.
    const uint8_t up = (uint8_t)(sh + 1);
    setEl(mat, idx, bit, scaleEl(r0, y, up), neg & 1);
    setEl(mat, (uint8_t)(idx + 3), (uint16_t)(bit << 3), scaleEl(r1, y, up), neg & 2);
    setEl(mat, (uint8_t)(idx + 6), (uint16_t)(bit << 6), scaleEl(r2, y, up), neg & 4);
}

static bool sinNeg(uint8_t s) { return (s & FX_SIN_NEGATIVE) != 0; }
static bool cosNeg(uint8_t s) { return (s & FX_COS_NEGATIVE) != 0; }

// Paper mode, (6)-(30): mu == 0 takes the short path (columns x and y need no
// normalisation). One body for both entry points, so that they agree bit for
// bit.
static uint8_t computePaper(GcMatrix &mat, bangle_t alpha, bangle_t beta, bangle_t mu)
{
    uint8_t flags = 0;
    alpha = clampAngle(alpha, GC_ALPHA_CLAMPED, flags);
    beta = clampAngle(beta, GC_BETA_CLAMPED, flags);
    uint16_t sa, ca, sb, cb;
    // Within +-85 deg the cosines are positive: only the sine signs matter.
    const bool na = sinNeg(fxSinCosMag(alpha, sa, ca));
    const bool nb = sinNeg(fxSinCosMag(beta, sb, cb));
    mat.ones = 0;
    if (mu == 0) {
        // Column x with mu = 0: Sbm = 1, so (1/Dx)(1, -tg mu, tg beta) = (cb, 0, sb).
        // Column y with mu = 0: (1/Dy)(-tg mu, 1, tg alpha) = (0, ca, sa).
        setEl(mat, 0, 0x001, cb, false);
        mat.m[1][0] = 0;
        setEl(mat, 6, 0x040, sb, nb);
        mat.m[0][1] = 0;
        setEl(mat, 4, 0x010, ca, false);
        setEl(mat, 7, 0x080, sa, na);
    } else {
        mu = clampAngle(mu, GC_MU_CLAMPED, flags);
        uint16_t sm, cm;
        const bool nm = sinNeg(fxSinCosMag(mu, sm, cm));
        // Column x, (22)-(24): (1/Dx)(1, -tg mu, tg beta) = (cb cm, -sm cb, sb cm) / Sbm.
        normColumn(mat, 0, 0x001, cb, cm, sm, cb, sb, cm, (uint8_t)((nm ? 0 : 2) | (nb ? 4 : 0)));
        // Column y, (14)-(16): (1/Dy)(-tg mu, 1, tg alpha) = (-sm ca, ca cm, sa cm) / Sam.
        normColumn(mat, 1, 0x002, sm, ca, ca, cm, sa, cm, (uint8_t)((nm ? 0 : 1) | (na ? 4 : 0)));
    }
    // Column z, (6)-(8): (1/Dz)(-tg beta, -tg alpha, 1) = (-sb ca, -sa cb, ca cb) / Sab.
    normColumn(mat, 2, 0x004, sb, ca, sa, cb, ca, cb, (uint8_t)((nb ? 0 : 1) | (na ? 0 : 2)));
    mat.mode = GcMode::Paper;
    mat.flags = flags;
    return flags;
}

uint8_t gcComputeMatrixMu0(GcMatrix &mat, bangle_t alpha, bangle_t beta)
{
    return computePaper(mat, alpha, beta, 0);
}

// Gravity's direction in sensor axes, g (-sin pitch, sin roll cos pitch,
// cos roll cos pitch) = (sb, sa cb, ca cb) with roll = alpha, pitch = -beta:
// Q15 magnitudes and signs (bit i: component i negative). Also returns
// sa, ca, sb, cb and their sign bits (fxSinCosMag) for the exact matrix.
struct Tilt {
    uint16_t sa, ca, sb, cb;
    uint8_t ga, gb;
    uint16_t g[3];
    uint8_t gneg;
};

static void tilt(Tilt &t, bangle_t alpha, bangle_t beta)
{
    t.ga = fxSinCosMag(alpha, t.sa, t.ca);
    t.gb = fxSinCosMag(beta, t.sb, t.cb);
    t.g[0] = t.sb;
    t.g[1] = mulQ15(t.sa, t.cb);
    t.g[2] = mulQ15(t.ca, t.cb);
    const bool ncb = cosNeg(t.gb);
    t.gneg = (uint8_t)((sinNeg(t.gb) ? 1 : 0) | ((sinNeg(t.ga) ^ ncb) ? 2 : 0) |
                       ((cosNeg(t.ga) ^ ncb) ? 4 : 0));
}

// level = Ry(pitch) Rx(roll) f with roll = alpha, pitch = -beta:
//   Rx f  = (fx, cr fy - sr fz, sr fy + cr fz)
//   Ry v  = (cp vx + sp vz, vy, -sp vx + cp vz)
// so with sp = -sb, cp = cb, sr = sa, cr = ca:
//   E = [[cb, -sb sa, -sb ca], [0, ca, -sa], [sb, cb sa, cb ca]].
// Its last row is gravity's direction in sensor axes (tilt()).
static uint8_t computeExact(GcMatrix &mat, bangle_t alpha, bangle_t beta)
{
    Tilt t;
    tilt(t, alpha, beta);
    const bool nsa = sinNeg(t.ga), nca = cosNeg(t.ga), nsb = sinNeg(t.gb);
    mat.ones = 0;
    setEl(mat, 0, 0x001, t.cb, cosNeg(t.gb));
    setEl(mat, 1, 0x002, mulQ15(t.sb, t.sa), !(nsb ^ nsa));
    setEl(mat, 2, 0x004, mulQ15(t.sb, t.ca), !(nsb ^ nca));
    mat.m[1][0] = 0;
    setEl(mat, 4, 0x010, t.ca, nca);
    setEl(mat, 5, 0x020, t.sa, !nsa);
    setEl(mat, 6, 0x040, t.g[0], t.gneg & 1);
    setEl(mat, 7, 0x080, t.g[1], t.gneg & 2);
    setEl(mat, 8, 0x100, t.g[2], t.gneg & 4);
    mat.mode = GcMode::Exact;
    mat.flags = 0;
    return 0;
}

uint8_t gcComputeMatrix(GcMatrix &mat, GcMode mode, bangle_t alpha, bangle_t beta, bangle_t mu)
{
    if (mode == GcMode::Exact) return computeExact(mat, alpha, beta);
    return computePaper(mat, alpha, beta, mu);
}

// gcApply, row by row: round(sum of a_c m_c / 2^15), c = 0..2, as
//   floor((sum of floor(a_c m_c / 2) + 2^13) / 2^14)
// where an element with its bit set in mat.ones is +1.0 and gives a_c * 2^14
// instead. Each product is at most 2^30 in magnitude; halving each first
// keeps the sum of three inside int32 (3 * 2^29 < 2^31).
#ifdef __AVR__
// One element in assembly: load m (Z+), then either the signed 16x16-bit
// product (MUL/MULS/MULSU, sign extension by SBC of MULSU's carry, as in
// fxMulSS) halved by ASR/ROR, or a * 2^14 from byte moves; added into the
// accumulator s. r20:r21 = a, r22:r23 = m (MULSU takes r16..r23 only),
// t = the term, z = 0 (r1 is busy with MUL results).
#define GC_TERM(A, BIT)                                                         \
    "ld   r22, Z+\n\t"                                                        \
    "ld   r23, Z+\n\t"                                                        \
    "movw r20, %A[" A "]\n\t"                                                 \
    "sbrc %A[ones], " BIT "\n\t"                                              \
    "rjmp 2f\n\t"                                                             \
    "mul  r20, r22\n\t"                                                       \
    "movw %A[t], r0\n\t"                                                      \
    "muls r21, r23\n\t"                                                       \
    "movw %C[t], r0\n\t"                                                      \
    "mulsu r21, r22\n\t"                                                      \
    "sbc  %D[t], %[z]\n\t"                                                    \
    "add  %B[t], r0\n\t"                                                      \
    "adc  %C[t], r1\n\t"                                                      \
    "adc  %D[t], %[z]\n\t"                                                    \
    "mulsu r23, r20\n\t"                                                      \
    "sbc  %D[t], %[z]\n\t"                                                    \
    "add  %B[t], r0\n\t"                                                      \
    "adc  %C[t], r1\n\t"                                                      \
    "adc  %D[t], %[z]\n\t"                                                    \
    "asr  %D[t]\n\t"                                                          \
    "ror  %C[t]\n\t"                                                          \
    "ror  %B[t]\n\t"                                                          \
    "ror  %A[t]\n\t"                                                          \
    "rjmp 3f\n"                                                               \
    "2:\n\t"                                                                  \
    "movw %C[t], r20\n\t"                                                     \
    "clr  %B[t]\n\t"                                                          \
    "clr  %A[t]\n\t"                                                          \
    "asr  %D[t]\n\t"                                                          \
    "ror  %C[t]\n\t"                                                          \
    "ror  %B[t]\n\t"                                                          \
    "asr  %D[t]\n\t"                                                          \
    "ror  %C[t]\n\t"                                                          \
    "ror  %B[t]\n"                                                            \
    "3:\n\t"                                                                  \
    "add  %A[s], %A[t]\n\t"                                                   \
    "adc  %B[s], %B[t]\n\t"                                                   \
    "adc  %C[s], %C[t]\n\t"                                                   \
    "adc  %D[s], %D[t]\n\t"
#endif

void gcApply(const GcMatrix &mat, int16_t ax, int16_t ay, int16_t az, GcVector &sum)
{
    // Rows (28), (29), (30) into sum.x, sum.y, sum.z.
#ifdef __AVR__
    int32_t s, t;
    uint16_t ones = mat.ones;
    uint8_t z, n;
    const q15_t *m = &mat.m[0][0];
    int32_t *out = &sum.x;   // x, y, z: three consecutive int32, stored by ST X+
    __asm__ volatile(
        "clr  %[z]\n\t"
        "ldi  %[n], 3\n"
        "1:\n\t"
        "clr  %A[s]\n\t"
        "clr  %B[s]\n\t"
        "movw %C[s], %A[s]\n\t"
        GC_TERM("a0", "0")
        GC_TERM("a1", "1")
        GC_TERM("a2", "2")
        "clr  r1\n\t"
        // floor((s + 2^13) / 2^14): add 2^13, shift the top three bytes
        // left by 2 into a sign byte (t), keep bytes 2..4 (|result| < 2^17)
        // and extend their sign.
        "subi %B[s], 0xE0\n\t"
        "sbci %C[s], 0xFF\n\t"
        "sbci %D[s], 0xFF\n\t"
        "clr  %A[t]\n\t"
        "sbrc %D[s], 7\n\t"
        "com  %A[t]\n\t"
        "lsl  %B[s]\n\t"
        "rol  %C[s]\n\t"
        "rol  %D[s]\n\t"
        "rol  %A[t]\n\t"
        "lsl  %B[s]\n\t"
        "rol  %C[s]\n\t"
        "rol  %D[s]\n\t"
        "rol  %A[t]\n\t"
        "clr  %B[t]\n\t"          // sign extension of bits 16..23
        "sbrc %A[t], 7\n\t"
        "com  %B[t]\n\t"
        "st   X+, %C[s]\n\t"
        "st   X+, %D[s]\n\t"
        "st   X+, %A[t]\n\t"
        "st   X+, %B[t]\n\t"
        // Next row: its +1.0 bits down to bits 0..2.
        "lsr  %B[ones]\n\t"
        "ror  %A[ones]\n\t"
        "lsr  %B[ones]\n\t"
        "ror  %A[ones]\n\t"
        "lsr  %B[ones]\n\t"
        "ror  %A[ones]\n\t"
        "dec  %[n]\n\t"
        "breq 4f\n\t"
        "rjmp 1b\n"
        "4:\n\t"
        : [s] "=&d"(s), [t] "=&r"(t), [z] "=&r"(z), [n] "=&d"(n), [ones] "+r"(ones), "+z"(m),
          "+x"(out)
        : [a0] "r"(ax), [a1] "r"(ay), [a2] "r"(az)
        : "r20", "r21", "r22", "r23", "memory");
#else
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
#endif
}

uint8_t gcLinear(const GcVector &sum, int16_t lsbPerG, GcVector &linear)
{
    linear = sum;
    if (lsbPerG <= 0) return GC_BAD_SCALE;
    linear.z = sum.z - lsbPerG;
    return 0;
}

// a * (+-m) for an int16 a and a Q15 magnitude m in [0, 32768] with its
// sign: exact, |result| <= 2^30.
static int32_t mulSigned(int16_t a, uint16_t m, bool negative)
{
    const int32_t p = fxMulSU(a, m);
    return negative ? -p : p;
}

// floor((v + 2^14) / 2^15) of a value given modulo 2^32 whose true value
// lies in [-2^31, 2^31): the high word times 2 plus bit 15 (byte moves;
// uint32 -> int16 and int32 conversions modulo 2^16 / 2^32, GCC).
static int32_t roundQ15(uint32_t v)
{
    v += 0x4000UL;
    return (int32_t)(int16_t)(uint16_t)(v >> 16) * 2 + (uint8_t)((uint8_t)(v >> 8) >> 7);
}

// Exact mode without forming the matrix: level = Ry(pitch) Rx(roll) f, with
// E as in computeExact, factored through w = sa fy + ca fz:
//   level.x = cb fx - sb w,  level.y = ca fy - sa fz,  level.z = sb fx + cb w
// Eight 16x16-bit products instead of the matrix's four plus gcApply's nine.
// w is rounded once to counts (w17, |w17| <= 46341, 17 bits: 2 h + l with
// h = w17 >> 1 in int16), so sb w17 = 2 sb h + l sb stays a 16x16 product;
// that rounding adds at most 0.5 count. The sums are formed modulo 2^32:
// each true value is within 2^31 (|level| <= |f| < 2^16 counts).
static void levelExact(GcVector &out, int16_t fx, int16_t fy, int16_t fz, bangle_t alpha,
                       bangle_t beta)
{
    uint16_t sa, ca, sb, cb;
    const uint8_t ga = fxSinCosMag(alpha, sa, ca);
    const uint8_t gb = fxSinCosMag(beta, sb, cb);
    const bool nsa = sinNeg(ga), nca = cosNeg(ga), nsb = sinNeg(gb), ncb = cosNeg(gb);
    // Rx: y = ca fy - sa fz, w = sa fy + ca fz.
    out.y = roundQ15((uint32_t)mulSigned(fy, ca, nca) - (uint32_t)mulSigned(fz, sa, nsa));
    const int32_t w17 = roundQ15((uint32_t)mulSigned(fy, sa, nsa) + (uint32_t)mulSigned(fz, ca, nca));
    const int16_t h = (int16_t)(w17 >> 1);            // arithmetic shift (GCC): floor
    const bool l = (w17 & 1) != 0;
    // sb w17 and cb w17 as 2 (s h) + l s.
    const uint32_t sbw = (uint32_t)mulSigned(h, sb, nsb) * 2u + (l ? (uint32_t)(nsb ? -(int32_t)sb : (int32_t)sb) : 0u);
    const uint32_t cbw = (uint32_t)mulSigned(h, cb, ncb) * 2u + (l ? (uint32_t)(ncb ? -(int32_t)cb : (int32_t)cb) : 0u);
    // Ry: x = cb fx - sb w, z = sb fx + cb w.
    out.x = roundQ15((uint32_t)mulSigned(fx, cb, ncb) - sbw);
    out.z = roundQ15((uint32_t)mulSigned(fx, sb, nsb) + cbw);
}

uint8_t gcCompensate(GcResult &out, GcMode mode, int16_t ax, int16_t ay, int16_t az,
                     bangle_t alpha, bangle_t beta, bangle_t mu, int16_t lsbPerG)
{
    uint8_t flags;
    if (mode == GcMode::Exact) {
        levelExact(out.sum, ax, ay, az, alpha, beta);
        flags = 0;
    } else {
        GcMatrix mat;
        flags = computePaper(mat, alpha, beta, mu);
        gcApply(mat, ax, ay, az, out.sum);
    }
    flags |= gcLinear(out.sum, lsbPerG, out.linear);
    out.flags = flags;
    return flags;
}

// round(g * m / 2^15) with the sign applied afterwards, for g in [1, 32767]
// and a Q15 magnitude m in [0, 32768] (halves away from zero).
static int32_t scaleMag(int16_t g, uint16_t m, bool negative)
{
    const int32_t v = (int32_t)roundQ30(fxMulUU((uint16_t)g, m));
    return negative ? -v : v;
}

uint8_t gcLinearBody(int16_t ax, int16_t ay, int16_t az, bangle_t alpha, bangle_t beta,
                     int16_t lsbPerG, GcVector &out)
{
    out.x = ax;
    out.y = ay;
    out.z = az;
    if (lsbPerG <= 0) return GC_BAD_SCALE;
    // f - g (sb, sa cb, ca cb), the products of magnitudes rounded to Q15,
    // then scaled by g.
    Tilt t;
    tilt(t, alpha, beta);
    out.x -= scaleMag(lsbPerG, t.g[0], t.gneg & 1);
    out.y -= scaleMag(lsbPerG, t.g[1], t.gneg & 2);
    out.z -= scaleMag(lsbPerG, t.g[2], t.gneg & 4);
    return 0;
}

int16_t gcSat16(int32_t v, uint8_t &flags)
{
    if (v > INT16_MAX) { flags |= GC_SATURATED; return INT16_MAX; }
    if (v < INT16_MIN) { flags |= GC_SATURATED; return INT16_MIN; }
    return (int16_t)v;
}
