/* Firmware for the interrupt response checks (test/sim/test_int_response.py):
 * Timer2 in CTC mode, no prescaler, raises its compare-match interrupt
 * every 200 cycles from its start (OCR2A = 199): while the core is awake
 * running single-cycle NOPs, once while it sleeps in idle mode, once awake
 * again right after that wake-up, and once pending (interrupts off) when a
 * SEI and a SLEEP follow: the AVR enters the sleep mode and wakes at once. GPIOR0 marks the instant just before the timer starts and the first
 * instruction of the handler (ISR_NAKED: no prologue before the mark):
 *   1 start, awake      2 the handler, awake
 *   3 start, asleep     4 the handler, woken
 *   5 start, awake      6 the handler, awake (after the wake-up)
 *   7 SEI, SLEEP with the interrupt pending   8 the handler
 * 200 at the end (cli; sleep). The distance from 1 to 2 (3 to 4) is the
 * timer's delay plus the interrupt response plus the vector's JMP, the same
 * in every run of this firmware: only the response changes with mpusim's
 * --no-int-response. */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <stdint.h>

static volatile uint8_t mark_in_handler;

ISR(TIMER2_COMPA_vect, ISR_NAKED)
{
	/* GPIOR0 = mark_in_handler without touching SREG or a register the
	 * interrupted code holds: r0 saved through the stack. */
	asm volatile("push r0\n\t"
		     "lds r0, mark_in_handler\n\t"
		     "out %0, r0\n\t"
		     "pop r0\n\t"
		     "reti" :: "I"(_SFR_IO_ADDR(GPIOR0)));
}

static void timer_start(uint8_t mark)
{
	TCCR2B = 0;
	TCNT2 = 0;
	TIFR2 = _BV(OCF2A);
	GPIOR0 = mark;
	TCCR2B = _BV(CS20);   /* no prescaler: one count a cycle */
}

int main(void)
{
	TCCR2A = _BV(WGM21);   /* CTC, TOP = OCR2A */
	OCR2A = 199;
	TIMSK2 = _BV(OCIE2A);
	sei();

	mark_in_handler = 2;
	timer_start(1);
	/* 400 single-cycle instructions: the match comes during them. */
	asm volatile(".rept 400\n\tnop\n\t.endr");
	TCCR2B = 0;

	mark_in_handler = 4;
	set_sleep_mode(SLEEP_MODE_IDLE);
	sleep_enable();
	timer_start(3);
	sleep_cpu();
	TCCR2B = 0;

	mark_in_handler = 6;
	timer_start(5);
	asm volatile(".rept 250\n\tnop\n\t.endr");
	TCCR2B = 0;

	/* The match comes while interrupts are off; it is pending when SEI and
	 * SLEEP run (the instruction after SEI runs before any interrupt). */
	mark_in_handler = 8;
	cli();
	timer_start(9);
	asm volatile(".rept 250\n\tnop\n\t.endr");
	TCCR2B = 0;
	GPIOR0 = 7;
	asm volatile("sei\n\tsleep");
	sleep_disable();

	GPIOR0 = 200;
	cli();
	sleep_cpu();
	for (;;) {
	}
}
