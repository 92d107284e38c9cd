// Cycle benchmark of the fixed-point math and the gravity compensation on the
// ATmega328P, run in build/mpusim --markers (see test/bench/bench.py).
//
// Marker protocol: for every stage the firmware prints "stage ID NAME" on the
// UART, then brackets each measured call with fw_mark(ID) before and
// fw_mark(0) after. Stage 1 ("empty") brackets nothing: its cost is the
// bracket itself, which bench.py subtracts from every other stage.
// Inputs come from a xorshift32 PRNG, drawn outside the brackets, and every
// result goes to a volatile sink, so the compiler can neither fold nor drop
// the work.
#include <math.h>
#include "fw_bench.h"
#include "fw_support.h"
#include "mpu6050gravity/compensation.h"
#include "mpu6050gravity/fixed_point.h"

static const uint16_t kRuns = 1000;

static FwRng g_rng = {0x2545F491UL};
static uint32_t rnd() { return g_rng.next(); }
static int16_t rnd16() { return (int16_t)(uint16_t)(rnd() >> 16); }
// Uniform-ish angle in [-GC_ANGLE_LIMIT, GC_ANGLE_LIMIT] (85 deg).
static bangle_t rndAngle85()
{
    return (bangle_t)((int32_t)(rnd() % (2UL * GC_ANGLE_LIMIT + 1)) - GC_ANGLE_LIMIT);
}

static volatile int32_t g_sink;
static volatile float g_fsink;


// The baseline a user would write: (28)-(30) in tan form with avr-libc float.
// Not inlined, so the marker writes bracket exactly one call.
static void __attribute__((noinline)) paperFloat(int16_t ax, int16_t ay, int16_t az, float a,
                                                 float b, float m, float out[3])
{
    const float ta = tan(a), tb = tan(b), tm = tan(m);
    const float Dx = sqrt(1.0f + tm * tm + tb * tb);
    const float Dy = sqrt(tm * tm + 1.0f + ta * ta);
    const float Dz = sqrt(tb * tb + ta * ta + 1.0f);
    const float x = ax / Dx, y = ay / Dy, z = az / Dz;
    out[0] = x - tm * y - tb * z;
    out[1] = -tm * x + y - ta * z;
    out[2] = tb * x + ta * y + z;
}

enum : uint8_t {
    S_EMPTY = 1,
    S_PAPER,
    S_PAPER_MU0,
    S_EXACT,
    S_PAPER_FLOAT,
    S_MATRIX_PAPER,
    S_MATRIX_PAPER_MU0,
    S_MATRIX_EXACT,
    S_APPLY,
    S_SINCOS,
    S_RSQRT,
    S_ATAN2,
    S_LINEAR_BODY,
    S_TILT,
};

