// Fixed-point sin/cos and 1/sqrt for MPU6050Gravity (see fixed_point.h for
// ranges, error bounds and edge behaviour). The per-sample primitives of the
// compensation and the angle estimator: table lookups with one interpolation
// product each, products through fixed_mul.h (inline MUL on the AVR).
// atan2 and the angle conversions are in fixed_angle.cpp, the saturating
// arithmetic in fixed_sat.cpp: the compensation links neither.
#include "fixed_point.h"
#include "fixed_mul.h"

#ifdef __AVR__
#include <avr/pgmspace.h>
// Two consecutive uint16 entries in one 4-byte LPM Z+ run (little-endian:
// entry k in the low half, k + 1 in the high half).
#define FX_RD_PAIR(p) pgm_read_dword(p)
#else
// Host build: the tables are ordinary const arrays.
#define PROGMEM
#define FX_RD_PAIR(p) ((uint32_t)(p)[0] | ((uint32_t)(p)[1] << 16))
#endif

// sin(k h) (1 + h^2/16) in Q15, h = (pi/2) / 128, k = 0..128, rounded to
// nearest. Linear interpolation between entries falls short of sin by up to
// h^2/8 sin(x) (0.62 LSB); raising every entry by half of that (the factor
// 1 + h^2/16) centres the error: +-0.31 LSB, plus 0.5 LSB of rounding.
// Entry 0 stays 0 and entry 128 stays exactly 1.0 (32768 fits a uint16), so
// sin and cos are exact at multiples of 90 deg. Entry 129 repeats entry 127
// (sin is even about 90 deg): the lookup at exactly 90 deg reads the pair
// (128, 129) and weights entry 129 by zero, so no angle needs a special case.
#ifdef __AVR__
// Assembler name for fxSinCosMag below (used: referenced from asm only).
#define FX_SIN_TABLE_NAME __asm__("fx_sin_table") __attribute__((used))
#else
#define FX_SIN_TABLE_NAME
#endif
static const uint16_t kSinTable[130] FX_SIN_TABLE_NAME PROGMEM = {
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
    32611, 32647, 32680, 32707, 32729, 32746, 32758, 32766, 32768, 32766,
};

// 32768 / sqrt(j / 32) - 32768 for j = 8..32 (1/sqrt on [1/4, 1] in steps of
// 1/32, offset by 1.0). Entry j = 8 would be 32768 (2.0 in all): it holds
// 32767 so that the start value stays below 2.0 in a uint16; Newton's step
// removes that 3e-5. Linear interpolation error at most 3 h^2 = 2.9e-3
// (relative 1.5e-3, at 1/4); one Newton step (rsqrtNormalised) takes it to
// 1.5 * (1.5e-3)^2 = 3.4e-6. Shared with the column normalisation of
// compensation.cpp (declared in fixed_mul.h).
const uint16_t fx_rsqrt_table[25] PROGMEM = {
    32767, 29020, 25849, 23121, 20742, 18643, 16773, 15093, 13573, 12189, 10923, 9757,
    8681, 7682, 6752, 5883, 5069, 4305, 3585, 2905, 2262, 1653, 1075, 524,
    0,
};

// ---- sin / cos --------------------------------------------------------------------

// sin(x * 90deg / 16384) in Q15 for x in [0, 16384]: entry i = x >> 7 and a
// 7-bit fraction f, s0 + round((s1 - s0) f / 128). The fraction is passed as
// 2f in 1/256 so that the product's high byte is the result (fxMulHi8 rounds
// the low byte half up: (d 2f + 128) >> 8 = (d f + 64) >> 7 exactly).
// Index and fraction from byte moves (a constant 7-bit shift is a bit loop on
// the AVR under -Os).
static inline __attribute__((always_inline)) uint16_t quarterSin(uint16_t x)
{
#ifdef __AVR__
    // The same formula in 24 instructions: i = x >> 7 and 2f = (x << 1) & 255
    // from one LSL/ROL pair, the entry pair by LPM Z+, the product by MUL.
    // r1 is the zero register on entry (ABI) and is cleared again at the end.
    uint16_t r, t0, t1;
    const uint16_t *p = kSinTable;
    __asm__("lsl  %A[x]\n\t"                 // 2f; C = bit 7 of the low byte
            "rol  %B[x]\n\t"                 // i = (high byte << 1) | bit 7
            "add  %A[p], %B[x]\n\t"          // p += 2 i bytes
            "adc  %B[p], __zero_reg__\n\t"
            "add  %A[p], %B[x]\n\t"
            "adc  %B[p], __zero_reg__\n\t"
            "lpm  %A[t0], Z+\n\t"            // s0
            "lpm  %B[t0], Z+\n\t"
            "lpm  %A[t1], Z+\n\t"            // s1
            "lpm  %B[t1], Z\n\t"
            "sub  %A[t1], %A[t0]\n\t"        // d = s1 - s0
            "sbc  %B[t1], %B[t0]\n\t"
            "mul  %A[t1], %A[x]\n\t"         // (d 2f + 128) >> 8
            "lsl  r0\n\t"
            "mov  %A[r], r1\n\t"
            "clr  %B[r]\n\t"
            "adc  %A[r], %B[r]\n\t"
            "adc  %B[r], %B[r]\n\t"
            "mul  %B[t1], %A[x]\n\t"
            "add  %A[r], r0\n\t"
            "adc  %B[r], r1\n\t"
            "clr  r1\n\t"
            "add  %A[r], %A[t0]\n\t"         // + s0
            "adc  %B[r], %B[t0]\n\t"
            : [r] "=&r"(r), [t0] "=&r"(t0), [t1] "=&r"(t1), [x] "+r"(x), [p] "+z"(p));
    return r;
#else
    const uint8_t lo = (uint8_t)x;
    const uint8_t i = (uint8_t)((uint8_t)((uint8_t)(x >> 8) << 1) | (uint8_t)(lo >> 7));
    const uint8_t f2 = (uint8_t)(lo << 1);
    const uint32_t pair = FX_RD_PAIR(&kSinTable[i]);
    const uint16_t s0 = (uint16_t)pair;
    const uint16_t s1 = (uint16_t)(pair >> 16);
    // s1 - s0 in 0..402 except at x = 16384 (entry 129 < entry 128), where
    // f2 = 0 makes the wrapped difference irrelevant.
    return (uint16_t)(s0 + fxMulHi8((uint16_t)(s1 - s0), f2));
#endif
}

