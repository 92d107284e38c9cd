// Binary-angle conversions and atan2 (declared in fixed_point.h). Kept out
// of fixed_point.cpp: the compensation uses neither, and the angle
// estimator, which does, links this object on its own.
#include "fixed_point.h"
#include "fixed_mul.h"

#ifdef __AVR__
#include <avr/pgmspace.h>
#define FX_RD16(p) pgm_read_word(p)
#else
#define PROGMEM
#define FX_RD16(p) (*(p))
#endif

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
    // round(a * 36000 / 65536), halves toward +infinity: the high word of
    // a * 36000 + 2^15 (one 16x16-bit product; 36000 needs the unsigned
    // factor). |a * 36000| <= 1.18e9 fits an int32; arithmetic shift (GCC):
    // floor.
    return (int16_t)((fxMulSU(a, 36000u) + 32768L) >> 16);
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
    // num < den < 2^16: the remainder stays below den, so it fits 16 bits
    // plus the bit shifted out (carry), and the loop runs on 16-bit values.
    uint16_t r;
    if (num >= den) {
        r = 32768u;
    } else {
        const uint16_t d = (uint16_t)den;
        uint16_t rem = (uint16_t)num;
        r = 0;
        for (uint8_t b = 0; b < 15; ++b) {
            const bool carry = (rem & 0x8000u) != 0;
            rem = (uint16_t)(rem << 1);
            r = (uint16_t)(r << 1);
            if (carry || rem >= d) {
                rem = (uint16_t)(rem - d);   // modulo 2^16: the true value is < d
                r |= 1;
            }
        }
    }

    // atan(r) from the table: 64 intervals of 512 in Q15, 9-bit fraction.
    // (d fr + 256) >> 9 = (d (fr << 7) + 2^15) >> 16: one 16x16-bit product
    // and byte moves instead of a 9-bit shift loop (fr << 7 < 2^16).
    const uint8_t j = (uint8_t)((uint8_t)(r >> 8) >> 1);
    const uint16_t fr7 = (uint16_t)((r & 511u) << 7);
    uint16_t t = FX_RD16(&kAtanTable[j]);
    if (j < 64) {
        const uint16_t t1 = FX_RD16(&kAtanTable[j + 1]);
        t = (uint16_t)(t + (uint16_t)((fxMulUU((uint16_t)(t1 - t), fr7) + 0x8000UL) >> 16));
    }
    uint16_t th = (uint16_t)((t + 2u) >> 2);       // quarter units -> units, [0, 8192]

    // Back to the full circle; uint16 arithmetic wraps modulo one turn.
    if (swapped) th = (uint16_t)(16384u - th);
    if (x < 0) th = (uint16_t)(32768u - th);
    if (y < 0) th = (uint16_t)(0u - th);
    // uint16 -> int16 conversion: modulo 2^16 in GCC (both targets).
    return (bangle_t)th;
}
