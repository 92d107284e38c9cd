// Bit-identity check of the fixed-point math: the same source runs on the
// ATmega328P (in build/mpusim, output on the UART at 1 Mbaud) and on the host
// (build/host-math/gc_vectors_host, output on stdout); test/math/
// test_avr_identity.py compares the two outputs byte for byte.
//
// Inputs: every row of test/data/vectors.csv (build/gen/gc_vectors_data.h,
// generated at build time), then pseudo-random inputs from a xorshift32
// generator written in fixed-width types (identical on both targets): the
// compensation in both modes with angles over the full circle (so clamping
// and flags are covered), and sin/cos, 1/sqrt and atan2 directly.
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
