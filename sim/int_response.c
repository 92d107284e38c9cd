/* Interrupt response time for simavr 1.6: see int_response.h. */
#include "int_response.h"

#define OPCODE_SLEEP 0x9588
#define SMCR 0x53      /* data address, ATmega328P and 32U4 alike */
#define SMCR_SE 0x01   /* sleep enable: without it SLEEP is a NOP */

void int_response_step(int_response_t *r)
{
	r->step++;
	/* A SLEEP about to run (sleep enabled): with an interrupt pending
	 * simavr does not sleep and takes the interrupt one instruction later
	 * (its latency after SEI), two steps after this one, where the AVR
	 * enters the sleep mode and wakes at once. */
	const avr_t *avr = r->avr;
	if (avr->state == cpu_Running && avr->pc + 1 <= avr->flashend && (avr->data[SMCR] & SMCR_SE) &&
	    (uint16_t)(avr->flash[avr->pc] | (avr->flash[avr->pc + 1] << 8)) == OPCODE_SLEEP) {
		r->sleep_op = 1;
		r->sleep_op_step = r->step;
	}
}

#include <sim_interrupts.h>
#include <sim_irq.h>

/* Datasheet 6.7 (ATmega328P), 4.8 (ATmega32U4). */
#define RESPONSE_CYCLES 4
#define WAKE_EXTRA_CYCLES 4

static void on_running(struct avr_irq_t *irq, uint32_t value, void *param)
{
	(void)irq;
	int_response_t *r = param;
	if (!value)
		return;   /* RETI: its 4 cycles are simavr's own */
	r->avr->cycle += RESPONSE_CYCLES;
	const int woke = (r->slept && r->step - r->slept_step <= 1) ||
			 (r->sleep_op && r->step - r->sleep_op_step <= 2);
	r->slept = r->sleep_op = 0;
	if (woke)
		r->avr->cycle += WAKE_EXTRA_CYCLES;
}

void int_response_slept(int_response_t *r)
{
	/* simavr sleeps on a SLEEP whatever SMCR.SE says; the AVR only with it
	 * set (without, SLEEP is a NOP and nothing wakes). */
	if (!r->avr || !(r->avr->data[SMCR] & SMCR_SE))
		return;
	r->slept = 1;
	r->slept_step = r->step;
}

int int_response_init(int_response_t *r, avr_t *avr)
{
	r->avr = avr;
	r->slept = 0;
	r->step = r->slept_step = r->sleep_op_step = 0;
	r->sleep_op = 0;
	avr_int_table_p table = &avr->interrupts;
	for (int i = 0; i < table->vector_count; i++) {
		avr_int_vector_t *v = table->vector[i];
		if (!v)
			return -1;
		avr_irq_register_notify(v->irq + AVR_INT_IRQ_RUNNING, on_running, r);
	}
	return 0;
}
