// TwoSensors: two MPU-6050s on one bus, e.g. one on each side of a joint.
//
// Wire AD0 of board A to GND (address 0x68) and AD0 of board B to VCC
// (0x69); SDA, SCL, VCC and GND of both together. No INT wire is needed:
// each board is polled for its new samples (INT_STATUS). Each gets its own
// angle estimator, fed at the boards' default 100 samples a second.
//
// Keep both still for the first second (their gyro biases are measured).
// Prints 10 lines a second (Serial Monitor, 115200 baud):
//   a_roll_cdeg=3000 a_pitch_cdeg=0 b_roll_cdeg=-2000 b_pitch_cdeg=1000 hinge_cdeg=5000
// roll and pitch of each board in hundredths of a degree; hinge_cdeg: roll
// of A minus roll of B, the angle of a hinge whose axis both boards' X axes
// lie along (a knee, an elbow, a lid), -18000..18000.
#include <MPU6050Gravity.h>

struct Board {
    const char *name;
    uint8_t address;
    MPU6050Device device;
    AngleEstimator estimator;
    GcResult levelled;    // the exact levelling of its last sample (the estimator's rejection test)
    bool haveLinear;
    Board(const char *n, uint8_t a) : name(n), address(a), device(), estimator(), levelled(), haveLinear(false) {}
};

Board boards[2] = {{"a", MPU6050_ADDRESS_AD0_LOW}, {"b", MPU6050_ADDRESS_AD0_HIGH}};

static const uint16_t LSB_PER_G = 16384;   // +-2 g (PS 6.2), the driver's default range
static const uint16_t BIAS_SAMPLES = 100;  // one second at 100 Hz

// Bring one board up; prints why not.
static bool start(Board &b)
{
    const MpuStatus st = b.device.begin(b.address);
    if (st == MpuStatus::Ok) return true;
    Serial.print(b.name);
    Serial.print(F(" begin="));
    Serial.print((const __FlashStringHelper *)mpuStatusName(st));
    Serial.print(F(" at 0x"));
    Serial.println(b.address, HEX);
    return false;
}

// One step of a board: true when it had a new sample (taken into its
// estimator).
static bool step(Board &b)
{
    Mpu6050Raw s;
    if (b.device.readSampleIfReady(s) != MpuStatus::Ok) return false;
    const int16_t accel[3] = {s.ax, s.ay, s.az};
    const int16_t gyro[3] = {s.gx, s.gy, s.gz};
    b.estimator.update(accel, gyro, b.haveLinear ? &b.levelled.linear.x : nullptr);
    gcCompensateTilt(b.levelled, s.ax, s.ay, s.az, b.estimator.tilt(), LSB_PER_G);
    b.haveLinear = true;
    return true;
}

void setup()
{
    Serial.begin(115200);
    while (!Serial && millis() < 3000) {}   // Leonardo, Micro: wait for the USB port (not on a UNO)
    for (;;) {
        const bool a = start(boards[0]);
        const bool b = start(boards[1]);
        if (a && b) break;
        delay(1000);
    }
    // At rest: each board's mean gyro reading is its bias, its mean
    // accelerometer reading its start attitude.
    for (uint8_t k = 0; k < 2; ++k) {
        Board &b = boards[k];
        EstimatorSettings settings;   // its defaults are the part's (+-2 g, +-250 deg/s)
        settings.samplePeriod_us = b.device.samplePeriod_us();
        b.estimator.begin(settings);
        Mpu6050Calibration cal = Mpu6050Calibration();
        MpuStatus st;
        // Moved (the board turned meanwhile) or a bus error: say so, again.
        while ((st = b.device.calibrate(BIAS_SAMPLES, cal)) != MpuStatus::Ok) {
            Serial.print(b.name);
            Serial.print(F(": calibration failed: "));
            Serial.println((const __FlashStringHelper *)mpuStatusName(st));
            delay(500);
        }
        b.estimator.setGyroBias(cal.gyroBias);
        // calibrate() took the mean minus 1 g on Z as the accelerometer
        // offset: mean = offset + (0, 0, 1 g).
        b.estimator.initFromAccel(cal.accelOffset[0], cal.accelOffset[1], (int16_t)(cal.accelOffset[2] + LSB_PER_G));
    }
    Serial.println(F("ready"));
}

void loop()
{
    static uint8_t n = 0;
    step(boards[1]);
    if (!step(boards[0]) || ++n < 10) return;   // board A's samples pace the lines
    n = 0;
    const int16_t hinge = (int16_t)fxAngleToCentideg(
        (bangle_t)((uint16_t)boards[0].estimator.roll() - (uint16_t)boards[1].estimator.roll()));
    for (uint8_t k = 0; k < 2; ++k) {
        Serial.print(boards[k].name);
        Serial.print(F("_roll_cdeg="));
        Serial.print(boards[k].estimator.roll_cdeg());
        Serial.print(' ');
        Serial.print(boards[k].name);
        Serial.print(F("_pitch_cdeg="));
        Serial.print(boards[k].estimator.pitch_cdeg());
        Serial.print(' ');
    }
    Serial.print(F("hinge_cdeg="));
    Serial.println(hinge);
}
