// The pipeline firmware with accelerometer rejection switched off, to
// measure what the rejection buys (test/pipeline/test_dynamic.py).
#define PIPELINE_REJECT_MG 0
#include "pipeline.cpp"
