#include "drv_check.h"

#include <avr/interrupt.h>

#include "fw_support.h"

void drv_start()
{
    fw_uart_begin(1000000);
    sei();
    TCCR1A = 0;
    TCCR1B = _BV(CS12);   // 16 us per tick
}

Mpu6050Config drv_config_1khz()
{
    Mpu6050Config c;
    c.dlpf = 1;
    c.sampleRateDivider = 0;
    return c;
}

void drv_fail(const char *what, MpuStatus st)
{
    fw_puts(" error=");
    fw_puts(what);
    fw_puts(" status=");
    fw_puts_P(mpuStatusName(st));
    fw_newline();
    fw_stop();
}

void drv_ok(MpuStatus st, const char *what)
{
    if (st != MpuStatus::Ok) drv_fail(what, st);
}

void drv_kv(const char *key, MpuStatus st)
{
    fw_putc(' ');
    fw_puts(key);
    fw_putc('=');
    fw_puts_P(mpuStatusName(st));
}

void drv_line(const char *key, MpuStatus st)
{
    fw_puts(key);
    fw_putc('=');
    fw_puts_P(mpuStatusName(st));
    fw_newline();
}

void drv_counters(const MPU6050Device &d)
{
    fw_kv("drdy", d.dataReadyCount());
    fw_kv("completed", d.completedCount());
    fw_kv("overrun", d.overrunCount());
    fw_kv("dropped", d.droppedCount());
    fw_kv("errors", d.errorCount());
}

void drv_autoread_200ms(MPU6050Device &d, const char *tag)
{
    uint16_t got = 0;
    Mpu6050Raw s;
    TCNT1 = 0;
    while (TCNT1 < 12500) {   // 200 ms at 16 us a tick
        if (d.pollSample(s) == MpuStatus::Ok) ++got;
    }
    fw_puts("case=");
    fw_puts(tag);
    fw_kv("drdy", d.dataReadyCount());
    fw_kv("completed", d.completedCount());
    fw_kv("got", got);
    fw_newline();
}
