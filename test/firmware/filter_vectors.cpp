// Bit-identity check of the wide products, the estimator and the
// integrator: the same source runs on the ATmega328P (build/mpusim, UART at
// 1 Mbaud) and on the host (build/host-filter/filter_vectors_host);
// test/pipeline/test_filter_identity.py compares the outputs byte for byte.
//
// Inputs from a xorshift32 generator in fixed-width types (the same stream on
// both targets): fxMulGain / fxMulGainInline / fxMulQ14 / fxMulGain16 over
// the full input ranges and every shift, fxGainFromRatio over random
// ratios, then 6,000 estimator and integrator steps on a wandering attitude
// with pushes, stillness and the gimbal region.
#include <stdint.h>
#include "mpu6050gravity/estimator.h"
#include "mpu6050gravity/fixed_wide.h"
#include "mpu6050gravity/integrator.h"

#ifdef __AVR__
#include "fw_support.h"
static void outC(char c) { fw_putc(c); }
static void outI(int32_t v) { fw_put_i32(v); }
#else
#include <stdio.h>
static void outC(char c) { putchar(c); }
static void outI(int32_t v) { printf("%ld", (long)v); }
#endif

static uint32_t g_rng = 0x2545F491UL;
static uint32_t rnd()
{
    g_rng ^= g_rng << 13;
    g_rng ^= g_rng >> 17;
    g_rng ^= g_rng << 5;
    return g_rng;
}

static void sp(int32_t v)
{
    outC(' ');
    outI(v);
}

