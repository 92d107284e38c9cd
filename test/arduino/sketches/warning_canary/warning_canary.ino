// Builds, with one deliberate warning (an unused variable, -Wunused-variable
// under -Wall): test/examples/test_builds.py checks that mk/arduino-build.sh
// passes -warnings all and that its filter reports this line as the
// sketch's own, so a clean example log means something.
#include <MPU6050Gravity.h>

void setup()
{
    int unused_on_purpose = 3;
}

void loop()
{
}
