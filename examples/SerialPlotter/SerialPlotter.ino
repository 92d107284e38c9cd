// SerialPlotter: roll, pitch and the gravity-free acceleration for the
// Arduino IDE's Serial Plotter (Tools > Serial Plotter, 115200 baud).
//
// One line every 40 ms (25 Hz) of label:value pairs separated by spaces:
//   roll_deg:12.50 pitch_deg:-3.25 lin_x_mg:4 lin_y_mg:-2 lin_z_mg:1
// Angles in degrees, acceleration without gravity in mg (world axes, Z up).
// Tilt the sensor slowly: the angles follow and lin_* stays near 0; shake
// it: lin_* shows the shake and the angles stay put.
#include <MPU6050Gravity.h>

MPU6050Gravity imu;
static uint32_t last_ms;   // millis() of the last line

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

void setup()
{
    Serial.begin(115200);
    while (!Serial && millis() < 3000) {}   // Leonardo, Micro: wait for the USB port (not on a UNO)
    MpuStatus st;
    while ((st = imu.begin()) != MpuStatus::Ok) {
        // Not a label:value line, so the plotter shows nothing for it; the
        // Serial Monitor shows the reason.
        Serial.print(F("begin failed: "));
        Serial.println((const __FlashStringHelper *)mpuStatusName(st));
        delay(1000);
    }
    last_ms = millis();   // begin() took a while: count from now
}

void loop()
{
    imu.update();

    if (millis() - last_ms >= 40) {
        last_ms += 40;
        const MotionResult &r = imu.result();
        Serial.print(F("roll_deg:"));
        printCentiDeg(r.roll_cdeg);
        Serial.print(F(" pitch_deg:"));
        printCentiDeg(r.pitch_cdeg);
        Serial.print(F(" lin_x_mg:"));
        Serial.print(r.linX_mg);
        Serial.print(F(" lin_y_mg:"));
        Serial.print(r.linY_mg);
        Serial.print(F(" lin_z_mg:"));
        Serial.println(r.linZ_mg);
    }
}
