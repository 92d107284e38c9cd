// Diagnose: what is wrong with my MPU-6050 board, if anything?
//
// Runs once at start (and again on any character), one line per check:
//   bus          a device at 0x68 (AD0 low) or 0x69 (AD0 high), or nothing
//   WHO_AM_I     a genuine MPU-6050 (0x68), a relative or clone, or unknown
//   self-test    the part's factory self-test (genuine parts only)
//   INT wire     data-ready pulses on pin 2 (the pipeline needs them), or
//                else on pin 3 (then set cfg.sensor.intPin = 3); on the
//                Leonardo and Micro on pin 7
//   sample rate  samples in one second at 1 kHz: the part's clock
//   at rest      noise and gravity, against the datasheet
//   temperature  the die temperature
// and a summary: "diagnosis: all good" or "diagnosis: N problem(s)".
// Keep the board still and flat (Z up) while it runs (about 2 s).
// Serial Monitor at 115200 baud.
#include <MPU6050Gravity.h>

MPU6050Device mpu;
MPU6050_DATA_READY_ISR(mpu)

static uint8_t problems;

static void label(const __FlashStringHelper *name)
{
    Serial.print(name);
    for (uint8_t n = strlen_P((const char *)name); n < 13; ++n) Serial.print(' ');
}

static void problem(const __FlashStringHelper *what)
{
    ++problems;
    Serial.print(F("PROBLEM: "));
    Serial.println(what);
}

static void printStatus(MpuStatus st)
{
    Serial.print((const __FlashStringHelper *)mpuStatusName(st));
}

// v / 10 as "x.y", with the sign.
static void printTenths(int32_t v)
{
    if (v < 0) {
        Serial.print('-');
        v = -v;
    }
    Serial.print(v / 10);
    Serial.print('.');
    Serial.print(v % 10);
}

static uint32_t isqrt(uint32_t v)
{
    uint32_t r = 0, bit = 1ul << 30;
    while (bit > v) bit >>= 2;
    while (bit) {
        if (v >= r + bit) {
            v -= r + bit;
            r = (r >> 1) + bit;
        } else {
            r >>= 1;
        }
        bit >>= 2;
    }
    return r;
}

// 1. and 2.: find the part, say what it is.
static bool findPart()
{
    label(F("bus"));
    uint8_t address = MPU6050_ADDRESS_AD0_LOW;
    MpuStatus st = mpu.begin(address, MPU6050_ACCEPT_ANY_CLONE);
    if (st == MpuStatus::NoAck) {
        address = MPU6050_ADDRESS_AD0_HIGH;
        st = mpu.begin(address, MPU6050_ACCEPT_ANY_CLONE);
    }
    if (st == MpuStatus::NoAck) {
#if defined(__AVR_ATmega32U4__)
        problem(F("nothing answers at 0x68 or 0x69: check VCC, GND, SDA to 2, SCL to 3"));
#elif defined(__AVR_ATmega2560__) || defined(__AVR_ATmega1280__)
        problem(F("nothing answers at 0x68 or 0x69: check VCC, GND, SDA to 20, SCL to 21"));
#else
        problem(F("nothing answers at 0x68 or 0x69: check VCC, GND, SDA to A4, SCL to A5"));
#endif
        return false;
    }
    Serial.print(F("a device at 0x"));
    Serial.print(address, HEX);
    Serial.println(address == MPU6050_ADDRESS_AD0_HIGH ? F(" (AD0 high)") : F(" (AD0 low)"));
    label(F("WHO_AM_I"));
    Serial.print(F("0x"));
    Serial.print(mpu.whoAmI(), HEX);
    if (st == MpuStatus::BadWhoAmI) {
        Serial.print(F(": "));
        problem(F("not an MPU-6050 nor a known relative"));
        return false;
    }
    if (st != MpuStatus::Ok) {
        Serial.print(F(": begin() failed: "));
        printStatus(st);
        Serial.println();
        ++problems;
        return false;
    }
    switch (mpu.whoAmI()) {
    case MPU6050_WHO_AM_I_GENUINE: Serial.println(F(": a genuine MPU-6050")); break;
    case 0x70: Serial.println(F(": an MPU-6500 or a clone (not an MPU-6050)")); break;
    default: Serial.println(F(": a clone (not an MPU-6050)")); break;
    }
    return true;
}

