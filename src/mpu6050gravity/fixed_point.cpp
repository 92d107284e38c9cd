// Fixed-point arithmetic for MPU6050Gravity (see fixed_point.h for ranges,
// error bounds and edge behaviour of every function).
#include "fixed_point.h"

#ifdef __AVR__
#include <avr/pgmspace.h>
#define FX_RD16(p) pgm_read_word(p)
#else
// Host build: the tables are ordinary const arrays.
#define PROGMEM
#define FX_RD16(p) (*(p))
#endif

// sin(k h) (1 + h^2/16) in Q15, h = (pi/2) / 128, k = 0..128, rounded to
// nearest. Linear interpolation between entries falls short of sin by up to
// h^2/8 sin(x) (0.62 LSB); raising every entry by half of that (the factor
// 1 + h^2/16) centres the error: +-0.31 LSB, plus 0.5 LSB of rounding.
// Entry 0 stays 0 and entry 128 stays exactly 1.0 (32768 fits a uint16), so
// sin and cos are exact at multiples of 90 deg. 129 entries: the last
// interval needs no special case.
static const uint16_t kSinTable[129] PROGMEM = {
    0, 402, 804, 1206, 1608, 2009, 2411, 2811, 3212, 3612, 4011, 4410,
    4808, 5206, 5602, 5998, 6393, 6787, 7180, 7571, 7962, 8352, 8740, 9127,
    9512, 9896, 10279, 10660, 11039, 11417, 11793, 12167, 12540, 12910, 13279, 13646,
    14010, 14373, 14733, 15091, 15447, 15800, 16151, 16500, 16846, 17190, 17531, 17869,
    18205, 18538, 18868, 19196, 19520, 19842, 20160, 20476, 20788, 21097, 21403, 21706,
    22006, 22302, 22595, 22885, 23171, 23453, 23732, 24008, 24280, 24548, 24812, 25073,
    25330, 25583, 25833, 26078, 26320, 26557, 26791, 27020, 27246, 27467, 27684, 27897,
    28106, 28311, 28511, 28707, 28899, 29086, 29269, 29448, 29622, 29792, 29957, 30118,
    30274, 30426, 30573, 30715, 30853, 30986, 31114, 31238, 31357, 31472, 31581, 31686,
    31786, 31882, 31972, 32058, 32139, 32215, 32286, 32352, 32414, 32470, 32522, 32569,
    32611, 32647, 32680, 32707, 32729, 32746, 32758, 32766, 32768,
};

// 32768 / sqrt(j / 32) - 32768 for j = 8..32 (1/sqrt on [1/4, 1] in steps of
// 1/32, offset by 1.0 so that the value 2.0 at j = 8 fits a uint16).
// Linear interpolation error at most 3 h^2 = 2.9e-3 (relative 1.5e-3, at
// 1/4); one Newton step (fxRsqrt) takes it to 1.5 * (1.5e-3)^2 = 3.3e-6.
static const uint16_t kRsqrtTable[25] PROGMEM = {
    32768, 29020, 25849, 23121, 20742, 18643, 16773, 15093, 13573, 12189, 10923, 9757,
    8681, 7682, 6752, 5883, 5069, 4305, 3585, 2905, 2262, 1653, 1075, 524,
    0,
};

// atan(j / 64) in quarter units of binary angle (4 * 65536 / (2 pi) per
// radian), j = 0..64; entry 64 is 45 deg = 4 * 8192. Interpolation error
// h^2/8 * max|atan''| = (1/64)^2 / 8 * 0.65 = 2.0e-5 rad = 0.21 unit.
static const uint16_t kAtanTable[65] PROGMEM = {
    0, 652, 1303, 1954, 2604, 3253, 3900, 4545, 5188, 5829, 6467, 7101,
    7733, 8361, 8985, 9605, 10221, 10832, 11439, 12040, 12637, 13228, 13814, 14394,
    14968, 15537, 16100, 16656, 17206, 17750, 18288, 18819, 19344, 19862, 20374, 20879,
    21378, 21870, 22355, 22834, 23306, 23771, 24230, 24682, 25128, 25568, 26001, 26427,
    26848, 27262, 27670, 28072, 28467, 28857, 29241, 29619, 29991, 30357, 30718, 31073,
    31423, 31767, 32106, 32439, 32768,
};

// ---- binary angles ---------------------------------------------------------------

bangle_t fxAngleFromCentideg(int32_t cdeg)
{
    // Reduce to [-18000, 18000) first so that cdeg * 2048 fits an int32
    // (|18000 * 2048| = 3.7e7). C++11 '%' truncates toward zero.
    if (cdeg >= 18000 || cdeg < -18000) {
        cdeg %= 36000;
        if (cdeg >= 18000) cdeg -= 36000;
        if (cdeg < -18000) cdeg += 36000;
    }
    const int32_t n = cdeg * 2048;   // 65536 / 36000 = 2048 / 1125
    // Round to nearest: 1125 is odd and n even, so n / 1125 is never k + 1/2.
    const int32_t q = (n >= 0 ? n + 562 : n - 562) / 1125;
    return (bangle_t)q;              // q in [-32768, 32766]
}

