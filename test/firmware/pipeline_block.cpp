// The pipeline firmware with a loop that blocks for 20 ms after each row
// (every 20 ms at 500 Hz): longer than the 4-sample queue of the
// interrupt-driven reads holds (8 ms), so samples are lost at every block
// (41 % of them: test/pipeline/test_gap_bridge.py prints it, and measures
// what the pipeline makes of the gaps).
#define PIPELINE_BLOCK_MS 20
#include "pipeline.cpp"
