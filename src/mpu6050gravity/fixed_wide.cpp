// Wide fixed-point products (see fixed_wide.h for the contracts).
#include "fixed_wide.h"
#include "fixed_mul.h"

namespace {

// The 16-bit halves of an int32: a = hi * 2^16 + lo, lo in [0, 65535].
// Taken from the unsigned value so that avr-gcc 5.4 sees two 16-bit
// operands in the products below and uses its 16x16-bit multiply helpers.
inline void split(int32_t a, int16_t &hi, uint16_t &lo)
{
    hi = (int16_t)((uint32_t)a >> 16);   // modulo 2^16: GCC, both targets
    lo = (uint16_t)a;
}

// hi_part * 2^up + low, saturated to int32. Kept out of line: its 64-bit
// arithmetic would make every caller save and restore a dozen registers
// (measured: four times the cycles of the common path).
__attribute__((noinline)) int32_t sumSat64(int32_t hiPart, uint8_t up, int64_t low)
{
    const int64_t v = (int64_t)hiPart * ((int64_t)1 << up) + low;
    if (v > INT32_MAX) return INT32_MAX;
    if (v < INT32_MIN) return INT32_MIN;
    return (int32_t)v;
}

}  // namespace

int32_t fxMulGain(int32_t a, FxGain g)
{
    // a = hi * 2^16 + lo with lo in [0, 65535]: a * m = hi*m * 2^16 + lo*m.
    // Both partial products are 16x16 -> 32 bits (two hardware multiplies on
    // the AVR). hi*m lies in (-2^31, 2^31) and adding (lo*m) >> 16 < 2^16
    // keeps it there (32767 * 65535 + 65535 < 2^31).
    int16_t hi;
    uint16_t lo;
    split(a, hi, lo);
    const uint16_t m = g.mant;
    const int32_t ph = fxMulSU(hi, m);
    const uint32_t pl = fxMulUU(lo, m);
    if (g.shift == 16) {
        // Round half up: (pl + 2^15) cannot overflow (65535^2 + 2^15 < 2^32).
        return ph + (int32_t)((pl + 32768u) >> 16);
    }
    if (g.shift < 16) {
        // A gain of 1 or more: a * m / 2^shift = ph * 2^up + pl / 2^shift
        // with up = 16 - shift, exact but for the rounding of the second
        // term; saturated at the int32 limits.
        const uint32_t low = g.shift ? (pl + ((uint32_t)1 << (g.shift - 1))) >> g.shift : pl;
        return sumSat64(ph, (uint8_t)(16 - g.shift), (int64_t)low);
    }
    // t = floor(a * m / 2^16); rounding t / 2^s2 half up gives the rounded
    // exact value because 2^(s2-1) is a whole number (nested floors). The
    // half is added as bit s2-1 of t, so nothing can overflow.
    const int32_t t = ph + (int32_t)(pl >> 16);
    const uint8_t s2 = (uint8_t)(g.shift - 16);
    if (s2 >= 32) return 0;                // |t| < 2^31 <= half a unit
    const int32_t u = fxShrVar(t, (uint8_t)(s2 - 1));
    return (u >> 1) + (u & 1);
}

int32_t fxMulS16(int32_t a, int16_t b, uint8_t shift)
{
    FxGain g;
    g.shift = shift;
    if (b >= 0) {
        g.mant = (uint16_t)b;
        return fxMulGain(a, g);
    }
    g.mant = (uint16_t)(b == INT16_MIN ? 32767 : -b);
    return -fxMulGain(a, g);
}

int32_t fxMulQ14(int32_t a, int16_t b)
{
    // a = hi * 2^16 + lo: a * b / 2^14 = 4 (hi b) + lo b / 2^14, with
    // hi b and lo b both 16x16-bit products (lo b in [-2^31, 2^31)).
    int16_t hi;
    uint16_t lo;
    split(a, hi, lo);
    const int32_t ph = fxMulSS(hi, b);
    const int32_t pl = fxMulSU(b, lo);
    // Round half up: floor((pl + 2^13) / 2^14); pl + 2^13 cannot overflow
    // since |lo b| <= 65535 * 32768 < 2^31 - 2^13. With X = pl + 2^13,
    // floor(X / 2^14) = 4 floor(X / 2^16) + floor((X mod 2^16) / 2^14): a
    // byte move and a 2-bit shift instead of a 14-step loop.
    const int32_t x = pl + 8192;
    const int32_t xHi = x >> 16;                             // arithmetic: floor
    const uint8_t xLo = (uint8_t)((uint16_t)x >> 14);        // 0..3
    const int32_t top = ph + xHi;                            // |.| < 2^31 - 2^16
    if (top > (INT32_MAX >> 2) || top < (INT32_MIN >> 2)) {
        // Beyond the int32 range after the factor 4 (only |b| > 1.0 gets
        // there): the saturating sum.
        return sumSat64(top, 2, xLo);
    }
    return top * 4 + xLo;
}