int main()
{
    fw_uart_begin(1000000);
    fw_bench_stage(S_EMPTY, PSTR("empty"));
    fw_bench_stage(S_PAPER, PSTR("compensate_paper"));
    fw_bench_stage(S_PAPER_MU0, PSTR("compensate_paper_mu0"));
    fw_bench_stage(S_EXACT, PSTR("compensate_exact"));
    fw_bench_stage(S_PAPER_FLOAT, PSTR("compensate_paper_float"));
    fw_bench_stage(S_MATRIX_PAPER, PSTR("matrix_paper"));
    fw_bench_stage(S_MATRIX_PAPER_MU0, PSTR("matrix_paper_mu0"));
    fw_bench_stage(S_MATRIX_EXACT, PSTR("matrix_exact"));
    fw_bench_stage(S_APPLY, PSTR("apply"));
    fw_bench_stage(S_SINCOS, PSTR("fx_sincos"));
    fw_bench_stage(S_RSQRT, PSTR("fx_rsqrt"));
    fw_bench_stage(S_ATAN2, PSTR("fx_atan2"));
    fw_bench_stage(S_LINEAR_BODY, PSTR("linear_body"));
    fw_bench_stage(S_TILT, PSTR("compensate_tilt"));

    GcResult res;
    GcMatrix mat;
    for (uint16_t i = 0; i < kRuns; ++i) {
        fw_mark(S_EMPTY);
        fw_mark(0);
    }
    for (uint16_t i = 0; i < kRuns; ++i) {
        const int16_t ax = rnd16(), ay = rnd16(), az = rnd16();
        const bangle_t a = rndAngle85(), b = rndAngle85();
        bangle_t m = rndAngle85();
        if (m == 0) m = 1;   // this stage is the general (mu != 0) path
        fw_mark(S_PAPER);
        gcCompensate(res, GcMode::Paper, ax, ay, az, a, b, m, 16384);
        fw_mark(0);
        g_sink = res.linear.z;
    }
    for (uint16_t i = 0; i < kRuns; ++i) {
        const int16_t ax = rnd16(), ay = rnd16(), az = rnd16();
        const bangle_t a = rndAngle85(), b = rndAngle85();
        fw_mark(S_PAPER_MU0);
        gcCompensate(res, GcMode::Paper, ax, ay, az, a, b, 0, 16384);
        fw_mark(0);
        g_sink = res.linear.z;
    }
    for (uint16_t i = 0; i < kRuns; ++i) {
        const int16_t ax = rnd16(), ay = rnd16(), az = rnd16();
        const bangle_t roll = rnd16(), beta = (bangle_t)(rnd16() / 2);   // pitch +-90
        fw_mark(S_EXACT);
        gcCompensate(res, GcMode::Exact, ax, ay, az, roll, beta, 0, 16384);
        fw_mark(0);
        g_sink = res.linear.z;
    }
    for (uint16_t i = 0; i < kRuns; ++i) {
        const int16_t ax = rnd16(), ay = rnd16(), az = rnd16();
        // Angles in radians as a float user would hold them (+-85 deg).
        const float k = 6.2831853f / 65536.0f;
        const float a = rndAngle85() * k, b = rndAngle85() * k, m = rndAngle85() * k;
        float out[3];
        fw_mark(S_PAPER_FLOAT);
        paperFloat(ax, ay, az, a, b, m, out);
        fw_mark(0);
        g_fsink = out[2];
    }
    for (uint16_t i = 0; i < kRuns; ++i) {
        const bangle_t a = rndAngle85(), b = rndAngle85();
        bangle_t m = rndAngle85();
        if (m == 0) m = 1;
        fw_mark(S_MATRIX_PAPER);
        gcComputeMatrix(mat, GcMode::Paper, a, b, m);
        fw_mark(0);
        g_sink = mat.m[1][2];
    }
    for (uint16_t i = 0; i < kRuns; ++i) {
        const bangle_t a = rndAngle85(), b = rndAngle85();
        fw_mark(S_MATRIX_PAPER_MU0);
        gcComputeMatrixMu0(mat, a, b);
        fw_mark(0);
        g_sink = mat.m[1][2];
    }
    for (uint16_t i = 0; i < kRuns; ++i) {
        const bangle_t a = rnd16(), b = rnd16();
        fw_mark(S_MATRIX_EXACT);
        gcComputeMatrix(mat, GcMode::Exact, a, b, 0);
        fw_mark(0);
        g_sink = mat.m[1][2];
    }
    for (uint16_t i = 0; i < kRuns; ++i) {
        const int16_t ax = rnd16(), ay = rnd16(), az = rnd16();
        GcVector s;
        fw_mark(S_APPLY);
        gcApply(mat, ax, ay, az, s);
        fw_mark(0);
        g_sink = s.z;
        if ((i & 15) == 0) gcComputeMatrix(mat, GcMode::Paper, rndAngle85(), rndAngle85(), rndAngle85());
    }
    for (uint16_t i = 0; i < kRuns; ++i) {
        const bangle_t a = rnd16();
        q15l_t s, c;
        fw_mark(S_SINCOS);
        fxSinCosQ15(a, s, c);
        fw_mark(0);
        g_sink = s + c;
    }
    for (uint16_t i = 0; i < kRuns; ++i) {
        const uint32_t x = rnd() | 1;
        int8_t sh;
        fw_mark(S_RSQRT);
        const uint16_t y = fxRsqrt(x, sh);
        fw_mark(0);
        g_sink = y + sh;
    }
    for (uint16_t i = 0; i < kRuns; ++i) {
        const int32_t y = rnd16(), x = rnd16();
        fw_mark(S_ATAN2);
        const bangle_t t = fxAtan2(y, x);
        fw_mark(0);
        g_sink = t;
    }
    for (uint16_t i = 0; i < kRuns; ++i) {
        const int16_t ax = rnd16(), ay = rnd16(), az = rnd16();
        const bangle_t roll = rnd16(), beta = (bangle_t)(rnd16() / 2);   // pitch +-90
        GcVector v;
        fw_mark(S_LINEAR_BODY);
        gcLinearBody(ax, ay, az, roll, beta, 16384, v);
        fw_mark(0);
        g_sink = v.z;
    }
    // Exact mode from the sines and cosines (as the pipeline has them from
    // the estimator), any roll, pitch +-90 deg.
    for (uint16_t i = 0; i < kRuns; ++i) {
        const int16_t ax = rnd16(), ay = rnd16(), az = rnd16();
        const bangle_t roll = rnd16(), pitch = (bangle_t)(rnd16() / 2);
        const FxTilt t = {fxSinQ14(roll), fxCosQ14(roll), fxSinQ14(pitch), fxCosQ14(pitch)};
        GcResult res;
        fw_mark(S_TILT);
        gcCompensateTilt(res, ax, ay, az, t, 16384);
        fw_mark(0);
        g_sink = res.linear.z;
    }
    fw_puts_P(PSTR("done\n"));
    fw_stop();
}
