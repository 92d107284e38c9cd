/* Interrupt response time for simavr 1.6: see int_response.h. */
#include "int_response.h"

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
	r->taken++;
	if (r->slept) {
		r->avr->cycle += WAKE_EXTRA_CYCLES;
		r->woken++;
		r->slept = 0;
	}
}

int int_response_init(int_response_t *r, avr_t *avr)
{
	r->avr = avr;
	r->slept = 0;
	r->taken = r->woken = 0;
	avr_int_table_p table = &avr->interrupts;
	for (int i = 0; i < table->vector_count; i++) {
		avr_int_vector_t *v = table->vector[i];
		if (!v)
			return -1;
		avr_irq_register_notify(v->irq + AVR_INT_IRQ_RUNNING, on_running, r);
	}
	return 0;
}
