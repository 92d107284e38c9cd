// Bit-identity check of the fixed-point math: the same source runs on the
// ATmega328P (in build/mpusim, output on the UART at 1 Mbaud) and on the host
// (build/host-math/gc_vectors_host, output on stdout); test/math/
// test_avr_identity.py compares the two outputs byte for byte.
//
// Inputs: every row of test/data/vectors.csv (build/gen/gc_vectors_data.h,
// generated at build time), then pseudo-random inputs from a xorshift32
// generator written in fixed-width types (identical on both targets): the
// compensation in both modes with angles over the full circle (so clamping
// and flags are covered), and sin/cos, 1/sqrt and atan2 directly; the
// matrix path (gcComputeMatrix + gcApply, which gcCompensate does not take
// in Exact mode), gcCompensateExact, gcLinearBody, the projections and every sin/cos entry
// point; last, gcApply on the extreme matrices (every element +-1.0) with
// extreme inputs, where the assembly accumulator must carry 17 bits.
#include <stdint.h>
#include "mpu6050gravity/compensation.h"
#include "mpu6050gravity/fixed_point.h"

#ifdef __AVR__
#include <avr/pgmspace.h>
#include "fw_support.h"
static void outC(char c) { fw_putc(c); }
static void outI(int32_t v) { fw_put_i32(v); }
static int16_t rd16(const int16_t *p) { return (int16_t)pgm_read_word(p); }
#else
#include <stdio.h>
#define PROGMEM
static void outC(char c) { putchar(c); }
static void outI(int32_t v) { printf("%ld", (long)v); }
static int16_t rd16(const int16_t *p) { return *p; }
#endif

#include "gc_vectors_data.h"

static const uint16_t kRandomRuns = 10000;

static uint32_t g_rng = 0x9E3779B9UL;
static uint32_t rnd()
{
    g_rng ^= g_rng << 13;
    g_rng ^= g_rng >> 17;
    g_rng ^= g_rng << 5;
    return g_rng;
}
static int16_t rnd16() { return (int16_t)(uint16_t)(rnd() >> 16); }

static void sp(int32_t v)
{
    outC(' ');
    outI(v);
}

static void result(char tag, int32_t id, const GcResult &r)
{
    outC(tag);
    sp(id);
    sp(r.sum.x);
    sp(r.sum.y);
    sp(r.sum.z);
    sp(r.linear.z);
    sp(r.flags);
    outC('\n');
}