// 3.
static void selfTest()
{
    label(F("self-test"));
    if (mpu.whoAmI() != MPU6050_WHO_AM_I_GENUINE) {
        Serial.println(F("skipped: the MPU-6050's self-test does not apply to a clone"));
        return;
    }
    Mpu6050SelfTest t;
    const MpuStatus st = mpu.selfTest(t);
    if (st != MpuStatus::Ok) {
        Serial.print(F("did not run: "));
        printStatus(st);
        Serial.println();
        ++problems;
        return;
    }
    static const char names[6][8] PROGMEM = {"accel X", "accel Y", "accel Z", "gyro X", "gyro Y", "gyro Z"};
    uint8_t worst = 0;
    for (uint8_t i = 1; i < 6; ++i) {
        if (abs(t.change_permille[i]) > abs(t.change_permille[worst])) worst = i;
    }
    if (t.passed()) {
        Serial.print(F("passed (largest change from the factory trim: "));
        Serial.print((const __FlashStringHelper *)names[worst]);
        Serial.print(' ');
        printTenths(t.change_permille[worst]);
        Serial.println(F(" %)"));
        return;
    }
    if (t.moved) {
        problem(F("the board moved during the self-test: keep it still and send a character"));
        return;
    }
    for (uint8_t i = 0; i < 6; ++i) {
        if (!(t.failed & (1u << i))) continue;
        Serial.print((const __FlashStringHelper *)names[i]);
        if (t.noTrim & (1u << i)) {
            Serial.print(F(" has no factory trim; "));
        } else {
            Serial.print(' ');
            printTenths(t.change_permille[i]);
            Serial.print(F(" % off its trim; "));
        }
    }
    problem(F("failed (more than 14 % off): the sensor is damaged or not an MPU-6050"));
}

// The next sample's arrival: a pulse counted, or (no INT wire) a sample
// found by polling INT_STATUS.
static void waitSample(bool wired)
{
    Mpu6050Raw s;
    if (wired) {
        const uint16_t c = mpu.dataReadyCount();
        while (mpu.dataReadyCount() == c) {
        }
    } else {
        while (mpu.readSampleIfReady(s) != MpuStatus::Ok) {
        }
    }
}

// 4. and 5.: the pulse, and the sample rate at 1 kHz.
static void pulseAndRate()
{
    mpu.setDlpf(1);                  // 1 kHz output (RM 4.2), 184 Hz bandwidth
    mpu.setSampleRateDivider(0);
    delay(20);                       // the old period (10 ms) ends first
    label(F("INT wire"));
    mpu.enableDataReadyInterrupt(MpuIntMode::CountOnly);
    delay(100);
    const uint16_t pulses = mpu.dataReadyCount();
    const bool wired = pulses > 0;
    if (wired) {
        Serial.print(pulses);
        Serial.print(F(" data-ready pulses in 100 ms on pin "));
        Serial.print(MPU6050_INT_PIN);
        Serial.println(F(": connected"));
    } else {
#ifdef __AVR_ATmega32U4__
        // Leonardo, Micro: pin 7 is the only INT pin (2 and 3 are the bus).
        mpu.disableDataReadyInterrupt();
        Serial.print(F("no pulse on pin 7 in 100 ms: "));
        problem(F("INT not wired (MPU6050Gravity then polls; cfg.sensor.intPin = 0 says so, no MG_NO_INT)"));
#else
        // Pin 3 is the other choice (Mpu6050Config::intPin): its rising
        // edges counted by reading the pin (a pulse is 50 us wide), with
        // the pull-up on so that a pin left open reads steady high (the
        // part's INT drives both levels). At 1 kHz a wired INT gives about
        // 100 edges; far fewer is something else on the pin.
        pinMode(3, INPUT_PULLUP);
        uint16_t on3 = 0;
        bool was = digitalRead(3) == HIGH;
        for (const uint32_t t = millis(); millis() - t < 100;) {
            const bool now = digitalRead(3) == HIGH;
            if (now && !was) ++on3;
            was = now;
        }
        pinMode(3, INPUT);
        mpu.disableDataReadyInterrupt();
        if (on3 >= 50) {
            Serial.print(on3);
            Serial.println(F(" data-ready pulses in 100 ms on pin 3, none on pin 2:"));
            label(F(""));
            Serial.println(F("wired to pin 3: set cfg.sensor.intPin = 3 (example IntOnPin3)"));
        } else {
            Serial.print(F("no pulse on pin 2 or 3 in 100 ms: "));
            problem(F("INT not wired (MPU6050Gravity then polls; cfg.sensor.intPin = 0 says so, no MG_NO_INT)"));
        }
#endif
    }

    // About one second from one sample to another, timed by micros().
    label(F("sample rate"));
    Mpu6050Raw s;
    mpu.readSampleIfReady(s);   // a flag left from before
    waitSample(wired);
    const uint32_t t0 = micros();
    const uint16_t c0 = mpu.dataReadyCount();
    uint16_t n = 0;
    while (micros() - t0 < 1000000ul) {
        if (!wired && mpu.readSampleIfReady(s) == MpuStatus::Ok) ++n;
    }
    waitSample(wired);
    const uint32_t dt = micros() - t0;
    n = wired ? (uint16_t)(mpu.dataReadyCount() - c0) : (uint16_t)(n + 1);
    if (wired) mpu.disableDataReadyInterrupt();
    // The rate in mHz against 1 kHz: parts per million.
    const int32_t ppm = (int32_t)((uint64_t)n * 1000000000ull / dt) - 1000000l;
    Serial.print(n);
    Serial.print(F(" samples in "));
    Serial.print(dt);
    Serial.print(F(" us at 1 kHz: the part's clock "));
    const int32_t tenths = (ppm >= 0 ? ppm + 500 : ppm - 500) / 1000;   // 0.1 % = 1000 ppm
    if (tenths >= 0) Serial.print('+');
    printTenths(tenths);
    Serial.println(F(" % off the board's"));
    // PS 6.6: the internal oscillator is within -15 % .. +10 % over
    // temperature, the gyro PLL (the driver's clock source) within 1 %.
    if (ppm > 20000 || ppm < -20000) {
        label(F(""));
        problem(F("the part's clock is more than 2 % off: a clone, or the PLL not running"));
    }
}

