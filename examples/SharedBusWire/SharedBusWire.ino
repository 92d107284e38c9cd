// SharedBusWire: the MPU-6050 and another I2C device on one bus, both
// through Arduino's Wire library.
//
// MPU6050Wire (mpu6050gravity/wire_transport.h) runs the MPU-6050 over Wire,
// so the sketch keeps using Wire for its other parts: here a 24C02-style
// EEPROM at 0x50 (the bench simulator has one; on a board, any I2C device
// will do). Wire and the library's own TWI driver (MPU6050Gravity,
// MPU6050Device) cannot share a sketch: both take the TWI interrupt.
//
// Prints (Serial Monitor, 115200 baud): the EEPROM byte before and after a
// write, then 5 times a second a sample in mg and centi-deg/s, and every
// second the EEPROM byte again, read between MPU-6050 samples:
//   eeprom before=255 write=0 after=90
//   mpu begin=Ok who=0x68
//   accel_mg=0,0,1000 gyro_cdps=0,0,0 temp_cdegC=2500
//   eeprom check=90
#include <Wire.h>
#include <MPU6050Gravity.h>
#include <mpu6050gravity/wire_transport.h>

static const uint8_t EEPROM_I2C = 0x50;   // 24C02: one address byte
static const uint8_t EEPROM_CELL = 0x10;
static const uint8_t PATTERN = 0x5A;

MPU6050Wire mpu;   // on Wire

// EEPROM read: pointer write, repeated START, one byte. -1 on failure.
static int eepromRead(uint8_t cell)
{
    Wire.beginTransmission(EEPROM_I2C);
    Wire.write(cell);
    if (Wire.endTransmission(false) != 0) return -1;
    if (Wire.requestFrom(EEPROM_I2C, (uint8_t)1) != 1) return -1;
    return Wire.read();
}

// EEPROM write of one byte; Wire's endTransmission() code (0: ok). A real
// 24C02 then needs up to 5 ms before it answers again.
static uint8_t eepromWrite(uint8_t cell, uint8_t value)
{
    Wire.beginTransmission(EEPROM_I2C);
    Wire.write(cell);
    Wire.write(value);
    const uint8_t code = Wire.endTransmission();
    delay(5);
    return code;
}

static void printStatus(MpuStatus st)
{
    Serial.print((const __FlashStringHelper *)MPU6050Wire::statusName(st));
}

void setup()
{
    Serial.begin(115200);
    while (!Serial && millis() < 3000) {}   // Leonardo, Micro: wait for the USB port (not on a UNO)
    Wire.begin();
    Wire.setClock(400000);   // both parts allow 400 kHz

    Serial.print(F("eeprom before="));
    Serial.print(eepromRead(EEPROM_CELL));
    Serial.print(F(" write="));
    Serial.print(eepromWrite(EEPROM_CELL, PATTERN));
    Serial.print(F(" after="));
    Serial.println(eepromRead(EEPROM_CELL));

    MpuStatus st;
    while ((st = mpu.begin()) != MpuStatus::Ok) {
        Serial.print(F("mpu begin="));
        printStatus(st);
        Serial.print(F(" wire_error="));
        Serial.println(mpu.lastWireError());
        delay(1000);
    }
    Serial.print(F("mpu begin=Ok who=0x"));
    Serial.println(mpu.whoAmI(), HEX);
}

void loop()
{
    static uint8_t n = 0;
    Mpu6050Raw s;
    const MpuStatus st = mpu.readSample(s);
    if (st == MpuStatus::Ok) {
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
    } else {
        Serial.print(F("mpu read="));
        printStatus(st);
        Serial.println();
    }
    if (++n >= 5) {
        n = 0;
        Serial.print(F("eeprom check="));
        Serial.println(eepromRead(EEPROM_CELL));
    }
    delay(200);
}
