// MPU6050Wire's argument checks and fault paths, in the simulator
// (test/arduino/test_wire_transport.py). One line per step:
//   <step> st=<MpuStatus name> [values]
// then, with the part up at +-4 g / +-500 deg/s, DLPF 0 and divider 7
// (8 kHz / 8 = 1 kHz), raw counts and units of one sample, and samples
// polled by readSampleIfReady() for 50 ms, then the factory self-test.
#include <Wire.h>
#include <MPU6050Gravity.h>
#include <mpu6050gravity/wire_transport.h>

MPU6050Wire mpu;

static void step(const __FlashStringHelper *name, MpuStatus st)
{
    Serial.print(name);
    Serial.print(F(" st="));
    Serial.print((const __FlashStringHelper *)MPU6050Wire::statusName(st));
}

// The part's ACCEL_CONFIG, GYRO_CONFIG, SMPLRT_DIV and CONFIG as read back.
static void printSettings()
{
    uint8_t v = 0;
    mpu.readRegister(MPU6050_REG_ACCEL_CONFIG, v);
    Serial.print(F(" accel_config=0x"));
    Serial.print(v, HEX);
    mpu.readRegister(MPU6050_REG_GYRO_CONFIG, v);
    Serial.print(F(" gyro_config=0x"));
    Serial.print(v, HEX);
    mpu.readRegister(MPU6050_REG_SMPLRT_DIV, v);
    Serial.print(F(" smplrt_div="));
    Serial.print(v);
    mpu.readRegister(MPU6050_REG_CONFIG, v);
    Serial.print(F(" config="));
    Serial.print(v);
}

void setup()
{
    Serial.begin(1000000);
    uint8_t buf[40];
    Mpu6050Raw s;

    step(F("no_wire_begin"), mpu.begin());
    Serial.println();
    Wire.begin();
    // 400 kHz, as the header advises for 1 kHz polling: at Wire's default
    // 100 kHz one 15-byte readSampleIfReady() takes about 1.65 ms.
    Wire.setClock(400000);
    step(F("read_before_begin"), mpu.readSample(s));
    Serial.println();
    step(F("bad_address"), mpu.begin(0x50));
    Serial.println();
    Mpu6050Config c;
    c.dlpf = 7;
    step(F("bad_dlpf"), mpu.begin(c));
    Serial.println();
    step(F("absent_0x69"), mpu.begin(MPU6050_ADDRESS_AD0_HIGH));
    Serial.print(F(" wire_error="));
    Serial.println(mpu.lastWireError());
    noInterrupts();
    const MpuStatus off = mpu.begin();
    interrupts();
    step(F("interrupts_off"), off);
    Serial.println();

    c = Mpu6050Config();
    c.accelRange = MpuAccelRange::G4;
    c.gyroRange = MpuGyroRange::Dps500;
    c.dlpf = 0;
    c.sampleRateDivider = 7;
    step(F("begin"), mpu.begin(c));
    Serial.print(F(" who=0x"));
    Serial.print(mpu.whoAmI(), HEX);
    Serial.print(F(" period_us="));
    Serial.println(mpu.samplePeriod_us());
    step(F("set_dlpf_7"), mpu.setDlpf(7));
    Serial.print(F(" dlpf="));
    Serial.println(mpu.dlpf());
    step(F("read_33"), mpu.readRegisters(MPU6050_REG_ACCEL_XOUT_H, buf, 33));
    Serial.println();
    step(F("read_null"), mpu.readRegisters(MPU6050_REG_ACCEL_XOUT_H, nullptr, 1));
    Serial.println();
    uint8_t v = 0;
    step(F("config_regs"), mpu.readRegister(MPU6050_REG_ACCEL_CONFIG, v));
    printSettings();
    mpu.readRegister(MPU6050_REG_PWR_MGMT_1, v);
    Serial.print(F(" pwr_mgmt_1=0x"));
    Serial.println(v, HEX);

    delay(5);
    step(F("sample"), mpu.readSample(s));
    Serial.print(F(" ax="));
    Serial.print(s.ax);
    Serial.print(F(" ay="));
    Serial.print(s.ay);
    Serial.print(F(" az="));
    Serial.print(s.az);
    Serial.print(F(" t="));
    Serial.print(s.temp);
    Serial.print(F(" gx="));
    Serial.print(s.gx);
    Serial.print(F(" gy="));
    Serial.print(s.gy);
    Serial.print(F(" gz="));
    Serial.print(s.gz);
    Serial.print(F(" ax_mg="));
    Serial.print(mpu.accelX_mg());
    Serial.print(F(" ay_mg="));
    Serial.print(mpu.accelY_mg());
    Serial.print(F(" az_mg="));
    Serial.print(mpu.accelZ_mg());
    Serial.print(F(" gx_cdps="));
    Serial.print(mpu.gyroX_cdps());
    Serial.print(F(" gy_cdps="));
    Serial.print(mpu.gyroY_cdps());
    Serial.print(F(" gz_cdps="));
    Serial.print(mpu.gyroZ_cdps());
    Serial.print(F(" temp_cdegC="));
    Serial.println(mpu.temperature_cdegC());

    // Poll for 50 ms: about 50 samples at 1 kHz, each reported once (a
    // repeat of all seven words is one sample read twice, on a noisy
    // scenario).
    uint16_t got = 0, none = 0, repeats = 0;
    Mpu6050Raw prev = s;
    const uint32_t t0 = millis();
    while (millis() - t0 < 50) {
        const MpuStatus st = mpu.readSampleIfReady(s);
        if (st == MpuStatus::Ok) {
            if (sameRaw(s, prev)) ++repeats;
            prev = s;
            ++got;
        } else if (st == MpuStatus::NoData) ++none;
        else {
            step(F("poll_error"), st);
            Serial.println();
        }
    }
    Serial.print(F("poll got="));
    Serial.print(got);
    Serial.print(F(" nodata="));
    Serial.print(none);
    Serial.print(F(" repeats="));
    Serial.println(repeats);

    // The factory self-test over Wire, then the settings it must put back.
    Mpu6050SelfTest t;
    step(F("self_test"), mpu.selfTest(t));
    Serial.print(F(" passed="));
    Serial.print(t.passed());
    Serial.print(F(" failed="));
    Serial.print(t.failed);
    Serial.print(F(" moved="));
    Serial.print(t.moved);
    Serial.print(F(" trim="));
    for (uint8_t i = 0; i < 6; ++i) {
        if (i) Serial.print(',');
        Serial.print(t.trim[i]);
    }
    Serial.print(F(" change="));
    for (uint8_t i = 0; i < 6; ++i) {
        if (i) Serial.print(',');
        Serial.print(t.change_permille[i]);
    }
    printSettings();
    Serial.println();
    Serial.println(F("done"));
}

void loop()
{
}