int32_t fxMulGain16(int16_t a, FxGain g)
{
    // The exact product fits an int32 (|a| * m < 2^31): one rounding shift.
    const int32_t p = fxMulSU(a, g.mant);
    if (g.shift == 0) return p;
    if (g.shift >= 32) return 0;
    const int32_t u = fxShrVar(p, (uint8_t)(g.shift - 1));
    return (u >> 1) + (u & 1);
}

bool fxGainFromRatio(uint32_t numHi, uint32_t numLo, uint32_t den, int8_t extraShift, FxGain &out)
{
    out.mant = 0;
    out.shift = 16;
    if (den == 0) return false;
    if ((numHi | numLo) == 0) return true;

    // Restoring binary division, one quotient bit per step, from the bit of
    // weight 2^63 downwards: rem:numHi:numLo shifts left as one 96-bit
    // register, so step n brings down the bit of weight 2^(64 - n) (zeros
    // once past bit 0). rem < den always; the bit shifted out of rem is the
    // 33rd bit of rem << 1. Until bits holds 17 significant bits (16 + one
    // to round): bit 16 set, the first 1 having come at step n - 16, of
    // weight 2^top with top = 80 - n. Then round to 16 bits: mant =
    // (bits + 1) >> 1, renormalised (2^15, top + 1) when that reaches 2^16.
    uint32_t bits;
    uint8_t n;
#ifdef __AVR__
    // The loop in registers: in C, avr-gcc keeps the 96-bit shift and the
    // quotient in memory (about 0.3 KB and four times the cycles).
    uint32_t rem;
    __asm__("clr  %A[r]\n\t"
            "clr  %B[r]\n\t"
            "movw %C[r], %A[r]\n\t"
            "movw %A[q], %A[r]\n\t"
            "movw %C[q], %A[r]\n\t"
            "clr  %[n]\n"
            "1:\n\t"
            "inc  %[n]\n\t"
            "lsl  %A[q]\n\t"          // bits < 2^17: three bytes
            "rol  %B[q]\n\t"
            "rol  %C[q]\n\t"
            "lsl  %A[lo]\n\t"
            "rol  %B[lo]\n\t"
            "rol  %C[lo]\n\t"
            "rol  %D[lo]\n\t"
            "rol  %A[hi]\n\t"
            "rol  %B[hi]\n\t"
            "rol  %C[hi]\n\t"
            "rol  %D[hi]\n\t"
            "rol  %A[r]\n\t"
            "rol  %B[r]\n\t"
            "rol  %C[r]\n\t"
            "rol  %D[r]\n\t"
            "brcs 2f\n\t"             // the 33rd bit: rem << 1 >= den
            "cp   %A[r], %A[d]\n\t"
            "cpc  %B[r], %B[d]\n\t"
            "cpc  %C[r], %C[d]\n\t"
            "cpc  %D[r], %D[d]\n\t"
            "brcs 3f\n"
            "2:\n\t"
            "sub  %A[r], %A[d]\n\t"
            "sbc  %B[r], %B[d]\n\t"
            "sbc  %C[r], %C[d]\n\t"
            "sbc  %D[r], %D[d]\n\t"
            "ori  %A[q], 1\n"
            "3:\n\t"
            "tst  %C[q]\n\t"
            "breq 1b\n\t"
            "subi %A[q], 0xFF\n\t"     // + 1
            "sbci %B[q], 0xFF\n\t"
            "sbci %C[q], 0xFF\n\t"
            "lsr  %C[q]\n\t"
            "ror  %B[q]\n\t"
            "ror  %A[q]\n\t"
            "sbrs %C[q], 0\n\t"        // 2^16 only from 2^17 - 1
            "rjmp 4f\n\t"
            "ldi  %B[q], 0x80\n\t"
            "dec  %[n]\n"
            "4:\n\t"
            : [q] "=&d"(bits), [r] "=&r"(rem), [n] "=&r"(n), [hi] "+r"(numHi), [lo] "+r"(numLo)
            : [d] "r"(den));
#else
    uint32_t rem = 0;
    bits = 0;
    n = 0;
    do {
        ++n;
        const bool carry = (rem & 0x80000000UL) != 0;
        rem = (rem << 1) | (numHi >> 31);
        numHi = (numHi << 1) | (numLo >> 31);
        numLo <<= 1;
        bits <<= 1;
        if (carry || rem >= den) {
            rem -= den;
            bits |= 1u;
        }
    } while (bits < 0x10000UL);   // num > 0: at most 64 + 32 + 17 steps
    uint32_t m = (bits + 1u) >> 1;
    if (m > 0xFFFFu) {
        m >>= 1;
        --n;
    }
    bits = m;
#endif
    // value = mant * 2^(top - 15) / 2^extraShift = mant / 2^shift.
    const uint16_t mant = (uint16_t)bits;
    const int16_t shift = (int16_t)(extraShift + n - 65);   // 15 - top + extraShift
    if (shift < 0) {
        out.mant = 0xFFFFu;
        out.shift = 0;
        return false;
    }
    if (shift > 62) return true;           // below 2^-47: the gain is 0
    out.mant = mant;
    out.shift = (uint8_t)shift;
    return true;
}
