// ConfigPipeline with config.useFifo: against it, what the FIFO mode's code
// costs (`make bench`: flash_fifo_bytes).
#include <MPU6050Gravity.h>

MPU6050Gravity imu;

void setup()
{
    Serial.begin(115200);
    PipelineConfig config;
    config.useFifo = true;
    while (imu.begin(config) != MpuStatus::Ok) delay(100);   // the examples' retry loop
}

void loop()
{
    if (imu.update()) Serial.println(imu.result().roll_cdeg);
}
