// Cycle benchmark of the angle estimator and the integrator on the
// ATmega328P (build/mpusim --markers; protocol in test/bench/bench.py): for
// every stage "stage ID NAME" on the UART, then fw_mark(ID) / fw_mark(0)
// around each measured call; "empty" measures the bracket itself.
//
// Inputs: a PRNG-driven attitude that wanders (rates up to about +-200
// deg/s, so the kinematics, the wrap of pitch and the accelerometer
// correction all run), accelerometer readings near 1 g with noise and, one
// sample in 256, a linear acceleration that trips the rejection; then
// (estimate_still) the sensor at rest, where the bias is tracked. Drawn
// outside the brackets; results go to a volatile sink.
#include <math.h>
#include "fw_bench.h"
#include "fw_support.h"
#include "mpu6050gravity/estimator.h"
#include "mpu6050gravity/integrator.h"

static const uint16_t kRuns = 1000;

static FwRng g_rng = {0x9E3779B9UL};
static uint32_t rnd() { return g_rng.next(); }
static int16_t rndIn(int16_t span) { return g_rng.in(span); }

static volatile int32_t g_sink;
static volatile float g_fsink;


// The filter as peers write it for the AVR, in avr-libc float: angles from
// atan2 of the accelerometer, gyro integrated per axis, blended with the
// same gain. The baseline for "estimate".
struct FloatFilter {
    float roll, pitch, yaw;
};
static void __attribute__((noinline)) floatFilter(FloatFilter &f, const int16_t a[3],
                                                  const int16_t g[3])
{
    const float dt = 0.002f, k = 0.004f, toRad = 0.0174532925f / 131.0f;
    const float ar = atan2((float)a[1], (float)a[2]);
    const float ap = atan2(-(float)a[0], sqrt((float)a[1] * a[1] + (float)a[2] * a[2]));
    f.roll = (1 - k) * (f.roll + g[0] * toRad * dt) + k * ar;
    f.pitch = (1 - k) * (f.pitch + g[1] * toRad * dt) + k * ap;
    f.yaw += g[2] * toRad * dt;
}

// The whole per-sample pipeline as peers write it in float: the filter
// above, then (28)-(30) in tan form with alpha = roll, beta = -pitch,
// mu = 0, gravity removed from z_sum, and velocity and position integrated.
// The baseline for "pipeline" (test/firmware/bench_pipeline.cpp).
struct FloatPipeline {
    FloatFilter f;
    float v[3], x[3];
};
static void __attribute__((noinline)) floatPipeline(FloatPipeline &p, const int16_t a[3],
                                                    const int16_t g[3])
{
    floatFilter(p.f, a, g);
    const float ax = a[0] / 16384.0f, ay = a[1] / 16384.0f, az = a[2] / 16384.0f;
    const float ta = tan(p.f.roll), tb = tan(-p.f.pitch);
    const float dx = sqrt(1.0f + tb * tb), dy = sqrt(1.0f + ta * ta);
    const float dz = sqrt(tb * tb + ta * ta + 1.0f);
    const float lin[3] = {ax / dx - tb * az / dz, ay / dy - ta * az / dz,
                          tb * ax / dx + ta * ay / dy + az / dz - 1.0f};
    const float dt = 0.002f;
    for (uint8_t i = 0; i < 3; ++i) {
        p.v[i] += lin[i] * 9.80665f * dt;
        p.x[i] += p.v[i] * dt;
    }
}

enum : uint8_t { S_EMPTY = 1, S_ESTIMATE, S_INTEGRATE, S_ESTIMATE_FLOAT, S_PIPELINE_FLOAT, S_ESTIMATE_STILL };

int main()
{
    fw_uart_begin(1000000);
    fw_bench_stage(S_EMPTY, PSTR("empty"));
    fw_bench_stage(S_ESTIMATE, PSTR("estimate"));
    fw_bench_stage(S_INTEGRATE, PSTR("integrate"));
    fw_bench_stage(S_ESTIMATE_FLOAT, PSTR("estimate_float"));
    fw_bench_stage(S_PIPELINE_FLOAT, PSTR("pipeline_float"));
    fw_bench_stage(S_ESTIMATE_STILL, PSTR("estimate_still"));

    EstimatorSettings es;
    es.samplePeriod_us = 2000;
    AngleEstimator est;
    est.begin(es);
    MotionIntegrator integ;
    integ.begin(2000, 16384);
    FloatFilter ff = {0, 0, 0};
    FloatPipeline fp = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    const int16_t flat[3] = {0, 0, 16384}, none[3] = {0, 0, 0};
    est.update(flat, none, nullptr);   // leaves EST_INITIALISING

    int16_t gyro[3] = {0, 0, 0};
    for (uint16_t i = 0; i < kRuns; ++i) {
        fw_mark(S_EMPTY);
        fw_mark(0);

        // Wandering rates (counts at 131 LSB per deg/s: +-26200 = +-200 deg/s).
        for (uint8_t j = 0; j < 3; ++j) {
            int32_t v = (int32_t)gyro[j] + rndIn(3000);
            if (v > 26200) v = 26200;
            if (v < -26200) v = -26200;
            gyro[j] = (int16_t)v;
        }
        // Gravity in the estimate's frame, plus noise, plus a push 1 in 4.
        const int16_t sr = fxSinQ14(est.roll()), cr = fxCosQ14(est.roll());
        const int16_t sp = fxSinQ14(est.pitch()), cp = fxCosQ14(est.pitch());
        int16_t acc[3];
        acc[0] = (int16_t)(-sp + rndIn(100));
        acc[1] = (int16_t)(((int32_t)sr * cp >> 14) + rndIn(100));
        acc[2] = (int16_t)(((int32_t)cr * cp >> 14) + rndIn(100));
        int32_t lin[3] = {rndIn(300), rndIn(300), rndIn(300)};
        // A push now and then: the rejection holds 100 samples after it,
        // so about a third of the samples run without the accelerometer.
        if ((rnd() & 255) == 0) lin[0] += 4000;

        fw_mark(S_ESTIMATE);
        const uint8_t fl = est.update(acc, gyro, lin);
        fw_mark(0);
        g_sink = fl;

        fw_mark(S_INTEGRATE);
        const uint8_t fi = integ.update(lin, est.yaw(), (fl & EST_STILL) != 0);
        fw_mark(0);
        g_sink = fi;

        fw_mark(S_ESTIMATE_FLOAT);
        floatFilter(ff, acc, gyro);
        fw_mark(0);
        g_fsink = ff.roll + ff.pitch;

        fw_mark(S_PIPELINE_FLOAT);
        floatPipeline(fp, acc, gyro);
        fw_mark(0);
        g_fsink = fp.x[0];
    }
    // At rest: gyro noise of a few counts, gravity with accelerometer noise,
    // a small linear acceleration. After the stillness time (80 ms) every
    // sample also tracks the gyro bias: the estimator's other worst case.
    est.reset();
    est.update(flat, none, nullptr);
    for (uint16_t i = 0; i < kRuns; ++i) {
        const int16_t g2[3] = {rndIn(20), rndIn(20), rndIn(20)};
        const int16_t a2[3] = {rndIn(50), rndIn(50), (int16_t)(16384 + rndIn(50))};
        const int32_t lin2[3] = {rndIn(100), rndIn(100), rndIn(100)};
        fw_mark(S_EMPTY);
        fw_mark(0);
        fw_mark(S_ESTIMATE_STILL);
        const uint8_t fl = est.update(a2, g2, lin2);
        fw_mark(0);
        g_sink = fl;
    }
    fw_stop();
}
