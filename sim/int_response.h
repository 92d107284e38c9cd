/* The AVR's interrupt response time, which simavr 1.6 does not charge
 * (mpusim's default; --no-int-response: simavr's).
 *
 * simavr 1.6 pushes the return address and moves the PC to the vector in no
 * time at all; the JMP at the vector (3 cycles) and the RETI (4) it charges
 * as instructions. The ATmega328P takes 4 cycles to respond (datasheet 6.7,
 * "Interrupt Response Time": the PC pushed, the I bit cleared, the jump to
 * the vector; the ATmega32U4 the same, 4.8), and 4 more when the interrupt
 * wakes the core from a sleep mode, on top of that mode's start-up time
 * (none for idle mode, the only one the library uses). This module adds
 * those cycles to the core's clock as each interrupt is taken, through the
 * vector's own "running" IRQ (raised with 1 on entry, 0 on RETI), so that
 * the timers, the TWI and the profile see them. A profile charges them to
 * the instruction the interrupt came after (sim/README.md). */
#ifndef MPUSIM_INT_RESPONSE_H
#define MPUSIM_INT_RESPONSE_H

#include <stdint.h>
#include <sim_avr.h>

typedef struct int_response {
	avr_t *avr;
	uint64_t step;       /* simulation steps so far (int_response_step()) */
	uint64_t slept_step; /* the last step that slept, if slept */
	int slept;
	uint64_t sleep_op_step; /* the last step that ran a SLEEP, if sleep_op */
	int sleep_op;
} int_response_t;

/* Hook every interrupt vector the MCU's modules registered. Call after
 * avr_init() and the parts' set-up. 0, or -1 if a vector has no IRQ. */
int int_response_init(int_response_t *r, avr_t *avr);
/* Before each simulation step (avr_run()). */
void int_response_step(int_response_t *r);
/* From the core's sleep callback: this step slept. An interrupt taken in
 * it or the next step woke the core (simavr services it once the step that
 * slept has raised it); one taken later did not (a watchdog reset, or an
 * interrupt withdrawn before it was taken, in between). A SLEEP executed
 * with an interrupt already pending does not sleep in simavr, where the
 * AVR enters the sleep mode and wakes at once: an interrupt taken within
 * two steps of a SLEEP is a wake-up too (int_response_step()). */
void int_response_slept(int_response_t *r);

#endif
