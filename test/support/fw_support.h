// Support for the bare-metal test and benchmark firmware that runs in
// build/mpusim: a UART writer (USART0; USART1 on the ATmega32U4), cycle
// markers and a clean stop.
// Not part of the library (a sketch uses Arduino's Serial instead).
#ifndef FW_SUPPORT_H
#define FW_SUPPORT_H

#include <stdint.h>
#include <avr/io.h>
#include <avr/pgmspace.h>

// Start the UART (USART0, or USART1 on the ATmega32U4), 8N1, transmit only. 1,000,000 baud is exact at 16 MHz with
// U2X (UBRR 1); 115200 has a 2.1 % error, as on every UNO.
void fw_uart_begin(uint32_t baud);

// Buffered mode: fw_putc() queues the byte (256-byte ring) and the USART's
// data-register-empty interrupt sends it, so printing costs the caller a
// few cycles per byte instead of the line time; it waits only when the ring
// is full. Needs global interrupts on. Off (blocking) after fw_uart_begin().
void fw_uart_buffered(bool on);
// Bytes queued and not yet handed to the USART (buffered mode).
uint16_t fw_uart_pending(void);

void fw_putc(char c);
void fw_puts(const char *s);
void fw_puts_P(const char *s_progmem);      // a string in flash (PSTR)
void fw_put_i32(int32_t v);                 // decimal, '-' when negative
void fw_put_u32(uint32_t v);
void fw_put_hex8(uint8_t v);                // two lower-case hex digits
// " key=value": the format test/lib/testlib.py's kv_lines() reads.
void fw_kv(const char *key, int32_t value);
void fw_newline(void);
// "key=value" and a newline: a line of its own (a key may have a prefix
// printed just before it).
void fw_line(const char *key, int32_t value);

// Wait for the last byte to leave, then cli; sleep: build/mpusim ends the
// run with status 0 (simavr stops a core that sleeps with interrupts off).
void fw_stop(void) __attribute__((noreturn));

// GPIOR0 writes are logged by `build/mpusim --markers FILE` as cycle,value.
static inline void fw_mark(uint8_t v) { GPIOR0 = v; }

#endif
