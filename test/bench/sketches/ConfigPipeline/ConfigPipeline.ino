// MinimalPipeline through begin(config) with the default configuration:
// against MinimalPipeline, what begin(config) links that begin() does not
// (the FIFO mode's code) (`make bench`: flash_config_bytes).
#include <MPU6050Gravity.h>

MPU6050Gravity imu;

void setup()
{
    Serial.begin(115200);
    PipelineConfig config;
    imu.begin(config);
}

void loop()
{
    if (imu.update()) Serial.println(imu.result().roll_cdeg);
}
