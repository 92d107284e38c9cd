// Internal to the library: 16x16 -> 32-bit and 16x8-bit products in inline
// assembly for the ATmega328P, with plain C twins for the host; the flash
// tables of fixed_point.cpp and fixed_scalar.cpp (C names, read from
// assembly too) and the quarter-wave sin lookup fxQuarterSin shared by
// fixed_point.cpp and fixed_scalar.cpp. Not part of the public API (MPU6050Gravity.h does not
// include it); other library code may use it.
//
// Why: avr-gcc 5.4 at -Os often widens a product of 16-bit halves to a
// 32x32-bit __mulsi3 call (about 60 cycles) and its libgcc 16x16 helpers cost
// a call, register moves and a return around 8 multiply cycles. The AVR MUL,
// MULS and MULSU instructions (ATmega328P datasheet, section 31 "Instruction
// Set Summary": 2 cycles each, 8x8 -> 16 bits in r1:r0) give the exact
// product in about 15 cycles inline. Both versions compute the same exact
// integer (the identity firmware test/firmware/gc_vectors.cpp compares the
// AVR and host results bit for bit).
//
// ABI (avr-gcc): r0 is scratch, r1 must read 0 outside an asm statement:
// every block that uses MUL clears r1 before it ends. Flags are clobbered.
#ifndef MPU6050GRAVITY_FIXED_MUL_H
#define MPU6050GRAVITY_FIXED_MUL_H

#include <stdint.h>

#ifdef __AVR__
#include <avr/pgmspace.h>
#define FX_FLASH __attribute__((__progmem__))
#else
#define FX_FLASH
#endif

// A naked assembly routine (FX_OWN_TEXT) or a flash table (FX_OWN_FLASH) in
// a section of its own: `used` keeps each one through LTO, which would
// otherwise put them all in one section; in its own, the linker
// (--gc-sections) drops one that nothing calls or reads (e.g. the paper
// model in a sketch that only uses Exact mode).
#ifdef __AVR__
#define FX_OWN_TEXT(name) __attribute__((section(".text." name)))
#define FX_OWN_FLASH(name) __attribute__((section(".progmem.data." name)))
#else
#define FX_OWN_TEXT(name)
#define FX_OWN_FLASH(name)
#endif

// The tables, in flash on the AVR: the quarter-wave sin table (130
// entries, fixed_point.cpp) and the 1/sqrt start table (25,
// fixed_scalar.cpp).
// Plain names (C linkage): assembly code reads them too.
extern "C" const uint16_t fx_sin_table[130] FX_OWN_FLASH("fx_sin_table");
extern "C" const uint16_t fx_rsqrt_table[25] FX_OWN_FLASH("fx_rsqrt_table");

// Entries k and k + 1 of a table, entry k in the low half: one 4-byte
// LPM Z+ run on the AVR (little-endian).
static inline uint32_t fxTablePair(const uint16_t *p)
{
#ifdef __AVR__
    return pgm_read_dword(p);
#else
    return (uint32_t)p[0] | ((uint32_t)p[1] << 16);
#endif
}

// a * b, exact, for any uint16 a, b (result < 2^32).
static inline __attribute__((always_inline)) uint32_t fxMulUU(uint16_t a, uint16_t b)
{
#ifdef __AVR__
    uint32_t p;
    __asm__("mul  %A1, %A2\n\t"
            "movw %A0, r0\n\t"
            "mul  %B1, %B2\n\t"
            "movw %C0, r0\n\t"
            "mul  %A1, %B2\n\t"
            "add  %B0, r0\n\t"
            "adc  %C0, r1\n\t"
            "clr  r1\n\t"
            "adc  %D0, r1\n\t"
            "mul  %B1, %A2\n\t"
            "add  %B0, r0\n\t"
            "adc  %C0, r1\n\t"
            "clr  r1\n\t"
            "adc  %D0, r1\n\t"
            : "=&r"(p)
            : "r"(a), "r"(b));
    return p;
#else
    return (uint32_t)a * b;
#endif
}

