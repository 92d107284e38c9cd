// The smallest sketch that uses the pipeline: what `make bench` measures for
// the flash_bytes and ram_bytes rows (Arduino core and Serial included).
#include <MPU6050Gravity.h>

MPU6050Gravity imu;

void setup()
{
    Serial.begin(115200);
    imu.begin();
}

void loop()
{
    if (imu.update()) Serial.println(imu.result().roll_cdeg);
}
