// Must NOT build: after mpu6050gravity/wire_transport.h the library's own
// driver is refused at compile time ("attempt to use poisoned
// "MPU6050Gravity""), before the link could fail on the shared TWI vector
// (test/arduino/test_wire_conflict.py checks that message).
#include <Wire.h>
#include <MPU6050Gravity.h>
#include <mpu6050gravity/wire_transport.h>

MPU6050Wire shared;
MPU6050Gravity imu;

void setup()
{
    Wire.begin();
    shared.begin();
    imu.begin();
}

void loop()
{
}
