// The pipeline firmware in FIFO mode, for the bus-fault scenarios of
// test/faults/test_kinds.py (its reads run on the TWI interrupt too).
#define PIPELINE_FIFO 1
#include "pipeline.cpp"
