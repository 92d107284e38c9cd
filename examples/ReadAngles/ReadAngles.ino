// ReadAngles: roll, pitch and yaw of an MPU-6050 in degrees, 10 times a second.
//
// Wiring (UNO/Nano): VCC 5V (or 3.3V, per your breakout), GND, SDA A4, SCL A5,
// INT pin 2. Mega: SDA 20, SCL 21, INT pin 2. Leonardo, Micro: SDA 2, SCL 3,
// INT pin 7. Keep the sensor still and flat for the first second: begin()
// calibrates the gyro and accelerometer at rest.
//
// Output (Serial Monitor at 115200 baud), one line every 100 ms:
//   roll_deg=30.02 pitch_deg=-0.15 yaw_deg=0.00
// Roll covers +-180 deg, pitch +-90 deg; yaw is relative to the heading at
// start-up (the MPU-6050 has no magnetometer, so it drifts slowly).
#include <MPU6050Gravity.h>

MPU6050Gravity imu;
static uint32_t lastPrint_ms;   // millis() of the last line

// Centi-degrees as degrees with two decimals, sign included (-0.05 too).
static void printCentiDeg(int32_t cdeg)
{
    if (cdeg < 0) {
        Serial.print('-');
        cdeg = -cdeg;
    }
    Serial.print(cdeg / 100);
    Serial.print('.');
    const uint8_t frac = (uint8_t)(cdeg % 100);
    if (frac < 10) Serial.print('0');
    Serial.print(frac);
}

// What to check for each way begin() can fail.
static void explain(MpuStatus st)
{
    Serial.print(F("begin failed: "));
    Serial.println((const __FlashStringHelper *)mpuStatusName(st));
    switch (st) {
    case MpuStatus::NoAck:
        Serial.println(F("  nothing answered at 0x68: check VCC, GND, SDA/SCL wiring and pull-ups;"));
        Serial.println(F("  AD0 high moves the part to 0x69 (PipelineConfig.sensor.address)."));
        break;
    case MpuStatus::BadWhoAmI:
    {
        const uint8_t id = imu.device().whoAmI();
        Serial.print(F("  WHO_AM_I read 0x"));
        Serial.print(id, HEX);
        Serial.println(F(", not 0x68 (genuine MPU-6050)."));
        if (id == 0x70 || id == 0x72 || id == 0x98) {
            // A known clone: begin(config) with config.sensor.acceptIds set.
            Serial.print(F("  a known clone: set PipelineConfig.sensor.acceptIds = MPU6050_ACCEPT_ID_0x"));
            Serial.println(id, HEX);
        } else {
            Serial.println(F("  not a known clone ID: check the part number and the address."));
        }
        break;
    }
    case MpuStatus::Moved:
        Serial.println(F("  the sensor turned during the start-up calibration: keep it still."));
        break;
    case MpuStatus::Timeout:
    case MpuStatus::BusError:
    case MpuStatus::DataNack:
        Serial.println(F("  the bus misbehaved: check wiring, cable length and pull-ups (2.2-10 kOhm)."));
        break;
    default:
        Serial.println(F("  keep the sensor still during start-up and check the wiring."));
        break;
    }
}

void setup()
{
    Serial.begin(115200);
    while (!Serial && millis() < 3000) {}   // Leonardo, Micro: wait for the USB port (not on a UNO)
    MpuStatus st;
    // Retry once a second, so fixing a loose wire needs no reset.
    while ((st = imu.begin()) != MpuStatus::Ok) {
        explain(st);
        delay(1000);
    }
    Serial.println(F("MPU6050Gravity ready"));
    // Tilted at start (not flat, on a side or on an end): no accelerometer
    // offset was taken; the angles are still right, within about 3 deg.
    if (imu.calibrationUp() == MpuAxis::None) {
        Serial.println(F("note: tilted at start, accelerometer offset not calibrated"));
    }
    lastPrint_ms = millis();   // begin() took a while: count from now
}

void loop()
{
    // Call update() as often as possible: a sample every 1 or 2 ms. With
    // nothing to do, sleep (idle mode) until there is: the next sample,
    // or millis()'s timer, which wakes the loop every millisecond.
    if (!imu.update()) imu.sleepIdle();

    if (millis() - lastPrint_ms >= 100) {
        lastPrint_ms += 100;
        const MotionResult &r = imu.result();
        Serial.print(F("roll_deg="));
        printCentiDeg(r.roll_cdeg);
        Serial.print(F(" pitch_deg="));
        printCentiDeg(r.pitch_cdeg);
        Serial.print(F(" yaw_deg="));
        printCentiDeg(r.yaw_cdeg);
        Serial.println();
    }
}
