// The driver in an Arduino sketch (Arduino core, Serial, Timer0 millis()),
// interrupt-driven: data-ready on pin 2, 14-byte reads started from the
// interrupt, samples taken in loop(). Prints every 20th sample:
//   az_mg=<Z in mg> n=<samples> drdy=<interrupts> overrun=<count>
// MPU6050Driver.h is a one-line stand-in for the library header, staged by
// mk/driver.mk under build/ with the driver sources only.
#include <MPU6050Driver.h>

MPU6050Device imu;
MPU6050_DATA_READY_ISR(imu)

static uint16_t taken = 0;

void setup()
{
    Serial.begin(115200);
    const MpuStatus st = imu.begin();   // 100 Hz, +-2 g, +-250 deg/s
    Serial.print(F("begin="));
    Serial.println(reinterpret_cast<const __FlashStringHelper *>(mpuStatusName(st)));
    Serial.print(F("period_us="));
    Serial.println(imu.samplePeriod_us());
    if (st == MpuStatus::Ok) imu.enableDataReadyInterrupt(MpuIntMode::AutoRead);
}

void loop()
{
    Mpu6050Raw s;
    const MpuStatus st = imu.pollSample(s);
    if (st == MpuStatus::Ok) {
        ++taken;
        if (taken % 20 == 0) {
            Serial.print(F("az_mg="));
            Serial.print(imu.accelZ_mg());
            Serial.print(F(" n="));
            Serial.print(taken);
            Serial.print(F(" drdy="));
            Serial.print(imu.dataReadyCount());
            Serial.print(F(" overrun="));
            Serial.println(imu.overrunCount());
        }
    } else if (st != MpuStatus::NoData) {
        Serial.print(F("error="));
        Serial.println(reinterpret_cast<const __FlashStringHelper *>(mpuStatusName(st)));
    }
}
