// Host tests of fixed_wide.h against exact 128-bit integer references:
// rounding, saturation and every shift, plus the gains built from ratios.
#include <cmath>
#include <cstdio>
#include <cstdint>

#include "mpu6050gravity/fixed_wide.h"

static int g_failed = 0;
static void check(const char *name, bool ok, const char *fmt = "", long long a = 0, long long b = 0,
                  long long c = 0)
{
    if (ok) {
        std::printf("PASS %s\n", name);
    } else {
        ++g_failed;
        std::printf("FAIL %s: ", name);
        std::printf(fmt, a, b, c);
        std::printf("\n");
    }
}

static uint32_t g_rng = 12345u;
static uint32_t rnd()
{
    g_rng ^= g_rng << 13;
    g_rng ^= g_rng >> 17;
    g_rng ^= g_rng << 5;
    return g_rng;
}

// round(p / 2^s), halves toward +infinity, saturated to int32.
static int32_t refRound(__int128 p, int s)
{
    __int128 r = s == 0 ? p : (p + ((__int128)1 << (s - 1))) >> s;   // >> floors (GCC)
    if (r > INT32_MAX) return INT32_MAX;
    if (r < INT32_MIN) return INT32_MIN;
    return (int32_t)r;
}

int main()
{
    // fxMulGain / fxMulGainInline: every shift, random and edge operands.
    const int32_t edges[] = {0, 1, -1, 32767, -32768, 65535, 65536, -65536, INT32_MAX, INT32_MIN,
                             INT32_MAX - 1, INT32_MIN + 1};
    long bad = 0, badInline = 0, n = 0;
    long long bi = 0, bs = 0, bm = 0;
    for (int s = 0; s <= 62; ++s) {
        for (int k = 0; k < 4000; ++k) {
            const int32_t a = k < 12 ? edges[k] : (int32_t)rnd();
            FxGain g;
            g.mant = k % 7 == 0 ? (uint16_t)65535 : (uint16_t)rnd();
            g.shift = (uint8_t)s;
            const int32_t want = refRound((__int128)a * g.mant, s);
            const int32_t got = fxMulGain(a, g);
            if (got != want) {
                if (!bad) { bi = a; bs = s; bm = g.mant; }
                ++bad;
            }
            if (fxMulGainInline(a, g) != got) ++badInline;
            ++n;
        }
    }
    check("fxMulGain exact to rounding and saturation, shifts 0..62", bad == 0,
          "first mismatch a=%lld shift=%lld mant=%lld", bi, bs, bm);
    check("fxMulGainInline equals fxMulGain", badInline == 0, "%lld mismatches", badInline);

    // fxMulGain16: exact for any shift.
    bad = 0;
    for (int s = 0; s <= 62; ++s) {
        for (int k = 0; k < 2000; ++k) {
            const int16_t a = k == 0 ? (int16_t)-32768 : (k == 1 ? (int16_t)32767 : (int16_t)rnd());
            FxGain g;
            g.mant = (uint16_t)rnd();
            g.shift = (uint8_t)s;
            if (fxMulGain16(a, g) != refRound((__int128)a * g.mant, s)) ++bad;
        }
    }
    check("fxMulGain16 exact, shifts 0..62", bad == 0, "%lld mismatches", bad);

    // fxMulQ14: round(a b / 2^14), saturated.
    bad = 0;
    for (int k = 0; k < 200000; ++k) {
        const int32_t a = k < 12 ? edges[k] : (int32_t)rnd();
        const int16_t b = k % 5 == 0 ? (int16_t)(k % 2 ? 16384 : -16384) : (int16_t)rnd();
        if (fxMulQ14(a, b) != refRound((__int128)a * b, 14)) {
            if (!bad) { bi = a; bm = b; }
            ++bad;
        }
    }
    check("fxMulQ14 exact to rounding and saturation", bad == 0, "first mismatch a=%lld b=%lld", bi, bm);

    // fxMulS16: the product with |b| rounded, negated for b < 0.
    bad = 0;
    for (int k = 0; k < 100000; ++k) {
        const int32_t a = (int32_t)rnd();
        const int16_t b = (int16_t)rnd();
        const int s = 16 + (int)(rnd() % 47);
        const int mb = b == INT16_MIN ? 32767 : (b < 0 ? -b : b);
        const int32_t mag = refRound((__int128)a * mb, s);
        if (fxMulS16(a, b, (uint8_t)s) != (b < 0 ? -mag : mag)) ++bad;
    }
    check("fxMulS16 as documented", bad == 0, "%lld mismatches", bad);

    // fxShrVar equals >> for every shift.
    bad = 0;
    for (int k = 0; k < 100000; ++k) {
        const int32_t v = (int32_t)rnd();
        const uint8_t s = (uint8_t)(k % 32);
        if (fxShrVar(v, s) != (v >> s)) ++bad;
    }
    check("fxShrVar equals an arithmetic shift", bad == 0, "%lld mismatches", bad);

    // fxGainFromRatio: normalised mantissa within 2^-16 relative of the
    // ratio; zero and out-of-range cases reported.
    double worst = 0;
    long badNorm = 0;
    for (int k = 0; k < 100000; ++k) {
        const uint64_t num = ((uint64_t)rnd() << (rnd() % 32)) | 1u;
        const uint32_t den = (rnd() >> (rnd() % 31)) | 1u;
        const int8_t extra = (int8_t)((int)(rnd() % 64) - 16);
        FxGain g;
        const double want = (double)num / den / std::ldexp(1.0, extra);
        const bool ok = fxGainFromRatio(num, den, extra, g);
        if (want >= 65536.0) {
            if (ok || g.mant != 65535 || g.shift != 0) ++badNorm;
            continue;
        }
        if (!ok) { ++badNorm; continue; }
        if (want < std::ldexp(1.0, -47)) continue;
        if (g.mant < 32768) { ++badNorm; continue; }
        const double got = g.mant / std::ldexp(1.0, g.shift);
        const double rel = std::fabs(got - want) / want;
        if (rel > worst) worst = rel;
    }
    std::printf("# fxGainFromRatio worst relative error %.3g (bound 2^-16 = %.3g)\n", worst,
                std::ldexp(1.0, -16));
    check("fxGainFromRatio within 2^-16 relative", worst <= std::ldexp(1.0, -16) * 1.0001, "");
    check("fxGainFromRatio normalised, large ratios clamped and reported", badNorm == 0,
          "%lld bad results", badNorm);
    FxGain g;
    check("fxGainFromRatio: zero numerator is the gain 0", fxGainFromRatio(0, 7, 0, g) && g.mant == 0, "");
    check("fxGainFromRatio: zero denominator refused", !fxGainFromRatio(5, 0, 0, g), "");
    return g_failed ? 1 : 0;
}
