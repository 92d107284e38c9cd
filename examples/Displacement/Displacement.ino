// Displacement: velocity and position from the gravity-free acceleration.
//
// Velocity (mm/s) and position (mm) are integrated in world axes (X, Y of
// the heading at start-up, Z up) from the moment motion is reset: right
// after start-up, and whenever you send 'r' over the Serial Monitor
// (115200 baud), e.g. after placing the sensor at a known point.
// One line every 100 ms:
//   t_ms=1200 vel_mm_s=120,-3,1 pos_mm=60,-1,0 still=0
// Integrated acceleration drifts: a bias of 1 mg is 10 mm/s after one
// second. The library zeroes the velocity while the sensor is still
// (still=1), which bounds the drift between moves; expect centimetres of
// error per metre moved, not millimetres.
#include <MPU6050Gravity.h>

MPU6050Gravity imu;
static uint32_t last_ms;   // millis() of the last line

static void printTriple(int32_t x, int32_t y, int32_t z)
{
    Serial.print(x);
    Serial.print(',');
    Serial.print(y);
    Serial.print(',');
    Serial.print(z);
}

void setup()
{
    Serial.begin(115200);
    while (!Serial && millis() < 3000) {}   // Leonardo, Micro: wait for the USB port (not on a UNO)
    MpuStatus st;
    while ((st = imu.begin()) != MpuStatus::Ok) {
        Serial.print(F("begin failed: "));
        Serial.println((const __FlashStringHelper *)mpuStatusName(st));
        delay(1000);
    }
    imu.resetMotion();   // start at the origin, at rest
    Serial.println(F("motion reset (send 'r' to reset again)"));
    last_ms = millis();   // begin() took a while: count from now
}

void loop()
{
    imu.update();

    if (Serial.available() > 0 && Serial.read() == 'r') {
        imu.resetMotion();
        Serial.println(F("motion reset"));
    }

    if (millis() - last_ms >= 100) {
        last_ms += 100;
        const MotionResult &r = imu.result();
        Serial.print(F("t_ms="));
        Serial.print(r.t_ms);
        Serial.print(F(" vel_mm_s="));
        printTriple(r.velX_mm_s, r.velY_mm_s, r.velZ_mm_s);
        Serial.print(F(" pos_mm="));
        printTriple(r.posX_mm, r.posY_mm, r.posZ_mm);
        Serial.print(F(" still="));
        Serial.println((r.flags & MG_STILL) ? 1 : 0);
    }
}
