// The pipeline firmware with begin()'s stillness test off
// (PipelineConfig::calibrationStill_dps = 0: a platform that vibrates),
// test/pipeline/test_calibration_up.py.
#define PIPELINE_STILL_DPS 0
#include "pipeline.cpp"
