// SelfTest: is this MPU-6050 sound? The part's factory self-test
// (Register Map 4.1, Product Specification 6.1 and 6.2).
//
// The part pushes each of its six sensors as a known force or rate would,
// and the response is compared with the one measured at the factory (the
// trim codes in its SELF_TEST registers). Each axis passes within 14 % of
// its trim. A damaged part (dropped, cracked) or a part that is not an
// MPU-6050 fails; a part that passes moves as it should, which no reading
// at rest can tell you.
//
// Keep the sensor still while it runs (about half a second): a move is
// detected and reported. Send any character to run it again.
// Serial Monitor at 115200 baud. Output:
//   axis     code  trim  response  change
//   accel X    14  2144      2143   +0.0 %  ok
//   ...
//   self-test: PASSED
#include <MPU6050Gravity.h>

MPU6050Device mpu;

static void printStatus(MpuStatus st)
{
    Serial.println((const __FlashStringHelper *)mpuStatusName(st));
}

// Right-aligned in `width` characters.
static void printPadded(int32_t v, uint8_t width)
{
    char buf[12];
    ltoa(v, buf, 10);
    for (uint8_t n = strlen(buf); n < width; ++n) Serial.print(' ');
    Serial.print(buf);
}

// 0.1 % units as +x.y %.
static void printPercent(int16_t permille)
{
    const int16_t a = permille < 0 ? -permille : permille;
    Serial.print(permille < 0 ? F("  -") : F("  +"));
    Serial.print(a / 10);
    Serial.print('.');
    Serial.print(a % 10);
    Serial.print(F(" %"));
}

static void runSelfTest()
{
    Mpu6050SelfTest t;
    const MpuStatus st = mpu.selfTest(t);
    if (st != MpuStatus::Ok) {
        Serial.print(F("self-test did not run: "));
        printStatus(st);
        return;
    }
    static const char names[6][8] PROGMEM = {"accel X", "accel Y", "accel Z", "gyro X ", "gyro Y ", "gyro Z "};
    Serial.println(F("axis     code  trim  response  change"));
    for (uint8_t i = 0; i < 6; ++i) {
        const uint8_t bit = 1u << i;
        Serial.print((const __FlashStringHelper *)names[i]);
        printPadded(t.code[i], 6);
        printPadded(t.trim[i], 6);
        printPadded(t.response[i], 10);
        if (t.noTrim & bit) {
            Serial.print(F("    -    no factory trim"));
        } else {
            printPercent(t.change_permille[i]);
            Serial.print((t.failed & bit) ? F("  FAILED") : F("  ok"));
        }
        if (t.moved & bit) Serial.print(F("  (moved)"));
        Serial.println();
    }
    Serial.print(F("self-test: "));
    if (t.passed()) {
        Serial.println(F("PASSED"));
    } else if (t.moved) {
        Serial.println(F("the sensor moved during the test: keep it still and send a character to run it again"));
    } else {
        Serial.println(F("FAILED (an axis off its factory trim by more than 14 %)"));
    }
}

void setup()
{
    Serial.begin(115200);
    while (!Serial && millis() < 3000) {}   // Leonardo, Micro: wait for the USB port (not on a UNO)
    MpuStatus st;
    while ((st = mpu.begin()) != MpuStatus::Ok) {
        Serial.print(F("begin failed: "));
        printStatus(st);
        delay(1000);
    }
    Serial.println(F("MPU-6050 self-test (keep the sensor still)"));
    runSelfTest();
}

void loop()
{
    if (Serial.available()) {
        while (Serial.available()) Serial.read();
        runSelfTest();
    }
}
