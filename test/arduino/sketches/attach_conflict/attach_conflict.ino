// attachInterrupt() and MPU6050Gravity without MPU6050_ATTACH_INTERRUPT:
// the link must fail on pin 2's vector, which the core's WInterrupts and
// the library's pipeline_int_pin.cpp both define
// (test/examples/test_attach_interrupt.py reads the message).
#include <MPU6050Gravity.h>

MPU6050Gravity imu;
static volatile uint16_t edges;

static void countEdge()
{
    ++edges;
}

void setup()
{
    attachInterrupt(digitalPinToInterrupt(3), countEdge, FALLING);
    imu.begin();
}

void loop()
{
    imu.update();
}
