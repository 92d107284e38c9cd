// WireAngles: angles and gravity-free acceleration with the MPU-6050 on
// Arduino's Wire, for a sketch whose other I2C parts (a display, an EEPROM,
// a clock) use Wire too.
//
// The pipeline class MPU6050Gravity cannot share a sketch with Wire: both
// take the TWI interrupt. Its per-sample modules can. This sketch polls
// MPU6050Wire (mpu6050gravity/wire_transport.h) for each new sample
// (INT_STATUS: no INT wire needed) and feeds them itself: the angle
// estimator, the exact levelling from the estimator's sines and cosines,
// and the integrator, at the part's default 100 samples a second. What it
// leaves out against MPU6050Gravity: the fault detection and recovery, the
// held results, the accelerometer calibration.
//
// Keep the sensor still for the first second (the gyro bias is measured).
// Prints 10 lines a second (Serial Monitor, 115200 baud):
//   roll_cdeg=3000 pitch_cdeg=0 yaw_cdeg=0 lin_mg=1,-2,0 still=1
// roll, pitch, yaw in hundredths of a degree (yaw relative to the start);
// lin_mg: the acceleration without gravity in level axes that turn with
// the sensor's heading (Z up), mg; still: the estimator sees the sensor at
// rest (the integrator then holds the velocity at zero).
#include <Wire.h>
#include <MPU6050Gravity.h>
#include <mpu6050gravity/wire_transport.h>

MPU6050Wire mpu;   // default configuration: +-2 g, +-250 deg/s, DLPF 3, 100 Hz
AngleEstimator estimator;
MotionIntegrator integrator;
GcResult levelled;        // the exact levelling of the last sample
bool haveLinear = false;  // levelled holds a sample (the estimator's rejection test uses it)

static const uint16_t LSB_PER_G = 16384;   // +-2 g (PS 6.2)
static const uint16_t BIAS_SAMPLES = 100;  // one second at 100 Hz

static void printStatus(const __FlashStringHelper *what, MpuStatus st)
{
    Serial.print(what);
    Serial.println((const __FlashStringHelper *)MPU6050Wire::statusName(st));
}

// The next sample, waiting for it (readSampleIfReady() returns NoData until
// the part has one). False on a bus error, printed.
static bool nextSample(Mpu6050Raw &s)
{
    for (;;) {
        const MpuStatus st = mpu.readSampleIfReady(s);
        if (st == MpuStatus::Ok) return true;
        if (st != MpuStatus::NoData) {
            printStatus(F("mpu read="), st);
            return false;
        }
    }
}

void setup()
{
    Serial.begin(115200);
    while (!Serial && millis() < 3000) {}   // Leonardo, Micro: wait for the USB port (not on a UNO)
    Wire.begin();
    Wire.setClock(400000);
    MpuStatus st;
    while ((st = mpu.begin()) != MpuStatus::Ok) {
        printStatus(F("mpu begin="), st);
        delay(1000);
    }
    EstimatorSettings settings;   // its defaults are the part's defaults (+-2 g, +-250 deg/s)
    settings.samplePeriod_us = mpu.samplePeriod_us();
    estimator.begin(settings);
    integrator.begin(settings.samplePeriod_us, LSB_PER_G);

    // At rest: the mean gyro reading is its bias, the mean accelerometer
    // reading the start attitude.
    int32_t sum[6] = {0, 0, 0, 0, 0, 0};
    for (uint16_t n = 0; n < BIAS_SAMPLES;) {
        Mpu6050Raw s;
        if (!nextSample(s)) continue;
        const int16_t v[6] = {s.ax, s.ay, s.az, s.gx, s.gy, s.gz};
        for (uint8_t i = 0; i < 6; ++i) sum[i] += v[i];
        ++n;
    }
    int16_t mean[6];
    for (uint8_t i = 0; i < 6; ++i) mean[i] = (int16_t)(sum[i] / (int32_t)BIAS_SAMPLES);
    estimator.setGyroBias(mean + 3);
    estimator.initFromAccel(mean[0], mean[1], mean[2]);
    Serial.println(F("ready"));
}

// counts -> mg, rounded
static int32_t mg(int32_t counts)
{
    const int32_t x = counts * 1000;
    return (x >= 0 ? x + LSB_PER_G / 2 : x - LSB_PER_G / 2) / LSB_PER_G;
}

void loop()
{
    static uint8_t n = 0;
    Mpu6050Raw s;
    if (!nextSample(s)) {
        delay(100);
        return;
    }
    const int16_t accel[3] = {s.ax, s.ay, s.az};
    const int16_t gyro[3] = {s.gx, s.gy, s.gz};
    estimator.update(accel, gyro, haveLinear ? &levelled.linear.x : nullptr);
    gcCompensateTilt(levelled, s.ax, s.ay, s.az, estimator.tilt(), LSB_PER_G);
    haveLinear = true;
    integrator.update(&levelled.linear.x, estimator.yaw(), estimator.still());
    if (++n < 10) return;
    n = 0;
    Serial.print(F("roll_cdeg="));
    Serial.print(estimator.roll_cdeg());
    Serial.print(F(" pitch_cdeg="));
    Serial.print(estimator.pitch_cdeg());
    Serial.print(F(" yaw_cdeg="));
    Serial.print(estimator.yaw_cdeg());
    Serial.print(F(" lin_mg="));
    Serial.print(mg(levelled.linear.x));
    Serial.print(',');
    Serial.print(mg(levelled.linear.y));
    Serial.print(',');
    Serial.print(mg(levelled.linear.z));
    Serial.print(F(" still="));
    Serial.println(estimator.still() ? 1 : 0);
}
