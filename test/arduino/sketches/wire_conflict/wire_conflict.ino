// Must NOT build: Wire and the library's own TWI driver in one sketch. Both
// define the TWI interrupt vector, so the link fails with
// "multiple definition of `__vector_24'" (test/arduino/test_wire_conflict.py
// checks that message).
#include <Wire.h>
#include <MPU6050Gravity.h>

MPU6050Gravity imu;

void setup()
{
    Wire.begin();
    imu.begin();
}

void loop()
{
    imu.update();
}