// 6. and 7.: 256 samples at rest.
static void atRest()
{
    const uint16_t kN = 256;
    int32_t sum[6] = {0, 0, 0, 0, 0, 0};
    uint64_t sq[6] = {0, 0, 0, 0, 0, 0};
    Mpu6050Raw s;
    for (uint16_t k = 0; k < kN;) {
        if (mpu.readSampleIfReady(s) != MpuStatus::Ok) continue;
        const int16_t v[6] = {s.ax, s.ay, s.az, s.gx, s.gy, s.gz};
        for (uint8_t i = 0; i < 6; ++i) {
            sum[i] += v[i];
            sq[i] += (uint64_t)((int32_t)v[i] * v[i]);
        }
        ++k;
    }
    // rms deviation per axis, in counts x 10: sqrt(100 (n sq - sum^2)) / n.
    uint32_t rms10[6];
    for (uint8_t i = 0; i < 6; ++i) {
        const uint64_t var = (uint64_t)kN * sq[i] - (uint64_t)((int64_t)sum[i] * sum[i]);
        rms10[i] = isqrt((uint32_t)(var * 100u / kN / kN));
    }
    // +-2 g: 16384 LSB/g; +-250 deg/s: 131 LSB per deg/s (PS 6.1, 6.2).
    label(F("at rest"));
    uint32_t worstA = 0, worstG = 0;
    for (uint8_t i = 0; i < 3; ++i) {
        if (rms10[i] > worstA) worstA = rms10[i];
        if (rms10[3 + i] > worstG) worstG = rms10[3 + i];
    }
    // Noise in 0.1 mg and 0.001 deg/s.
    const uint32_t accNoise = (worstA * 1000u + 8192u) / 16384u;
    const uint32_t gyroNoise = (worstG * 100u + 65u) / 131u;
    Serial.print(F("noise accel "));
    printTenths((int32_t)accNoise);
    Serial.print(F(" mg, gyro "));
    Serial.print(gyroNoise / 1000);
    Serial.print('.');
    const uint16_t frac = gyroNoise % 1000;
    if (frac < 100) Serial.print('0');
    if (frac < 10) Serial.print('0');
    Serial.print(frac);
    // Datasheet at DLPF 1 (PS 6.1, 6.2): accel 400 ug/sqrt(Hz) x sqrt(184 x
    // pi / 2) = 6.8 mg, gyro 0.005 deg/s/sqrt(Hz) x sqrt(188 x pi / 2) =
    // 0.086 deg/s rms.
    Serial.println(F(" deg/s rms (datasheet: 6.8 mg, 0.086 deg/s)"));
    if (accNoise > 3 * 68 || gyroNoise > 3 * 86) {
        label(F(""));
        problem(F("more than 3 times the datasheet's noise: vibration, or a noisy supply"));
    }
    // Gravity: |mean| in mg (sqrt of the sum of squares of the means).
    int32_t m[3];
    uint32_t g2 = 0;
    for (uint8_t i = 0; i < 3; ++i) {
        m[i] = (sum[i] + (int32_t)(kN / 2)) / (int32_t)kN;
        const int32_t mg = m[i] * 1000 / 16384;
        g2 += (uint32_t)(mg * mg);
    }
    label(F(""));
    Serial.print(F("gravity "));
    Serial.print(isqrt(g2));
    Serial.print(F(" mg (X "));
    Serial.print(m[0] * 1000 / 16384);
    Serial.print(F(", Y "));
    Serial.print(m[1] * 1000 / 16384);
    Serial.print(F(", Z "));
    Serial.print(m[2] * 1000 / 16384);
    Serial.println(F(")"));
    const int32_t gErr = (int32_t)isqrt(g2) - 1000;
    if (gErr > 100 || gErr < -100) {
        label(F(""));
        problem(F("gravity reads more than 10 % off 1 g: the board is moving, or the accelerometer is off"));
    }
    label(F("temperature"));
    printTenths(mpu.temperature_cdegC() / 10);
    Serial.println(F(" degC"));
}

static void diagnose()
{
    problems = 0;
    Serial.println(F("MPU-6050 diagnosis (keep the board still and flat)"));
    if (findPart()) {
        selfTest();
        pulseAndRate();
        atRest();
    }
    Serial.print(F("diagnosis: "));
    if (problems == 0) {
        Serial.println(F("all good"));
    } else {
        Serial.print(problems);
        Serial.println(F(" problem(s)"));
    }
}

void setup()
{
    Serial.begin(115200);
    while (!Serial && millis() < 3000) {}   // Leonardo, Micro: wait for the USB port (not on a UNO)
    diagnose();
}

void loop()
{
    if (Serial.available()) {
        while (Serial.available()) Serial.read();
        diagnose();
    }
}
