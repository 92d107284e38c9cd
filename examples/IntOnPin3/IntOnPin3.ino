// IntOnPin3: the MPU-6050's INT wire on Arduino pin 3 instead of pin 2 (when
// pin 2 is wired to something else, used as a plain pin: MPU6050Gravity still
// defines pin 2's interrupt handler, so no other code can take INT0 here).
//
// Wiring (UNO/Nano): VCC, GND, SDA A4, SCL A5, INT pin 3 (INT1). Mega: SDA
// 20, SCL 21, INT pin 3 (INT5). Two things select the pin, and both are
// needed: cfg.sensor.intPin = 3, and the pin's interrupt handler, defined
// once at file scope by MPU6050_DATA_READY_ISR_PIN3. Without the handler
// begin() returns NoHandler (an armed interrupt without one would reset the
// board at its first edge). A sketch that also uses attachInterrupt()
// cannot define the handler (the core's handlers take every external
// interrupt vector): it hands the pin over instead, as WithAttachInterrupt
// shows for pin 2.
//
// Output (Serial Monitor at 115200 baud), one line every 100 ms:
//   roll_cdeg=3002 pitch_cdeg=-15 flags=0x0
// (centi-degrees; flags are the MG_* bits of the result: 0x800, MG_NO_INT,
// says the pulse does not arrive on pin 3 and samples are polled instead).
#include <MPU6050Gravity.h>

MPU6050Gravity imu;
MPU6050_DATA_READY_ISR_PIN3(imu.device())

static uint32_t lastPrint_ms;

void setup()
{
    Serial.begin(115200);
    PipelineConfig cfg;
    cfg.sensor.intPin = 3;
    MpuStatus st;
    while ((st = imu.begin(cfg)) != MpuStatus::Ok) {
        Serial.print(F("begin failed: "));
        Serial.println((const __FlashStringHelper *)mpuStatusName(st));
        delay(1000);
    }
    Serial.println(F("MPU6050Gravity ready, INT on pin 3"));
    lastPrint_ms = millis();
}

void loop()
{
    if (!imu.update()) imu.sleepIdle();
    if (millis() - lastPrint_ms >= 100) {
        lastPrint_ms += 100;
        const MotionResult &r = imu.result();
        Serial.print(F("roll_cdeg="));
        Serial.print(r.roll_cdeg);
        Serial.print(F(" pitch_cdeg="));
        Serial.print(r.pitch_cdeg);
        Serial.print(F(" flags=0x"));
        Serial.println(r.flags, HEX);
    }
}