int main()
{
#ifdef __AVR__
    fw_uart_begin(1000000);
#endif
    GcResult r;
    for (uint16_t i = 0; i < kVectorCount; ++i) {
        const int16_t *v = kVectors[i];
        const int16_t id = rd16(&v[0]), ax = rd16(&v[1]), ay = rd16(&v[2]), az = rd16(&v[3]);
        const bangle_t a = rd16(&v[4]), b = rd16(&v[5]), m = rd16(&v[6]);
        gcCompensate(r, GcMode::Paper, ax, ay, az, a, b, m, 16384);
        result('p', id, r);
        gcCompensate(r, GcMode::Exact, ax, ay, az, a, b, m, 16384);
        result('e', id, r);
    }
    for (uint16_t i = 0; i < kRandomRuns; ++i) {
        const int16_t ax = rnd16(), ay = rnd16(), az = rnd16();
        // Angles: three quarters within +-90 deg, the rest anywhere.
        const bangle_t a = (i & 3) ? (bangle_t)(rnd16() / 2) : rnd16();
        const bangle_t b = (i & 3) ? (bangle_t)(rnd16() / 2) : rnd16();
        const bangle_t m = (i % 5 == 0) ? 0 : (bangle_t)(rnd16() / 2);
        const int16_t g = (int16_t)(2048 << (i & 3));
        gcCompensate(r, (i & 1) ? GcMode::Exact : GcMode::Paper, ax, ay, az, a, b, m, g);
        result((i & 1) ? 'E' : 'P', i, r);
        if (i & 1) {
            // The Exact-only entry point (line 'X'): the same bits as 'E'.
            GcResult x;
            gcCompensateExact(x, GcMode::Paper, ax, ay, az, a, b, m, g);   // mode, mu not read
            result('X', i, x);
            // From the tilt's sines and cosines (line 'T'), roll = a,
            // pitch = -b; sometimes a scale of 0 (GC_BAD_SCALE).
            const bangle_t p = (bangle_t)(0u - (uint16_t)b);
            const FxTilt t = {fxSinQ14(a), fxCosQ14(a), fxSinQ14(p), fxCosQ14(p)};
            gcCompensateTilt(x, ax, ay, az, t, (i % 97 == 1) ? 0 : g);
            result('T', i, x);
        }
        q15l_t s, c;
        fxSinCosQ15(a, s, c);
        int8_t sh;
        const uint32_t x = rnd() >> (i & 15);
        const uint16_t y = fxRsqrt(x, sh);
        outC('f');
        sp(i);
        sp(s);
        sp(c);
        sp(fxSinQ14(b));
        sp(y);
        sp(sh);
        sp(fxAtan2((int32_t)rnd() >> (i & 31), (int32_t)rnd() >> ((i >> 5) & 31)));
        sp(fxAngleToCentideg(m));
        sp(fxAngleFromCentideg((int32_t)rnd() >> (i & 15)));
        outC('\n');
        // The matrix path and the other entry points (line 'g').
        GcMatrix mat;
        GcVector v;
        outC('g');
        sp(i);
        sp(gcComputeMatrix(mat, (i & 2) ? GcMode::Exact : GcMode::Paper, a, b, m));
        gcApply(mat, ax, ay, az, v);
        sp(v.x);
        sp(v.y);
        sp(v.z);
        sp(gcLinearBody(ax, ay, az, a, b, g, v));
        sp(v.x);
        sp(v.y);
        sp(v.z);
        gcProjectionsX(mat, ax, v);
        sp(v.x + v.y + v.z);
        gcProjectionsZ(mat, az, v);
        sp(v.x - v.y + v.z);
        uint16_t sm, cm;
        sp(fxSinCosMag(a, sm, cm));
        sp(sm);
        sp(cm);
        sp(fxSinQ15(b));
        sp(fxCosQ15(b));
        sp(fxCosQ14(a));
        outC('\n');
    }
    // Extreme matrices (line 'x'): every element +1.0 (all "ones" bits),
    // +-1.0 alternating, -1.0 everywhere; inputs at the int16 limits.
    {
        static const int16_t kIn[6] = {-32768, 32767, -32768, -1, 1, 0};
        GcMatrix mat;
        for (uint8_t k = 0; k < 3; ++k) {
            for (uint8_t e = 0; e < 9; ++e) {
                (&mat.m[0][0])[e] = (k == 0) ? 0 : (k == 1 && (e & 1) == 0) ? 0 : INT16_MIN;
            }
            mat.ones = (k == 0) ? 0x1FF : (k == 1) ? 0x155 : 0;
            for (uint8_t t = 0; t < 4; ++t) {
                GcVector v;
                gcApply(mat, kIn[t], kIn[t + 1], kIn[t + 2], v);
                outC('x');
                sp(k);
                sp(t);
                sp(v.x);
                sp(v.y);
                sp(v.z);
                outC('\n');
            }
        }
    }
    // Matrices at the angles where elements reach +-1.0 (line 'z'): 0 and
    // +-90 deg and their neighbours, both modes and the mu = 0 entry; every
    // element, the "ones" bits and the flags.
    {
        static const int16_t kAng[7] = {0, 1, -1, 16384, -16384, 15474, -32768};
        for (uint8_t i = 0; i < 7; ++i) {
            for (uint8_t j = 0; j < 7; ++j) {
                for (uint8_t k = 0; k < 4; ++k) {
                    GcMatrix mat;
                    uint8_t fl;
                    if (k == 3) fl = gcComputeMatrixMu0(mat, kAng[i], kAng[j]);
                    else fl = gcComputeMatrix(mat, k == 2 ? GcMode::Exact : GcMode::Paper, kAng[i], kAng[j],
                                              k == 0 ? 0 : kAng[(i + j) % 7]);
                    outC('z');
                    sp(i);
                    sp(j);
                    sp(k);
                    sp(fl);
                    sp((int32_t)mat.ones);
                    for (uint8_t e = 0; e < 9; ++e) sp((&mat.m[0][0])[e]);
                    outC('\n');
                }
            }
        }
    }
    // Bad scales (line 'b'): GC_BAD_SCALE and f unchanged, from both the
    // compensation and gcLinearBody.
    {
        static const int16_t kScale[2] = {0, -16384};
        for (uint8_t k = 0; k < 2; ++k) {
            GcVector v;
            outC('b');
            sp(gcLinearBody(-32768, 32767, -1, 1000, -2000, kScale[k], v));
            sp(v.x);
            sp(v.y);
            sp(v.z);
            sp(gcCompensate(r, GcMode::Exact, -32768, 32767, -1, 1000, -2000, 0, kScale[k]));
            sp(r.linear.z);
            sp(gcCompensate(r, GcMode::Paper, -32768, 32767, -1, 1000, -2000, 5, kScale[k]));
            sp(r.linear.z);
            outC('\n');
        }
    }
    outC('d');
    outC('o');
    outC('n');
    outC('e');
    outC('\n');
#ifdef __AVR__
    fw_stop();
#else
    return 0;
#endif
}
