#include "fw_bench.h"

#include <avr/pgmspace.h>

#include "fw_support.h"

void fw_bench_stage(uint8_t id, const char *nameP)
{
    fw_puts_P(PSTR("stage "));
    fw_put_u32(id);
    fw_putc(' ');
    fw_puts_P(nameP);
    fw_newline();
}