// |sin a| in Q15 from the angle's low 15 bits: quadrants 1 and 3 mirror the
// position in the quadrant (sin(90deg + x) = sin(90deg - x)).
static uint16_t sinMagnitude(uint16_t u)
{
    uint16_t x = u & 0x3FFFu;
    if (u & 0x4000u) x = (uint16_t)(16384u - x);
    return quarterSin(x);
}

#ifdef __AVR__
// fxSinCosMag in assembly: the C form needed eight register saves around
// two inlined quarterSin sequences (153 cycles); this one keeps everything
// in call-clobbered registers but three (about 95 cycles).
// ABI (avr-gcc): a in r25:r24, &sinMag in r23:r22, &cosMag in r21:r20,
// result in r24; r18..r27, r30, r31 are free to clobber, r16, r28, r29 are
// saved; r1 is zero on entry and on return.
// FX_QSIN: quarterSin of XH:XL (destroyed) with T0, T1 as scratch; the
// result is T1L (high byte) : XH (low byte). Same steps as quarterSin.
#define FX_QSIN(XL, XH, T0L, T0H, T1L, T1H)                                     \
    "lsl  " XL "\n\t"                                                         \
    "rol  " XH "\n\t"                                                         \
    "ldi  r30, lo8(fx_sin_table)\n\t"                                         \
    "ldi  r31, hi8(fx_sin_table)\n\t"                                         \
    "add  r30, " XH "\n\t"                                                    \
    "adc  r31, r1\n\t"                                                        \
    "add  r30, " XH "\n\t"                                                    \
    "adc  r31, r1\n\t"                                                        \
    "lpm  " T0L ", Z+\n\t"                                                    \
    "lpm  " T0H ", Z+\n\t"                                                    \
    "lpm  " T1L ", Z+\n\t"                                                    \
    "lpm  " T1H ", Z\n\t"                                                     \
    "sub  " T1L ", " T0L "\n\t"                                               \
    "sbc  " T1H ", " T0H "\n\t"                                               \
    "mul  " T1L ", " XL "\n\t"                                                \
    "lsl  r0\n\t"                                                             \
    "mov  " XH ", r1\n\t"                                                     \
    "clr  " T1L "\n\t"                                                        \
    "adc  " XH ", " T1L "\n\t"                                                \
    "adc  " T1L ", " T1L "\n\t"                                               \
    "mul  " T1H ", " XL "\n\t"                                                \
    "add  " XH ", r0\n\t"                                                     \
    "adc  " T1L ", r1\n\t"                                                    \
    "clr  r1\n\t"                                                             \
    "add  " XH ", " T0L "\n\t"                                                \
    "adc  " T1L ", " T0H "\n\t"

__asm__(".section .text._Z11fxSinCosMagiRjS_,\"ax\",@progbits\n\t"
        ".global _Z11fxSinCosMagiRjS_\n\t"
        ".type _Z11fxSinCosMagiRjS_, @function\n"
        "_Z11fxSinCosMagiRjS_:\n\t"
        "push r16\n\t"
        "push r28\n\t"
        "push r29\n\t"
        "mov  r19, r25\n\t"        // quadrant q in bits 7..6
        "andi r25, 0x3F\n\t"       // x, the position in the quadrant
        "movw r26, r22\n\t"        // X: where sin x goes
        "sbrs r19, 6\n\t"          // odd quadrant: swap the destinations
        "rjmp 1f\n\t"
        "movw r26, r20\n\t"
        "movw r20, r22\n"
        "1:\n\t"
        "ldi  r22, 0\n\t"          // 16384 - x for cos x = sin(90deg - x)
        "ldi  r23, 0x40\n\t"
        "sub  r22, r24\n\t"
        "sbc  r23, r25\n\t"
        FX_QSIN("r24", "r25", "r18", "r28", "r29", "r16")
        "st   X+, r25\n\t"
        "st   X, r29\n\t"
        FX_QSIN("r22", "r23", "r18", "r24", "r25", "r26")
        "movw r30, r20\n\t"
        "st   Z+, r23\n\t"
        "st   Z, r25\n\t"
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
        "pop  r29\n\t"
        "pop  r28\n\t"
        "pop  r16\n\t"
        "ret\n\t"
        ".size _Z11fxSinCosMagiRjS_, .-_Z11fxSinCosMagiRjS_\n\t"
        ".text\n");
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
    *toS = quarterSin(x);                        // sin x
    *toC = quarterSin((uint16_t)(16384u - x));   // cos x = sin(90deg - x)
    // Sign bits per quadrant: none, cos, both, sin. sin is negative in
    // quadrants 2, 3 (bit 1 of q); cos in 1, 2 (bit 1 of q + 1).
    uint8_t neg = (quadrant & 2) ? FX_SIN_NEGATIVE : 0;
    if ((uint8_t)(quadrant + 1) & 2) neg |= FX_COS_NEGATIVE;
    return neg;
}
#endif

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
    const uint32_t pair = FX_RD_PAIR(&fx_rsqrt_table[i - 8]);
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
