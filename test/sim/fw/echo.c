/* Firmware for the --serial-in checks: UART0 at 117,647 baud (U2X0,
 * UBRR0 16: 1,360 cycles a character), receiver switched on 5 ms after
 * reset (bytes sent before must wait). The receive interrupt stamps every
 * byte with the cycle it arrived at; after byte 0x04 (or 32 bytes) all are
 * printed, "r HH CCCCCCCC" (hex), and the run ends (cli; sleep). Timer1
 * counts cycles (prescaler 1, overflows counted). */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <stdint.h>

static volatile uint16_t ovf;
static volatile uint8_t n_rx;
static uint8_t rx_byte[32];
static uint32_t rx_at[32];

ISR(TIMER1_OVF_vect)
{
	ovf++;
}


static uint32_t now(void)
{
	uint8_t s = SREG;
	cli();
	uint16_t lo = TCNT1;
	uint16_t hi = ovf;
	if ((TIFR1 & (1 << TOV1)) && lo < 0x8000)
		hi++;
	SREG = s;
	return ((uint32_t)hi << 16) | lo;
}

ISR(USART_RX_vect)
{
	uint32_t t = now();
	uint8_t b = UDR0;
	if (n_rx < 32) {
		rx_byte[n_rx] = b;
		rx_at[n_rx] = t;
		n_rx++;
	}
}

static void tx(char c)
{
	while (!(UCSR0A & (1 << UDRE0))) {
	}
	UDR0 = (uint8_t)c;
}

static void hex(uint32_t v, uint8_t digits)
{
	while (digits--) {
		uint8_t d = (uint8_t)((v >> (4 * digits)) & 15u);
		tx((char)(d < 10 ? '0' + d : 'a' + d - 10));
	}
}

int main(void)
{
	TCCR1A = 0;
	TCCR1B = (1 << CS10);
	TIMSK1 = (1 << TOIE1);
	sei();
	UCSR0A = (1 << U2X0);
	UBRR0 = 16;
	UCSR0C = (1 << UCSZ01) | (1 << UCSZ00);
	UCSR0B = (1 << TXEN0);
	while (now() < 80000UL) {   /* 5 ms: the receiver is still off */
	}
	UCSR0B = (1 << TXEN0) | (1 << RXEN0) | (1 << RXCIE0);
	while (n_rx < 32 && (n_rx == 0 || rx_byte[n_rx - 1] != 0x04)) {
	}
	for (uint8_t i = 0; i < n_rx; i++) {
		tx('r');
		tx(' ');
		hex(rx_byte[i], 2);
		tx(' ');
		hex(rx_at[i], 8);
		tx('\n');
	}
	while (!(UCSR0A & (1 << TXC0)) || !(UCSR0A & (1 << UDRE0))) {
	}
	cli();
	sleep_enable();
	sleep_cpu();
	for (;;) {
	}
}
