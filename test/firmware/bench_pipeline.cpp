// Cycle benchmark of the whole per-sample pipeline (MPU6050Gravity::
// processSample: calibration, estimator, compensation, integrator) on the
// ATmega328P in build/mpusim --markers (protocol in test/bench/bench.py).
//
// begin() runs against the simulator's MPU-6050 (probe, configuration,
// calibration); then the data-ready interrupt is switched off so that no
// interrupt lands inside a bracket, and 1,000 samples of a wandering
// attitude (rates up to about 200 deg/s, noise, an occasional push) are
// processed in each mode; in exact mode each result() after its sample is
// timed too (stage result: the conversion to units).
#include <avr/interrupt.h>

#include "MPU6050Gravity.h"
#include "fw_bench.h"
#include "fw_support.h"

static const uint16_t kRuns = 1000;

static FwRng g_rng = {0x1F123BB5UL};
static uint32_t rnd() { return g_rng.next(); }
static int16_t rndIn(int16_t span) { return g_rng.in(span); }

static volatile int32_t g_sink;
static MPU6050Gravity imu;


enum : uint8_t { S_EMPTY = 1, S_PIPELINE, S_PIPELINE_PAPER, S_RESULT };

static void run(uint8_t id)
{
    int16_t gyro[3] = {0, 0, 0};
    for (uint16_t i = 0; i < kRuns; ++i) {
        fw_mark(S_EMPTY);
        fw_mark(0);
        for (uint8_t j = 0; j < 3; ++j) {
            int32_t v = (int32_t)gyro[j] + rndIn(3000);
            if (v > 26200) v = 26200;
            if (v < -26200) v = -26200;
            gyro[j] = (int16_t)v;
        }
        const bangle_t r = imu.estimator().roll(), p = imu.estimator().pitch();
        const int16_t sr = fxSinQ14(r), cr = fxCosQ14(r), sp = fxSinQ14(p), cp = fxCosQ14(p);
        Mpu6050Raw s;
        s.ax = (int16_t)(-sp + rndIn(100) + ((rnd() & 255) == 0 ? 3000 : 0));
        s.ay = (int16_t)(((int32_t)sr * cp >> 14) + rndIn(100));
        s.az = (int16_t)(((int32_t)cr * cp >> 14) + rndIn(100));
        s.temp = -3000;
        s.gx = gyro[0];
        s.gy = gyro[1];
        s.gz = gyro[2];
        fw_mark(id);
        imu.processSample(s);
        fw_mark(0);
        g_sink = imu.compensation().linear.x;
        if (id == S_PIPELINE) {
            // What a sketch that reads each result pays on top.
            fw_mark(S_RESULT);
            const MotionResult &res = imu.result();
            fw_mark(0);
            g_sink = res.posX_mm + res.roll_cdeg;
        }
    }
}

int main()
{
    fw_uart_begin(1000000);
    sei();
    fw_bench_stage(S_EMPTY, PSTR("empty"));
    fw_bench_stage(S_PIPELINE, PSTR("pipeline"));
    fw_bench_stage(S_PIPELINE_PAPER, PSTR("pipeline_paper"));
    fw_bench_stage(S_RESULT, PSTR("result"));
    PipelineConfig cfg;
    cfg.calibrationSamples = 64;
    if (imu.begin(cfg) != MpuStatus::Ok) {
        fw_puts_P(PSTR("# begin failed\n"));
        fw_stop();
    }
    imu.device().disableDataReadyInterrupt();
    run(S_PIPELINE);
    cfg.mode = GcMode::Paper;
    if (imu.begin(cfg) != MpuStatus::Ok) {
        fw_puts_P(PSTR("# begin failed\n"));
        fw_stop();
    }
    imu.device().disableDataReadyInterrupt();
    run(S_PIPELINE_PAPER);
    fw_stop();
}
