// WithAttachInterrupt: MPU6050Gravity in a sketch that uses attachInterrupt()
// for something else too (here a wheel encoder or a button on pin 3).
//
// attachInterrupt() brings in the Arduino core's handlers, which take every
// external interrupt vector (pins 2 and 3 on the UNO) at once. The library
// defines pin 2's handler itself unless told not to, and two handlers for
// one vector do not link ("multiple definition of `__vector_1'"). So:
//   1. #define MPU6050_ATTACH_INTERRUPT before including the library: it
//      then defines no external-interrupt handler;
//   2. give the INT wire's pin to the library through attachInterrupt():
//      attachInterrupt(digitalPinToInterrupt(MPU6050_INT_PIN),
//                      MPU6050Gravity::dataReady, RISING);
// Forget step 2 and the library finds the pulse missing: it polls the
// sensor instead, and flags every result MG_NO_INT (0x800).
//
// Wiring (UNO/Nano): VCC, GND, SDA A4, SCL A5, INT pin 2; the encoder or
// button on pin 3 (to ground: the internal pull-up is on). Mega: SDA 20,
// SCL 21, the same pins 2 and 3. Leonardo/Micro: pins 2 and 3 are SDA and
// SCL, so INT goes to pin 7 (MPU6050_INT_PIN) and the encoder to pin 1.
//
// Output (Serial Monitor at 115200 baud), one line every 100 ms:
//   roll_cdeg=3002 pitch_cdeg=-15 edges=12 flags=0x0
// (centi-degrees; edges: falling edges seen on the encoder's pin so far;
// flags: the MG_* bits of the result).
#define MPU6050_ATTACH_INTERRUPT
#include <MPU6050Gravity.h>

MPU6050Gravity imu;

#ifdef __AVR_ATmega32U4__
static const uint8_t kEncoderPin = 1;   // INT3 (pins 2, 3: the I2C lines)
#else
static const uint8_t kEncoderPin = 3;   // INT1 (UNO, Nano), INT5 (Mega)
#endif
static volatile uint16_t edges;
static uint32_t lastPrint_ms;

static void countEdge()
{
    ++edges;
}

void setup()
{
    Serial.begin(115200);
    pinMode(kEncoderPin, INPUT_PULLUP);
    attachInterrupt(digitalPinToInterrupt(kEncoderPin), countEdge, FALLING);
    attachInterrupt(digitalPinToInterrupt(MPU6050_INT_PIN), MPU6050Gravity::dataReady, RISING);
    MpuStatus st;
    while ((st = imu.begin()) != MpuStatus::Ok) {
        Serial.print(F("begin failed: "));
        Serial.println((const __FlashStringHelper *)mpuStatusName(st));
        delay(1000);
    }
    Serial.println(F("MPU6050Gravity ready, INT through attachInterrupt()"));
    lastPrint_ms = millis();
}

void loop()
{
    if (!imu.update()) imu.sleepIdle();
    if (millis() - lastPrint_ms >= 100) {
        lastPrint_ms += 100;
        noInterrupts();
        const uint16_t n = edges;
        interrupts();
        const MotionResult &r = imu.result();
        Serial.print(F("roll_cdeg="));
        Serial.print(r.roll_cdeg);
        Serial.print(F(" pitch_cdeg="));
        Serial.print(r.pitch_cdeg);
        Serial.print(F(" edges="));
        Serial.print(n);
        Serial.print(F(" flags=0x"));
        Serial.println(r.flags, HEX);
    }
}