int16_t fxAngleToCentideg(bangle_t a)
{
    // a * 36000 / 65536 = a * 1125 / 2048; |a * 1125| < 3.7e7 fits an int32.
    // Arithmetic right shift (GCC, both targets): floor, so +1024 rounds
    // halves toward +infinity.
    return (int16_t)(((int32_t)a * 1125 + 1024) >> 11);
}

// ---- sin / cos --------------------------------------------------------------------

// v >> 7 for v < 2^16 from byte moves (a constant 7-bit shift is a bit loop
// on the AVR under -Os).
static inline uint16_t shr7(uint16_t v)
{
    return (uint16_t)((uint16_t)((v >> 8) << 1) | (uint8_t)((uint8_t)v >> 7));
}

uint8_t fxSinCosMag(bangle_t a, uint16_t &sinMag, uint16_t &cosMag)
{
    const uint16_t u = (uint16_t)a;
    const uint8_t hi = (uint8_t)(u >> 8);
    const uint8_t quadrant = (uint8_t)(hi >> 6);
    // Position in the quadrant (14 bits): interval i = x >> 7 in 0..127 and a
    // 7-bit fraction f.
    const uint8_t i = (uint8_t)((uint8_t)((hi & 0x3F) << 1) | (uint8_t)((uint8_t)u >> 7));
    const uint8_t f = (uint8_t)(u & 127);

    // sin(x) from entry i upward. Steps are at most 402, so step * f + 64
    // <= 51118 fits 16 bits.
    const uint16_t s0 = FX_RD16(&kSinTable[i]);
    const uint16_t s1 = FX_RD16(&kSinTable[i + 1]);
    const uint16_t sv = (uint16_t)(s0 + shr7((uint16_t)((uint16_t)(s1 - s0) * f + 64u)));
    // cos(x) = sin(90deg - x): the same interval read from its other end.
    const uint16_t c0 = FX_RD16(&kSinTable[128 - i]);
    const uint16_t c1 = FX_RD16(&kSinTable[127 - i]);
    const uint16_t cv = (uint16_t)(c0 - shr7((uint16_t)((uint16_t)(c0 - c1) * f + 64u)));

    // Quadrants: sin(q*90 + x), cos(q*90 + x) from sin x, cos x.
    //   q=0: ( s,  c)   q=1: ( c, -s)   q=2: (-s, -c)   q=3: (-c,  s)
    if (quadrant & 1) {
        sinMag = cv;
        cosMag = sv;
    } else {
        sinMag = sv;
        cosMag = cv;
    }
    // Sign bits (FX_SIN_NEGATIVE | FX_COS_NEGATIVE) of each quadrant, 2 bits
    // per quadrant: none, cos, both, sin.
    static const uint8_t kSigns[4] = {0, FX_COS_NEGATIVE, FX_SIN_NEGATIVE | FX_COS_NEGATIVE,
                                      FX_SIN_NEGATIVE};
    return kSigns[quadrant];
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
    q15l_t s, c;
    fxSinCosQ15(a, s, c);
    return s;
}

q15l_t fxCosQ15(bangle_t a)
{
    q15l_t s, c;
    fxSinCosQ15(a, s, c);
    return c;
}

// Q15 -> Q14, rounding halves up (arithmetic shift: floor).
static inline q14_t q15ToQ14(q15l_t v)
{
    return (q14_t)((v + 1) >> 1);
}

q14_t fxSinQ14(bangle_t a)
{
    return q15ToQ14(fxSinQ15(a));
}

q14_t fxCosQ14(bangle_t a)
{
    return q15ToQ14(fxCosQ15(a));
}