// a * b, exact, for any int16 a, b (result in [-2^30 + 2^15, 2^30]).
// MULS gives the signed high-by-high product, MULSU the two mixed ones;
// MULSU leaves bit 15 of its product in C, which SBC turns into the sign
// extension of the top byte. MULS/MULSU take r16..r23 only: the operands
// are copied into r20..r23 (clobbered; r19 = 0) so that the compiler may
// keep them anywhere (an "a"-class constraint failed to allocate inside
// larger callers).
static inline __attribute__((always_inline)) int32_t fxMulSS(int16_t a, int16_t b)
{
#ifdef __AVR__
    int32_t p;
    __asm__("movw r22, %A1\n\t"
            "movw r20, %A2\n\t"
            "clr  r19\n\t"
            "mul  r22, r20\n\t"
            "movw %A0, r0\n\t"
            "muls r23, r21\n\t"
            "movw %C0, r0\n\t"
            "mulsu r23, r20\n\t"
            "sbc  %D0, r19\n\t"
            "add  %B0, r0\n\t"
            "adc  %C0, r1\n\t"
            "adc  %D0, r19\n\t"
            "mulsu r21, r22\n\t"
            "sbc  %D0, r19\n\t"
            "add  %B0, r0\n\t"
            "adc  %C0, r1\n\t"
            "adc  %D0, r19\n\t"
            "clr  r1\n\t"
            : "=&r"(p)
            : "r"(a), "r"(b)
            : "r19", "r20", "r21", "r22", "r23");
    return p;
#else
    return (int32_t)a * b;
#endif
}

// a * b, exact, for a signed int16 a and an unsigned uint16 b (same
// register scheme as fxMulSS: a in r23:r22, b in r21:r20).
static inline __attribute__((always_inline)) int32_t fxMulSU(int16_t a, uint16_t b)
{
#ifdef __AVR__
    int32_t p;
    __asm__("movw r22, %A1\n\t"
            "movw r20, %A2\n\t"
            "clr  r19\n\t"
            "mul  r22, r20\n\t"
            "movw %A0, r0\n\t"
            "mulsu r23, r21\n\t"
            "movw %C0, r0\n\t"
            "mul  r22, r21\n\t"
            "add  %B0, r0\n\t"
            "adc  %C0, r1\n\t"
            "adc  %D0, r19\n\t"
            "mulsu r23, r20\n\t"
            "sbc  %D0, r19\n\t"
            "add  %B0, r0\n\t"
            "adc  %C0, r1\n\t"
            "adc  %D0, r19\n\t"
            "clr  r1\n\t"
            : "=&r"(p)
            : "r"(a), "r"(b)
            : "r19", "r20", "r21", "r22", "r23");
    return p;
#else
    return (int32_t)a * (int32_t)b;
#endif
}

// (d * f + 128) >> 8, exact, for any uint16 d and uint8 f (result < 2^16):
// the interpolation step of a table with an 8-bit fraction. The +128 rounds
// the fraction byte half up; only the high byte of d * f needs a carry.
static inline __attribute__((always_inline)) uint16_t fxMulHi8(uint16_t d, uint8_t f)
{
#ifdef __AVR__
    uint16_t r;
    __asm__("mul  %A1, %2\n\t"
            "lsl  r0\n\t"          // C = bit 7 of the low byte: the rounding
            "mov  %A0, r1\n\t"
            "clr  %B0\n\t"          // EOR: C unchanged
            "adc  %A0, %B0\n\t"
            "adc  %B0, %B0\n\t"
            "mul  %B1, %2\n\t"
            "add  %A0, r0\n\t"
            "adc  %B0, r1\n\t"
            "clr  r1\n\t"
            : "=&r"(r)
            : "r"(d), "r"(f));
    return r;
#else
    return (uint16_t)(((uint32_t)d * f + 128u) >> 8);
#endif
}

// sin(x * 90deg / 16384) in Q15 for x in [0, 16384]: entry i = x >> 7 and a
// 7-bit fraction f, s0 + round((s1 - s0) f / 128). The fraction is passed as
// 2f in 1/256 so that the product's high byte is the result (fxMulHi8 rounds
// the low byte half up: (d 2f + 128) >> 8 = (d f + 64) >> 7 exactly).
// Index and fraction from byte moves (a constant 7-bit shift is a bit loop on
// the AVR under -Os).
static inline __attribute__((always_inline)) uint16_t fxQuarterSin(uint16_t x)
{
#ifdef __AVR__
    // The same formula in 24 instructions: i = x >> 7 and 2f = (x << 1) & 255
    // from one LSL/ROL pair, the entry pair by LPM Z+, the product by MUL.
    // r1 is the zero register on entry (ABI) and is cleared again at the end.
    uint16_t r, t0, t1;
    const uint16_t *p = fx_sin_table;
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
    const uint32_t pair = fxTablePair(&fx_sin_table[i]);
    const uint16_t s0 = (uint16_t)pair;
    const uint16_t s1 = (uint16_t)(pair >> 16);
    // s1 - s0 in 0..402 except at x = 16384 (entry 129 < entry 128), where
    // f2 = 0 makes the wrapped difference irrelevant.
    return (uint16_t)(s0 + fxMulHi8((uint16_t)(s1 - s0), f2));
#endif
}

#endif
