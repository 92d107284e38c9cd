// result()'s division-free conversions against the divisions they replace,
// on the AVR: MPU6050Gravity::countsToMg (every shift 11..14) and umToMm,
// over edge values and a pseudo-random sweep of the whole range.
// Prints "conv checked=N mg_bad=N mm_bad=N" and the first mismatch of each.
#include "MPU6050Gravity.h"
#include "fw_support.h"

static uint32_t rng = 12345u;
static uint32_t next()
{
    rng = rng * 1103515245u + 12345u;   // LCG, full 32-bit period
    return rng;
}

static uint32_t checked, mgBad, mmBad;

static void checkMg(int32_t c, uint8_t sh)
{
    ++checked;
    const int32_t got = MPU6050Gravity::countsToMg(c, sh);
    // In 64 bits: c * 1000 leaves int32 above |c| = 2^31 / 1000.
    const int64_t num = (int64_t)c * 1000;
    const int64_t den = (int64_t)1 << sh;
    const int32_t want = (int32_t)(num >= 0 ? (num + den / 2) / den : -((-num + den / 2) / den));
    if (got != want && mgBad++ == 0) {
        fw_kv("# mg_first counts", c);
        fw_kv(" shift", sh);
        fw_kv(" got", got);
        fw_kv(" want", want);
        fw_newline();
    }
}

static void checkMm(int32_t um)
{
    ++checked;
    const int32_t got = MPU6050Gravity::umToMm(um);
    // The reference in 64 bits: INT32_MIN and the values near it need it.
    const int64_t v = um;
    const int64_t want64 = v >= 0 ? (v + 500) / 1000 : -((-v + 500) / 1000);
    if (got != (int32_t)want64 && mmBad++ == 0) {
        fw_kv("# mm_first um", um);
        fw_kv(" got", got);
        fw_kv(" want", (int32_t)want64);
        fw_newline();
    }
}

int main(void)
{
    fw_uart_begin(1000000);
    static const int32_t edges[] = {0, 1, -1, 499, 500, 501, -499, -500, -501, 999, 1000, 1500,
                                    -1500, 2499, 2500, -2500, 32767, -32768, 65535, 1048575,
                                    8388607, -8388608, 16777215, -16777215, 2147483647,
                                    -2147483647, (int32_t)0x80000000u, 2147483147, 2147482647};
    for (uint8_t i = 0; i < sizeof edges / sizeof edges[0]; ++i) {
        checkMm(edges[i]);
        if (edges[i] < 16777216 && edges[i] > -16777216) {
            for (uint8_t sh = 11; sh <= 14; ++sh) checkMg(edges[i], sh);
        }
    }
    // Around every rounding edge of mg at each shift near zero, and of mm.
    for (int32_t c = -4200; c <= 4200; ++c) {
        for (uint8_t sh = 11; sh <= 14; ++sh) checkMg(c, sh);
        checkMm(c);
    }
    for (uint16_t i = 0; i < 6000; ++i) {
        const uint32_t r = next();
        checkMm((int32_t)r);
        checkMm((int32_t)(r >> (r & 31u)) * ((r & 1u) ? -1 : 1));
        const int32_t c = (int32_t)(r >> 8) - 8388608;   // -2^23 .. 2^23
        checkMg(c, (uint8_t)(11u + (r & 3u)));
    }
    fw_puts_P(PSTR("conv"));
    fw_kv(" checked", (int32_t)checked);
    fw_kv(" mg_bad", (int32_t)mgBad);
    fw_kv(" mm_bad", (int32_t)mmBad);
    fw_newline();
    fw_stop();
}
