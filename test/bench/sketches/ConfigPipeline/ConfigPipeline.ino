// MinimalPipeline through begin(config) with the default configuration
// (`make bench`: flash_config_bytes). begin(config) picks the FIFO and
// paper-model code in the sketch's own code, where the compiler sees that
// this configuration leaves both off: it links no more than begin() does
// (test/bench/test_readme_table.py checks the two sizes are equal), in the
// retry loop the examples use too (the second call must still know the
// configuration).
#include <MPU6050Gravity.h>

MPU6050Gravity imu;

void setup()
{
    Serial.begin(115200);
    PipelineConfig config;
    while (imu.begin(config) != MpuStatus::Ok) delay(100);   // the examples' retry loop
}

void loop()
{
    if (imu.update()) Serial.println(imu.result().roll_cdeg);
}
