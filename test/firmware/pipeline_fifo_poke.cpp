// The FIFO-mode pipeline firmware whose loop also calls the driver's
// pollSample() (which takes a failed read's error before the pipeline sees
// it), for the bus-fault scenarios of test/faults/test_kinds.py.
#define PIPELINE_FIFO 1
#define PIPELINE_POKE 1
#include "pipeline.cpp"