// ---- 1/sqrt -----------------------------------------------------------------------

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
        k = -1;
    }
    while (x <= (FX_UQ30_ONE >> 2)) {
        x <<= 2;
        ++k;
    }

    // Table: v = x - 1 in [2^28, 2^30 - 1]; interval i = v / 2^25 in 8..31
    // and the top 8 bits of the fraction (bits 17..24): the interpolated
    // start only needs about 1e-3, Newton does the rest. Byte moves only.
    const uint16_t w = (uint16_t)((x - 1) >> 16);
    const uint8_t i = (uint8_t)((uint8_t)(w >> 8) >> 1);
    const uint8_t frac = (uint8_t)(w >> 1);
    const uint16_t t0 = FX_RD16(&kRsqrtTable[i - 8]);
    const uint16_t t1 = FX_RD16(&kRsqrtTable[i - 7]);
    // The table falls with x: y0 = 1 + t0 - (t0 - t1) * frac. Steps <= 3748.
    // Just above x = 1/4 this reaches 2.0 (65536): keep y0 below 2.
    uint32_t y0w = 32768UL + t0 - (uint16_t)(((uint32_t)(uint16_t)(t0 - t1) * frac) >> 8);
    if (y0w > 65535UL) y0w = 65535UL;
    const uint16_t y0 = (uint16_t)y0w;

    // One Newton step for 1/sqrt: y1 = y0 + y0 * (1 - x y0^2) / 2.
    // x * y0^2 in Q30 from 16x16 multiplies only: x = xh * 2^15 + xl.
    const uint16_t xh = (uint16_t)fxShr15(x);           // <= 32768
    const uint16_t xl = (uint16_t)(x & 0x7FFF);
    const uint32_t xy = (uint32_t)xh * y0 + fxShr15((uint32_t)xl * y0);   // Q30, ~sqrt(x)
    const uint16_t xyh = (uint16_t)fxShr15(xy);         // <= 32818 (y0 within 1.5e-3)
    const uint16_t xyl = (uint16_t)(xy & 0x7FFF);
    const uint32_t p = (uint32_t)xyh * y0 + fxShr15((uint32_t)xyl * y0);  // Q30, ~1.0
    // e = (1 - x y0^2) in Q30; |e| < 2^22 because y0 is within 1.5e-3.
    const int32_t e = (int32_t)(FX_UQ30_ONE - p);
    // e / 2^7 (|e / 2^7| < 2^15 fits int16): the low 16 bits of
    // (e * 2) / 2^8 in two's complement (unsigned shifts, modulo conversion).
    const int16_t e7 = (int16_t)(uint16_t)(((uint32_t)e << 1) >> 8);
    // y0 * e / 2^31 = y0 * e7 / 2^24; arithmetic shift (GCC): floor, +2^23
    // rounds.
    const int32_t corr = ((int32_t)y0 * e7 + ((int32_t)1 << 23)) >> 24;
    int32_t y = (int32_t)y0 + corr;
    if (y > 65535) y = 65535;
    if (y < 32768) y = 32768;
    shift = k;
    return (uint16_t)y;
}

// ---- atan2 ------------------------------------------------------------------------

bangle_t fxAtan2(int32_t y, int32_t x)
{
    // Magnitudes as uint32 (0u - x is defined for INT32_MIN too).
    uint32_t ax = x < 0 ? 0u - (uint32_t)x : (uint32_t)x;
    uint32_t ay = y < 0 ? 0u - (uint32_t)y : (uint32_t)y;
    if (ax == 0 && ay == 0) return 0;

    // First octant: ratio num / den in [0, 1].
    const bool swapped = ay > ax;
    uint32_t num = swapped ? ax : ay;
    uint32_t den = swapped ? ay : ax;
    // Bring den below 2^16 (whole bytes first: cheaper on the AVR).
    while (den > 0xFFFFFFUL) { den >>= 8; num >>= 8; }
    while (den > 0xFFFFUL) { den >>= 1; num >>= 1; }

    // r = num / den in Q15 by shift-and-subtract (no divider on the AVR).
    uint16_t r;
    if (num >= den) {
        r = 32768u;
    } else {
        const uint16_t d = (uint16_t)den;
        uint32_t rem = num;
        r = 0;
        for (uint8_t b = 0; b < 15; ++b) {
            rem <<= 1;
            r = (uint16_t)(r << 1);
            if (rem >= d) { rem -= d; r |= 1; }
        }
    }

    // atan(r) from the table: 64 intervals of 512 in Q15, 9-bit fraction.
    const uint8_t j = (uint8_t)(r >> 9);
    const uint16_t fr = r & 511;
    uint16_t t = FX_RD16(&kAtanTable[j]);
    if (j < 64) {
        const uint16_t t1 = FX_RD16(&kAtanTable[j + 1]);
        t = (uint16_t)(t + (uint16_t)(((uint32_t)(uint16_t)(t1 - t) * fr + 256u) >> 9));
    }
    uint16_t th = (uint16_t)((t + 2u) >> 2);       // quarter units -> units, [0, 8192]

    // Back to the full circle; uint16 arithmetic wraps modulo one turn.
    if (swapped) th = (uint16_t)(16384u - th);
    if (x < 0) th = (uint16_t)(32768u - th);
    if (y < 0) th = (uint16_t)(0u - th);
    // uint16 -> int16 conversion: modulo 2^16 in GCC (both targets).
    return (bangle_t)th;
}

// ---- saturating arithmetic --------------------------------------------------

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
