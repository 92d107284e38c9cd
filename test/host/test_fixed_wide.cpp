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

// fxGainFromRatio as it was with a uint64_t numerator (one bit of num
// brought down per step by a 64-bit shift): the reference the 32-bit form
// must equal bit for bit.
static bool refGainFromRatio(uint64_t num, uint32_t den, int8_t extraShift, FxGain &out)
{
    out.mant = 0;
    out.shift = 16;
    if (num == 0 || den == 0) return den != 0;
    uint32_t rem = 0;
    int16_t weight = 63;
    int16_t top = 0;
    uint32_t bits = 0;
    uint8_t collected = 0;
    while (collected < 17) {
        const bool carry = (rem & 0x80000000UL) != 0;
        rem <<= 1;
        if (weight >= 0) rem |= (uint32_t)(num >> weight) & 1u;
        uint8_t qbit = 0;
        if (carry || rem >= den) {
            rem -= den;
            qbit = 1;
        }
        if (collected == 0 && qbit) top = weight;
        if (collected > 0 || qbit) {
            bits = (bits << 1) | qbit;
            ++collected;
        }
        --weight;
        if (weight < -112) break;
    }
    uint32_t mant = (bits + 1u) >> 1;
    if (mant > 0xFFFFu) {
        mant >>= 1;
        ++top;
    }
    const int16_t shift = (int16_t)(15 - top + extraShift);
    if (shift < 0) {
        out.mant = 0xFFFFu;
        out.shift = 0;
        return false;
    }
    if (shift > 62) return true;
    out.mant = (uint16_t)mant;
    out.shift = (uint8_t)shift;
    return true;
}

// The 32-bit form (numerator in halves) against the reference; counts a
// mismatch in bad.
static void sameGain(uint64_t refNum, uint32_t refDen, int8_t refExtra, uint32_t numHi, uint32_t numLo,
                     uint32_t den, int8_t extra, long &bad, FxGain *got = nullptr)
{
    FxGain a, b;
    const bool okA = refGainFromRatio(refNum, refDen, refExtra, a);
    const bool okB = fxGainFromRatio(numHi, numLo, den, extra, b);
    if (okA != okB || a.mant != b.mant || a.shift != b.shift) ++bad;
    if (got) *got = b;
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

    // The 32-bit form equals the uint64_t one it replaced: random ratios
    // over every numerator width and shift, then every input the callers
    // pass (estimator.cpp, integrator.cpp), with their numerators formed as
    // they form them.
    bad = 0;
    for (int k = 0; k < 1000000; ++k) {
        const uint64_t num = ((uint64_t)rnd() << 32 | rnd()) >> (rnd() % 64);
        const uint32_t den = rnd() >> (rnd() % 32);
        const int8_t extra = (int8_t)((int)(rnd() % 256) - 128);
        sameGain(num, den, extra, (uint32_t)(num >> 32), (uint32_t)num, den, extra, bad);
    }
    // The edges: 17 leading ones (rounded up to 2^16), a den with its top
    // bit set, the clamp above and the flush to zero below.
    static const uint64_t kEdgeNum[] = {0x1FFFFu, 0x1FFFFull << 40, ~0ull, 0x1FFFF80000000ull, ~0ull,
                                        1ull << 63, 1, 1, 1, 0x10000u, 0xFFFFu, 0xFFFFu, 0};
    static const uint32_t kEdgeDen[] = {1, 1, 1, 3, 0xFFFFFFFFu, 0x80000001u, 0xFFFFFFFFu, 0xFFFFFFFFu,
                                        0xFFFFFFFFu, 1, 1, 0, 7};
    static const int8_t kEdgeExtra[] = {20, 62, 62, 62, 0, 0, 0, 16, 15, 0, 0, 0, 0};
    for (int k = 0; k < 13; ++k) {
        const uint64_t num = kEdgeNum[k];
        sameGain(num, kEdgeDen[k], kEdgeExtra[k], (uint32_t)(num >> 32), (uint32_t)num, kEdgeDen[k],
                 kEdgeExtra[k], bad);
    }
    {
        FxGain e;
        fxGainFromRatio(0, 0x1FFFFu, 1, 20, e);
        check("fxGainFromRatio: 17 leading ones round up to 2^16, renormalised",
              e.mant == 0x8000u && e.shift == 18, "mant %lld shift %lld", e.mant, e.shift);
    }
    check("fxGainFromRatio in halves equals the 64-bit form", bad == 0, "%lld mismatches", bad);
    // MotionIntegrator::begin(): every period at every accelerometer scale
    // (and the extremes of lsbPerG), velocity and position gains.
    static const uint16_t kAccel[] = {16384, 8192, 4096, 2048, 1, 42949, 42950, 65535};
    bad = 0;
    long badPos = 0;
    for (uint32_t t = 1; t <= 256000; ++t) {
        const uint32_t a = t * 3830u, b = t * 185u;
        const uint32_t numLo = (a << 8) + b;
        const uint32_t numHi = (a >> 24) + (numLo < b ? 1u : 0u);
        for (uint16_t lsb : kAccel) {
            const uint32_t den = (uint32_t)lsb * 100000UL;
            sameGain((uint64_t)980665UL * t, den, 0, numHi, numLo, den, 0, bad);
        }
        sameGain(t, 1000000UL, 0, 0, t, 1000000UL, 0, badPos);
    }
    check("integrator velocity gains of every period and scale unchanged", bad == 0, "%lld mismatches", bad);
    check("integrator position gains of every period unchanged", badPos == 0, "%lld mismatches", badPos);
    // AngleEstimator::begin(): the rate gain at every gyro scale, the blend
    // gain T 2^18 113 / ((tau + T) 71) as T 113 with extraShift -18, and the
    // error gain from it at every accelerometer scale, for every period at
    // the shortest, default and longest tau and for every tau at the
    // shortest, default and longest period.
    static const uint16_t kGyro[] = {1310, 655, 328, 164};
    long badRate = 0, badBlend = 0, badErr = 0;
    for (uint32_t k = 0; k < 3 * 256000u + 3 * 59991u; ++k) {
        static const uint16_t kTau[] = {10, 500, 60000};
        static const uint32_t kT[] = {1, 1000, 256000};
        const bool byT = k < 3 * 256000u;
        const uint32_t t = byT ? k / 3 + 1 : kT[(k - 3 * 256000u) % 3];
        const uint32_t tau = byT ? kTau[k % 3] : 10 + (k - 3 * 256000u) / 3;
        if (byT && k % 3 == 0) {
            for (uint16_t gl : kGyro) sameGain(t, 140625UL * gl, -14, 0, t, 140625UL * gl, -14, badRate);
        }
        const uint32_t tauT = tau * 1000UL + t;
        FxGain g1;
        sameGain((uint64_t)t * 113u * 262144u, tauT * 71u, 0, 0, t * 113u, tauT * 71u, -18, badBlend, &g1);
        for (int j = 0; j < 4; ++j) {
            const uint32_t den = (uint32_t)kAccel[j] * 10u;
            sameGain(g1.mant, den, (int8_t)g1.shift, 0, g1.mant, den, (int8_t)g1.shift, badErr);
        }
    }
    check("estimator rate gains of every period and gyro scale unchanged", badRate == 0, "%lld mismatches",
          badRate);
    check("estimator blend gains (T 113 with extraShift -18) unchanged", badBlend == 0, "%lld mismatches",
          badBlend);
    check("estimator error gains unchanged", badErr == 0, "%lld mismatches", badErr);
    return g_failed ? 1 : 0;
}