int main()
{
#ifdef __AVR__
    fw_uart_begin(1000000);
#endif
    // Products: every shift 0..62, random operands (a full-range int32).
    for (uint16_t i = 0; i < 3000; ++i) {
        const int32_t a = (int32_t)rnd();
        FxGain g;
        g.mant = (uint16_t)rnd();
        g.shift = (uint8_t)(i % 63);
        const int16_t b = (int16_t)rnd();
        outC('m');
        sp(fxMulGain(a, g));
        sp(fxMulGainInline(a, g));
        sp(fxMulQ14(a, b));
        sp(fxMulGain16((int16_t)a, g));
        sp(fxMulS16(a, b, (uint8_t)(16 + i % 47)));
        outC('\n');
    }
    // fxMulGainShr (assembly on the AVR) at the edges: extreme operands,
    // every s2 in 1..16 (random operands above, through fxMulGainInline).
    {
        static const int32_t edgeA[8] = {0, 1, -1, 65535, -65536, INT32_MAX, INT32_MIN, INT32_MIN + 1};
        static const uint16_t edgeM[4] = {0, 1, 32768, 65535};
        for (uint8_t s2 = 1; s2 <= 16; ++s2) {
            outC('w');
            for (uint8_t i = 0; i < 8; ++i) {
                for (uint8_t j = 0; j < 4; ++j) sp(fxMulGainShr(edgeA[i], edgeM[j], s2));
            }
            outC('\n');
        }
    }
    // Gains from ratios.
    for (uint16_t i = 0; i < 1000; ++i) {
        const uint64_t num = ((uint64_t)rnd() << (rnd() & 31)) >> (rnd() & 15);
        const uint32_t den = rnd() >> (rnd() & 31);
        FxGain g;
        const bool ok = fxGainFromRatio(num, den, (int8_t)((int16_t)(rnd() & 63) - 32), g);
        outC('g');
        sp(ok);
        sp(g.mant);
        sp(g.shift);
        outC('\n');
    }
    // Gains from the numerators the library's begin() functions form in
    // 32-bit halves (integrator: 980665 T, the product from 3830 T and
    // 185 T; estimator: T 113 with extraShift -18), over the whole period
    // range in steps of 1,021 us and its ends: "h T hiV loV scale..." rows
    // of mantissa and shift.
    for (uint32_t t = 1; t <= 256000u; t = t == 256000u ? 256001u : (t + 1021u > 256000u ? 256000u : t + 1021u)) {
        static const uint16_t kLsb[4] = {16384u, 8192u, 4096u, 2048u};
        const uint32_t a = t * 3830u, b = t * 185u;
        const uint32_t numLo = (a << 8) + b;
        const uint32_t numHi = (a >> 24) + (numLo < b ? 1u : 0u);
        outC('h');
        sp((int32_t)t);
        FxGain g;
        for (uint8_t j = 0; j < 4; ++j) {
            fxGainFromRatio(numHi, numLo, (uint32_t)kLsb[j] * 100000UL, 0, g);
            sp(g.mant);
            sp(g.shift);
        }
        fxGainFromRatio(0, t, 1000000UL, 0, g);
        sp(g.mant);
        sp(g.shift);
        sp(fxGainFromRatio(0, t, 140625UL * 1310u, -14, g));
        sp(g.mant);
        sp(g.shift);
        fxGainFromRatio(0, t * 113u, (500000UL + t) * 71u, -18, g);
        sp(g.mant);
        sp(g.shift);
        outC('\n');
    }
    // The division's edges: 17 leading ones (rounded up to 2^16 and
    // renormalised), a den with its top bit set (the 33rd bit of rem << 1),
    // gains clamped above and flushed to zero below: "k ok mant shift".
    {
        static const uint32_t kEdge[][4] = {
            // numHi, numLo, den, extraShift + 128
            {0u, 0x1FFFFu, 1u, 148u},
            {0x1FFFFu << 8, 0u, 1u, 190u},
            {0xFFFFFFFFu, 0xFFFFFFFFu, 1u, 190u},
            {0x1FFFFu, 0x80000000u, 3u, 190u},
            {0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 128u},
            {0x80000000u, 0u, 0x80000001u, 128u},
            {0u, 1u, 0xFFFFFFFFu, 128u},
            {0u, 1u, 0xFFFFFFFFu, 144u},
            {0u, 1u, 0xFFFFFFFFu, 143u},
            {0u, 0x10000u, 1u, 128u},
            {0u, 0xFFFFu, 1u, 128u},
            {0u, 0xFFFFu, 0u, 128u},
            {0u, 0u, 7u, 128u},
        };
        for (uint8_t i = 0; i < sizeof kEdge / sizeof kEdge[0]; ++i) {
            FxGain g;
            const bool ok = fxGainFromRatio(kEdge[i][0], kEdge[i][1], kEdge[i][2],
                                            (int8_t)((int16_t)kEdge[i][3] - 128), g);
            outC('k');
            sp(ok);
            sp(g.mant);
            sp(g.shift);
            outC('\n');
        }
    }
    // Estimator and integrator on a wandering stream.
    EstimatorSettings es;
    es.samplePeriod_us = 2000;
    AngleEstimator est;
    est.begin(es);
    const int16_t bias[3] = {37, -12, 5};
    est.setGyroBias(bias);
    MotionIntegrator integ;
    integ.begin(2000, 16384);
    int16_t gyro[3] = {0, 0, 0};
    for (uint16_t i = 0; i < 6000; ++i) {
        const bool quietPhase = (i / 500) % 3 == 2;
        for (uint8_t j = 0; j < 3; ++j) {
            if (quietPhase) {
                gyro[j] = (int16_t)(bias[j] + (int16_t)(rnd() % 21) - 10);
            } else {
                int32_t v = (int32_t)gyro[j] + (int32_t)(rnd() % 4001) - 2000;
                if (v > 32767) v = 32767;
                if (v < -32768) v = -32768;
                gyro[j] = (int16_t)v;
            }
        }
        const int16_t sr = fxSinQ14(est.roll()), cr = fxCosQ14(est.roll());
        const int16_t spp = fxSinQ14(est.pitch()), cp = fxCosQ14(est.pitch());
        int16_t acc[3];
        acc[0] = (int16_t)(-spp + (int16_t)(rnd() % 201) - 100);
        acc[1] = (int16_t)(((int32_t)sr * cp >> 14) + (int16_t)(rnd() % 201) - 100);
        acc[2] = (int16_t)(((int32_t)cr * cp >> 14) + (int16_t)(rnd() % 201) - 100);
        int32_t lin[3] = {(int32_t)(rnd() % 401) - 200, (int32_t)(rnd() % 401) - 200,
                          (int32_t)(rnd() % 401) - 200};
        if ((rnd() & 127) == 0) lin[(uint8_t)(rnd() % 3)] += 20000;
        const uint8_t fe = est.update(acc, gyro, (i % 211) ? lin : nullptr);
        const uint8_t fi = integ.update(lin, est.yaw(), (fe & EST_STILL) != 0);
        outC('e');
        sp((int32_t)est.roll32());
        sp((int32_t)est.pitch32());
        sp((int32_t)est.yaw32());
        sp(fe);
        sp(est.gyroBias_q8(0));
        sp(integ.velocity_um_s(0));
        sp(integ.position_um(1));
        sp(integ.accelWorld(2));
        sp(fi);
        outC('\n');
    }
    // Other settings, so that every per-sample form of the gains runs: the
    // integrator from 125 us to 256 ms (velocity shifts 9..19, position
    // shifts 17..28, inputs beyond int16), the estimator with a rate gain
    // above 1 (256 ms at 16.4 LSB per deg/s), the shortest tau (10 ms at
    // 125 us), +-16 g, +-8 g, and both correction phases near the gimbal
    // point.
    static const uint32_t kPeriods[5] = {125, 1000, 4000, 65536, 256000};
    static const uint16_t kLsb[5] = {16384, 2048, 8192, 4096, 2048};
    for (uint8_t c = 0; c < 5; ++c) {
        MotionIntegrator m;
        m.begin(kPeriods[c], kLsb[c]);
        for (uint16_t i = 0; i < 200; ++i) {
            int32_t lin[3] = {(int32_t)(rnd() % 8001) - 4000, (int32_t)(rnd() % 8001) - 4000,
                              (int32_t)(rnd() % 8001) - 4000};
            if ((rnd() & 63) == 0) {
                const uint8_t k = (uint8_t)(rnd() % 3);   // one call per statement: a fixed order
                lin[k] = (int32_t)rnd();
            }
            const uint8_t f = m.update(lin, (bangle_t)rnd(), (rnd() & 31) == 0);
            outC('i');
            for (uint8_t j = 0; j < 3; ++j) {
                sp(m.velocity_um_s(j));
                sp(m.position_um(j));
                sp(m.accelWorld(j));
            }
            sp(f);
            outC('\n');
        }
    }
    // The special cases of the AVR's assembly step: a rate gain shift of 8
    // (c = 0, 4; c = 4 at full-scale rates, so that the increments
    // saturate), a roll-error gain shift of 15 (c = 1, 2) and 16 (c = 3:
    // +-8 g at 1 kHz).
    for (uint8_t c = 0; c < 5; ++c) {
        EstimatorSettings s2;
        s2.samplePeriod_us = (c == 0 || c == 4) ? 256000UL : (c == 1 ? 125UL : 1000UL);
        s2.gyroLsbPerDps_x10 = (c == 0 || c == 4) ? 164 : 1310;
        s2.accelLsbPerG = c == 2 ? 2048 : (c == 3 ? 4096 : 16384);
        s2.timeConstant_ms = (c == 0 || c == 4) ? 60000 : (c == 1 ? 10 : 500);
        AngleEstimator e2;
        outC('s');
        sp((int32_t)e2.begin(s2));
        outC('\n');
        for (uint16_t i = 0; i < 300; ++i) {
            int16_t g2[3], a2[3];
            for (uint8_t j = 0; j < 3; ++j) g2[j] = (int16_t)((int16_t)rnd() >> (c == 0 ? 6 : (c == 4 ? 0 : 2)));
            // Near the gimbal point now and then: pitch close to +-90 deg.
            const int16_t one = (int16_t)s2.accelLsbPerG;
            if ((i / 50) & 1) {
                a2[0] = (int16_t)(((i & 64) ? one : -one) + (int16_t)(rnd() % 41) - 20);
                a2[1] = (int16_t)((int16_t)(rnd() % 401) - 200);
                a2[2] = (int16_t)((int16_t)(rnd() % 401) - 200);
            } else {
                a2[0] = (int16_t)((int16_t)(rnd() % 2001) - 1000);
                a2[1] = (int16_t)((int16_t)(rnd() % 2001) - 1000);
                a2[2] = (int16_t)(one + (int16_t)(rnd() % 201) - 100);
            }
            if (i % 50 == 1) e2.reset();   // the next sample takes the accelerometer's tilt
            const uint8_t fe = e2.update(a2, g2, nullptr);
            outC('x');
            sp((int32_t)e2.roll32());
            sp((int32_t)e2.pitch32());
            sp((int32_t)e2.yaw32());
            sp(fe);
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
