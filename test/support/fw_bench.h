// Helpers of the benchmark firmware (test/firmware/bench_*.cpp; protocol in
// test/bench/bench.py): the "stage ID NAME" line, and inputs from a
// xorshift32 generator the compiler cannot fold.
#ifndef FW_BENCH_H
#define FW_BENCH_H

#include <stdint.h>

// Print "stage ID NAME" (NAME a string in flash, PSTR) on the UART.
void fw_bench_stage(uint8_t id, const char *nameP);

// xorshift32 (shifts 13, 17, 5): the caller owns the state; any non-zero seed.
struct FwRng {
    uint32_t state;
    uint32_t next()
    {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        return state;
    }
    // Uniform-ish in [-span, span] (span <= 32767).
    int16_t in(int16_t span)
    {
        return (int16_t)((int32_t)(next() % (2UL * (uint32_t)span + 1)) - span);
    }
};

#endif
