/* Firmware for the cycle-accounting checks: marks GPIOR0, busy-waits a
 * known number of cycles, then sleeps (idle mode) between Timer1 compare
 * interrupts at 1 kHz for a fixed count, and stops with cli; sleep.
 *   marker 1 -> marker 2: exactly BUSY_CYCLES of busy loop (+ marker cost)
 *   then N_WAKEUPS sleeps of ~1 ms each, marker 3 at the end. */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <stdint.h>

#define N_WAKEUPS 500

static volatile uint16_t ticks;

ISR(TIMER1_COMPA_vect)
{
	ticks++;
}

int main(void)
{
	GPIOR0 = 1;
	/* __builtin_avr_delay_cycles is exact: 100000 cycles. */
	__builtin_avr_delay_cycles(100000);
	GPIOR0 = 2;
	/* Timer1 CTC, prescaler 1, OCR1A 15999: a compare every 16000 cycles. */
	OCR1A = 15999;
	TCCR1A = 0;
	TCCR1B = (1 << WGM12) | (1 << CS10);
	TIMSK1 = (1 << OCIE1A);
	set_sleep_mode(SLEEP_MODE_IDLE);
	sei();
	while (ticks < N_WAKEUPS) {
		sleep_enable();
		sleep_cpu();
		sleep_disable();
	}
	GPIOR0 = 3;
	cli();
	sleep_enable();
	sleep_cpu();
	for (;;) {
	}
}
