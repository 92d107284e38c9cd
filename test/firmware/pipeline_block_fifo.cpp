// The pipeline firmware in FIFO mode with a loop that blocks for 250 ms
// after each row: longer than the FIFO holds at 500 Hz (85 frames, 170
// ms), so it overflows every time and about 125 samples are lost per block.
// The loop also reads result() whenever update() returns false, as a
// sketch printing on a timer does, so results are read between the
// overflow and the next frame (test/pipeline/test_gap_bridge.py).
#define PIPELINE_FIFO
#define PIPELINE_BLOCK_MS 250
#define PIPELINE_RESULT_ALWAYS
#include "pipeline.cpp"
