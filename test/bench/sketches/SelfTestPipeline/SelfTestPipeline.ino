// ConfigPipeline through begin(config, selfTest): against ConfigPipeline,
// what the factory self-test inside begin() links (`make bench`:
// flash_selftest_bytes).
#include <MPU6050Gravity.h>

MPU6050Gravity imu;

void setup()
{
    Serial.begin(115200);
    PipelineConfig config;
    Mpu6050SelfTest t;
    while (imu.begin(config, t) != MpuStatus::Ok) delay(100);   // the examples' retry loop
    Serial.println(t.passed());
}

void loop()
{
    if (imu.update()) Serial.println(imu.result().roll_cdeg);
}
