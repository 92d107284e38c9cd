// The pipeline firmware with the watchdog on (reset mode, 2 s, kicked from
// the main loop): the last line of defence of a long run. The soak test
// (test/faults/test_soak.py) runs this one, so a hang would show as a
// restart (a second header) rather than as silence.
#define PIPELINE_WATCHDOG 1
#include "pipeline.cpp"
