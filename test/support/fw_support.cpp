#include "fw_support.h"

#include <avr/interrupt.h>
#include <avr/sleep.h>

// The UART: USART0 on the ATmega328P, USART1 on the ATmega32U4 (which has
// no USART0; mpusim --mcu atmega32u4 prints USART1). Same register layout.
#ifdef __AVR_ATmega32U4__
#define FW_UCSRA UCSR1A
#define FW_UCSRB UCSR1B
#define FW_UCSRC UCSR1C
#define FW_UBRRH UBRR1H
#define FW_UBRRL UBRR1L
#define FW_UDR UDR1
#define FW_U2X U2X1
#define FW_UCSZ1 UCSZ11
#define FW_UCSZ0 UCSZ10
#define FW_TXEN TXEN1
#define FW_UDRIE UDRIE1
#define FW_UDRE UDRE1
#define FW_UDRE_vect USART1_UDRE_vect
#else
#define FW_UCSRA UCSR0A
#define FW_UCSRB UCSR0B
#define FW_UCSRC UCSR0C
#define FW_UBRRH UBRR0H
#define FW_UBRRL UBRR0L
#define FW_UDR UDR0
#define FW_U2X U2X0
#define FW_UCSZ1 UCSZ01
#define FW_UCSZ0 UCSZ00
#define FW_TXEN TXEN0
#define FW_UDRIE UDRIE0
#define FW_UDRE UDRE0
#define FW_UDRE_vect USART_UDRE_vect
#endif

void fw_uart_begin(uint32_t baud)
{
    // ATmega328P datasheet 20.3.1: UBRR = F_CPU / (8 baud) - 1 with FW_U2X.
    uint16_t ubrr = (uint16_t)((F_CPU / 4 / baud - 1) / 2);
    FW_UCSRA = _BV(FW_U2X);
    FW_UBRRH = (uint8_t)(ubrr >> 8);
    FW_UBRRL = (uint8_t)ubrr;
    FW_UCSRC = _BV(FW_UCSZ1) | _BV(FW_UCSZ0);
    FW_UCSRB = _BV(FW_TXEN);
}

static volatile uint8_t g_ring[256];
static volatile uint8_t g_head;   // next free slot (main code)
static volatile uint8_t g_tail;   // next byte to send (interrupt)
static bool g_buffered;

ISR(FW_UDRE_vect)
{
    if (g_head == g_tail) {
        FW_UCSRB &= (uint8_t)~_BV(FW_UDRIE);   // ring empty: stop the interrupt
        return;
    }
    FW_UDR = g_ring[g_tail];
    g_tail = (uint8_t)(g_tail + 1);
}

void fw_uart_buffered(bool on) { g_buffered = on; }

uint16_t fw_uart_pending(void) { return (uint8_t)(g_head - g_tail); }

void fw_putc(char c)
{
    if (!g_buffered) {
        while (!(FW_UCSRA & _BV(FW_UDRE))) {
        }
        FW_UDR = (uint8_t)c;
        return;
    }
    const uint8_t next = (uint8_t)(g_head + 1);
    while (next == g_tail) {
        // Ring full: wait for the interrupt to make room.
    }
    g_ring[g_head] = (uint8_t)c;
    g_head = next;
    FW_UCSRB |= _BV(FW_UDRIE);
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
    // Digits by repeated subtraction of powers of ten: the AVR has no
    // divider, and a 32-bit division per digit (about 600 cycles each) made
    // one CSV row cost 50,000 cycles. Most fields of a row are small (flags,
    // fault counters): one digit goes out at once, and values below 2^16
    // take 16-bit steps from their own first power of ten (the 1 kHz load
    // test prints 50 rows a second).
    if (v < 10u) {
        fw_putc((char)('0' + (uint8_t)v));
        return;
    }
    if (v <= 0xFFFFu) {
        static const uint16_t kPow10s[4] PROGMEM = {10000u, 1000u, 100u, 10u};
        uint16_t w = (uint16_t)v;
        uint8_t i = 0;
        while (w < pgm_read_word(&kPow10s[i])) ++i;   // w >= 10: stops at 10 at the latest
        for (; i < 4; ++i) {
            const uint16_t p = pgm_read_word(&kPow10s[i]);
            char d = '0';
            while (w >= p) {
                w = (uint16_t)(w - p);
                ++d;
            }
            fw_putc(d);
        }
        fw_putc((char)('0' + (uint8_t)w));
        return;
    }
    static const uint32_t kPow10[9] PROGMEM = {1000000000UL, 100000000UL, 10000000UL,
                                               1000000UL,    100000UL,    10000UL,
                                               1000UL,       100UL,       10UL};
    bool started = false;
    for (uint8_t i = 0; i < 9; ++i) {
        const uint32_t p = pgm_read_dword(&kPow10[i]);
        char d = '0';
        while (v >= p) {
            v -= p;
            ++d;
        }
        if (d != '0' || started) {
            fw_putc(d);
            started = true;
        }
    }
    fw_putc((char)('0' + (uint8_t)v));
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

void fw_line(const char *key, int32_t value)
{
    fw_puts(key);
    fw_putc('=');
    fw_put_i32(value);
    fw_newline();
}

void fw_stop(void)
{
    while (g_buffered && g_head != g_tail) {
    }
    // The simulator takes each byte when UDRn is written, so waiting for the
    // data register to empty is enough before the core stops.
    while (!(FW_UCSRA & _BV(FW_UDRE))) {
    }
    cli();
    set_sleep_mode(SLEEP_MODE_IDLE);
    sleep_enable();
    sleep_cpu();
    for (;;) {
    }
}
