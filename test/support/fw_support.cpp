#include "fw_support.h"

#include <avr/interrupt.h>
#include <avr/sleep.h>

void fw_uart_begin(uint32_t baud)
{
    // ATmega328P datasheet 20.3.1: UBRR = F_CPU / (8 baud) - 1 with U2X0.
    uint16_t ubrr = (uint16_t)((F_CPU / 4 / baud - 1) / 2);
    UCSR0A = _BV(U2X0);
    UBRR0H = (uint8_t)(ubrr >> 8);
    UBRR0L = (uint8_t)ubrr;
    UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);
    UCSR0B = _BV(TXEN0);
}

void fw_putc(char c)
{
    while (!(UCSR0A & _BV(UDRE0))) {
    }
    UDR0 = (uint8_t)c;
}

void fw_puts(const char *s)
{
    while (*s) fw_putc(*s++);
}

void fw_puts_P(const char *s)
{
    char c;
    while ((c = (char)pgm_read_byte(s++)) != 0) fw_putc(c);
}

void fw_put_u32(uint32_t v)
{
    char buf[11];
    uint8_t n = 0;
    do {
        buf[n++] = (char)('0' + v % 10u);
        v /= 10u;
    } while (v);
    while (n) fw_putc(buf[--n]);
}

void fw_put_i32(int32_t v)
{
    if (v < 0) {
        fw_putc('-');
        fw_put_u32((uint32_t)0 - (uint32_t)v);   // also right for INT32_MIN
    } else {
        fw_put_u32((uint32_t)v);
    }
}

void fw_put_hex8(uint8_t v)
{
    static const char digits[] = "0123456789abcdef";
    fw_putc(digits[v >> 4]);
    fw_putc(digits[v & 15]);
}

void fw_kv(const char *key, int32_t value)
{
    fw_putc(' ');
    fw_puts(key);
    fw_putc('=');
    fw_put_i32(value);
}

void fw_newline(void) { fw_putc('\n'); }

void fw_stop(void)
{
    // The simulator takes each byte when UDR0 is written, so waiting for the
    // data register to empty is enough before the core stops.
    while (!(UCSR0A & _BV(UDRE0))) {
    }
    cli();
    set_sleep_mode(SLEEP_MODE_IDLE);
    sleep_enable();
    sleep_cpu();
    for (;;) {
    }
}
