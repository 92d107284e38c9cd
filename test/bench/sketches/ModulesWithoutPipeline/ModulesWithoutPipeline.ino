// The library's per-sample modules without the pipeline class: the driver
// (interrupt-driven burst reads), the angle estimator, the exact levelling
// from its sines and cosines and the integrator, wired by hand, printing
// roll as MinimalPipeline does. No calibration, no fault detection or
// recovery, no held results, no unit conversions. Against MinimalPipeline,
// it tells what the pipeline class itself costs (`make bench`:
// flash_modules_bytes, ram_modules_bytes).
#include <MPU6050Gravity.h>

MPU6050Device mpu;
MPU6050_DATA_READY_ISR(mpu)
AngleEstimator estimator;
MotionIntegrator integrator;
GcResult levelled;
bool haveLinear;

void setup()
{
    Serial.begin(115200);
    Mpu6050Config config;
    config.sampleRateDivider = 0;   // 1 kHz with the DLPF on
    config.dlpf = 1;
    if (mpu.begin(config) != MpuStatus::Ok) return;
    EstimatorSettings settings;
    settings.samplePeriod_us = mpu.samplePeriod_us();
    estimator.begin(settings);
    integrator.begin(settings.samplePeriod_us, 16384);
    mpu.enableDataReadyInterrupt(MpuIntMode::AutoRead);
}

void loop()
{
    Mpu6050Raw raw = Mpu6050Raw();   // pollSample() fills it when Ok
    if (mpu.pollSample(raw) != MpuStatus::Ok) return;
    const int16_t accel[3] = {raw.ax, raw.ay, raw.az};
    const int16_t gyro[3] = {raw.gx, raw.gy, raw.gz};
    estimator.update(accel, gyro, haveLinear ? &levelled.linear.x : nullptr);
    gcCompensateTilt(levelled, raw.ax, raw.ay, raw.az, estimator.tilt(), 16384);
    haveLinear = true;
    integrator.update(&levelled.linear.x, estimator.yaw(), estimator.still());
    Serial.println(estimator.roll_cdeg());
}
