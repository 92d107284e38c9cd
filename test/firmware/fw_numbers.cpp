// Prints fixed values and a pseudo-random sweep with fw_put_u32 / fw_put_i32
// (test/support/fw_support.cpp), one per line, for test/pipeline/
// test_fw_numbers.py, which compares every line with its own decimal
// formatting of the same values (same generator).
#include <avr/interrupt.h>

#include "fw_support.h"

static uint32_t g_x = 12345u;
static uint32_t next()
{
    // xorshift32 (Marsaglia 2003): 13, 17, 5.
    g_x ^= g_x << 13;
    g_x ^= g_x >> 17;
    g_x ^= g_x << 5;
    return g_x;
}

int main()
{
    fw_uart_begin(1000000);
    static const uint32_t kFixed[] = {0u, 1u, 9u, 10u, 11u, 99u, 100u, 999u, 1000u, 9999u, 10000u, 10001u,
                                      65535u, 65536u, 99999u, 100000u, 999999999u, 1000000000u,
                                      4294967295u};
    for (uint8_t i = 0; i < sizeof kFixed / sizeof kFixed[0]; ++i) {
        fw_puts("u ");
        fw_put_u32(kFixed[i]);
        fw_newline();
        fw_puts("i ");
        fw_put_i32((int32_t)kFixed[i]);
        fw_newline();
    }
    for (uint16_t n = 0; n < 600; ++n) {
        // Every magnitude: shift the 32-bit value right by 0..31.
        const uint32_t v = next() >> (n & 31u);
        fw_puts("u ");
        fw_put_u32(v);
        fw_newline();
        fw_puts("i ");
        fw_put_i32((int32_t)(n & 1u ? v : (uint32_t)0 - v));
        fw_newline();
    }
    fw_puts("end\n");
    fw_stop();
}
