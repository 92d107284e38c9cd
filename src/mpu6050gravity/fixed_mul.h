// Internal to the library: 16x16 -> 32-bit and 16x8-bit products in inline
// assembly for the ATmega328P, with plain C twins for the host.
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

// The 1/sqrt start table of fixed_point.cpp (see there), in flash on the AVR:
// also read by the assembly column normalisation in compensation.cpp.
#ifdef __AVR__
extern "C" const uint16_t fx_rsqrt_table[25] __attribute__((__progmem__));
#else
extern "C" const uint16_t fx_rsqrt_table[25];
#endif

// a * b, exact, for any uint16 a, b (result < 2^32).
static inline __attribute__((always_inline)) uint32_t fxMulUU(uint16_t a, uint16_t b)
{
#if defined(__AVR__) && !defined(FX_PLAIN)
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
// extension of the top byte.
static inline __attribute__((always_inline)) int32_t fxMulSS(int16_t a, int16_t b)
{
#if defined(__AVR__) && !defined(FX_PLAIN)
    int32_t p;
    uint8_t z;
    __asm__("clr  %1\n\t"
            "mul  %A2, %A3\n\t"
            "movw %A0, r0\n\t"
            "muls %B2, %B3\n\t"
            "movw %C0, r0\n\t"
            "mulsu %B2, %A3\n\t"
            "sbc  %D0, %1\n\t"
            "add  %B0, r0\n\t"
            "adc  %C0, r1\n\t"
            "adc  %D0, %1\n\t"
            "mulsu %B3, %A2\n\t"
            "sbc  %D0, %1\n\t"
            "add  %B0, r0\n\t"
            "adc  %C0, r1\n\t"
            "adc  %D0, %1\n\t"
            "clr  r1\n\t"
            : "=&r"(p), "=&r"(z)
            : "a"(a), "a"(b));
    (void)z;
    return p;
#else
    return (int32_t)a * b;
#endif
}

// a * b, exact, for a signed int16 a and an unsigned uint16 b.
static inline __attribute__((always_inline)) int32_t fxMulSU(int16_t a, uint16_t b)
{
#if defined(__AVR__) && !defined(FX_PLAIN)
    int32_t p;
    uint8_t z;
    __asm__("clr  %1\n\t"
            "mul  %A2, %A3\n\t"
            "movw %A0, r0\n\t"
            "mulsu %B2, %B3\n\t"
            "movw %C0, r0\n\t"
            "mul  %A2, %B3\n\t"
            "add  %B0, r0\n\t"
            "adc  %C0, r1\n\t"
            "adc  %D0, %1\n\t"
            "mulsu %B2, %A3\n\t"
            "sbc  %D0, %1\n\t"
            "add  %B0, r0\n\t"
            "adc  %C0, r1\n\t"
            "adc  %D0, %1\n\t"
            "clr  r1\n\t"
            : "=&r"(p), "=&r"(z)
            : "a"(a), "a"(b));
    (void)z;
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
#if defined(__AVR__) && !defined(FX_PLAIN)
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

#endif
