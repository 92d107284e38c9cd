// The pipeline firmware with the watchdog on (reset mode, 2 s, kicked from
// the main loop): the last line of defence of a long run. The soak test
// (test/faults/test_soak.py) runs this one, so a hang would show as a
// restart (a second header) rather than as silence.
// At the sensor's full 1 kHz (SMPLRT_DIV 0), one row per 20 samples (50 a
// second, as at the default rate).
#define PIPELINE_WATCHDOG 1
#define PIPELINE_DIVIDER 0
#define PIPELINE_DECIMATE 20
#include "pipeline.cpp"
