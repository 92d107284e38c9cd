// RawSensor: the MPU-6050 driver alone (MPU6050Device), no filtering.
//
// Reads WHO_AM_I (genuine MPU-6050: 0x68; the clone and relative IDs 0x70,
// 0x72 and 0x98 are accepted here and named), then 10 times a second one
// 14-byte burst (one sampling instant) as raw counts and in units:
//   raw ax=0 ay=8192 az=14189 t=-5620 gx=0 gy=655 gz=1134
//   accel_mg=0,500,866 gyro_cdps=0,500,866 temp_cdegC=2000
// (rolled 30 deg, turning at 10 deg/s about the vertical, at 20 degC)
// Ranges: +-2 g (16384 counts per g), +-250 deg/s (131 counts per deg/s);
// temperature = counts / 340 + 36.53 degC (Register Map 4.18).
// Serial Monitor at 115200 baud.
#include <MPU6050Gravity.h>

MPU6050Device mpu;

static const __FlashStringHelper *partName(uint8_t id)
{
    switch (id) {
    case MPU6050_WHO_AM_I_GENUINE: return F("MPU-6050");
    case 0x70: return F("MPU-6500 or a clone answering 0x70");
    case 0x72: return F("clone answering 0x72");
    case 0x98: return F("clone answering 0x98");
    }
    return F("unknown part");
}

void setup()
{
    Serial.begin(115200);
    while (!Serial && millis() < 3000) {}   // Leonardo, Micro: wait for the USB port (not on a UNO)
    MpuStatus st;
    while ((st = mpu.begin(MPU6050_ADDRESS_AD0_LOW, MPU6050_ACCEPT_ANY_CLONE)) != MpuStatus::Ok) {
        Serial.print(F("begin failed: "));
        Serial.print((const __FlashStringHelper *)mpuStatusName(st));
        if (st == MpuStatus::BadWhoAmI) {
            Serial.print(F(" WHO_AM_I=0x"));
            Serial.print(mpu.whoAmI(), HEX);
        }
        Serial.println();
        delay(1000);
    }
    Serial.print(F("WHO_AM_I=0x"));
    Serial.print(mpu.whoAmI(), HEX);
    Serial.print(F(" part="));
    Serial.println(partName(mpu.whoAmI()));
}

void loop()
{
    Mpu6050Raw s;
    const MpuStatus st = mpu.readSample(s);
    if (st != MpuStatus::Ok) {
        Serial.print(F("read failed: "));
        Serial.println((const __FlashStringHelper *)mpuStatusName(st));
    } else {
        Serial.print(F("raw ax="));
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
        Serial.println(s.gz);
        Serial.print(F("accel_mg="));
        Serial.print(mpu.accelX_mg());
        Serial.print(',');
        Serial.print(mpu.accelY_mg());
        Serial.print(',');
        Serial.print(mpu.accelZ_mg());
        Serial.print(F(" gyro_cdps="));
        Serial.print(mpu.gyroX_cdps());
        Serial.print(',');
        Serial.print(mpu.gyroY_cdps());
        Serial.print(',');
        Serial.print(mpu.gyroZ_cdps());
        Serial.print(F(" temp_cdegC="));
        Serial.println(mpu.temperature_cdegC());
    }
    delay(100);
}
