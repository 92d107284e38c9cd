// The pipeline's own handler of the INT wire's pin (MPU6050_INT_vect: pin 2
// on the UNO, Nano and Mega, pin 7 on the ATmega32U4), in a file of its own.
// The library is an archive (library.properties: dot_a_linkage), so this
// object is linked only when something refers to it: the begin()s of
// pipeline.h do, through activateWithPinHandler, unless the sketch defines
// MPU6050_ATTACH_INTERRUPT. A sketch that uses attachInterrupt() needs that:
// the Arduino core's WInterrupts defines every external-interrupt vector at
// once, and two handlers of one vector do not link.
#include <avr/interrupt.h>

#include "pipeline.h"

// The INT pin's rising edge: start the burst read (MpuIntMode::AutoRead).
ISR(MPU6050_INT_vect)
{
    MPU6050Gravity::dataReady();
}

void MPU6050Gravity::activateWithPinHandler(MPU6050Gravity &self)
{
    activate(self);
}
