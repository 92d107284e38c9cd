// ConfigPipeline with GcMode::Paper: against it, what the paper model
// costs (`make bench`: flash_paper_bytes).
#include <MPU6050Gravity.h>

MPU6050Gravity imu;

void setup()
{
    Serial.begin(115200);
    PipelineConfig config;
    config.mode = GcMode::Paper;
    while (imu.begin(config) != MpuStatus::Ok) delay(100);   // the examples' retry loop
}

void loop()
{
    if (imu.update()) Serial.println(imu.result().roll_cdeg);
}
