/* TWI bus time for simavr 1.6 (see twi_timing.h). */
#include "twi_timing.h"
#include <stdio.h>
#include <string.h>
#include <sim_cycle_timers.h>
#include <sim_io.h>
#include <avr_twi.h>

/* TWCR bits (ATmega328P datasheet 22.9.2). */
enum { TWCR_TWSTA = 1 << 5, TWCR_TWSTO = 1 << 4, TWCR_TWEN = 1 << 2 };

uint32_t twi_timing_period(const twi_timing_t *t)
{
	const uint8_t *d = t->avr->data;
	const uint32_t prescale = 1u << (2u * (d[t->twsr] & 3u));   /* 4^TWPS */
	return 16u + 2u * (uint32_t)d[t->twbr] * prescale;
}

/* simavr's pending TWINT timer of the TWI (param == the module), or NULL. */
static avr_cycle_timer_slot_p pending(twi_timing_t *t)
{
	for (avr_cycle_timer_slot_p s = t->avr->cycle_timers.timer; s; s = s->next)
		if (s->param == t->twi)
			return s;
	return NULL;
}

static void twcr_write(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
	twi_timing_t *t = param;
	const uint64_t now = avr->cycle;
	const avr_cycle_timer_slot_p before = pending(t);
	const uint64_t before_when = before ? before->when : 0;
	const uint8_t was = avr->data[t->twcr];

	t->twcr_write(avr, addr, v, t->twcr_param);

	const uint32_t p = twi_timing_period(t);
	/* A STOP was requested (simavr acts on a rising TWSTO with TWEN): the
	 * STOP condition and the bus free time, one period. */
	if ((v & TWCR_TWSTO) && !(was & TWCR_TWSTO) && (v & TWCR_TWEN)) {
		t->bus_free_at = now + p;
		t->stops++;
	}
	const avr_cycle_timer_slot_p s = pending(t);
	if (!s || (s == before && s->when == before_when))
		return;   /* no new TWINT scheduled by this write */
	uint64_t delay;
	/* simavr acts on a rising TWSTA (a START or repeated START); any other
	 * write that schedules TWINT shifts a byte (simavr 1.6 times an SLA+W
	 * at 0 cycles and the other bytes at 144, so the delay it chose does
	 * not tell them apart). */
	if ((v & TWCR_TWSTA) && !(was & TWCR_TWSTA)) {
		/* START or repeated START: after the bus is free. */
		const uint64_t from = t->bus_free_at > now ? t->bus_free_at : now;
		delay = from - now + p;
		t->starts++;
	} else {
		delay = 9u * (uint64_t)p;
		t->bytes++;
	}
	const avr_cycle_timer_t fn = s->timer;
	avr_cycle_timer_cancel(avr, fn, t->twi);
	avr_cycle_timer_register(avr, delay, fn, t->twi);
}

int twi_timing_init(twi_timing_t *t, avr_t *avr)
{
	memset(t, 0, sizeof *t);
	t->avr = avr;
	for (avr_io_t *io = avr->io_port; io; io = io->next)
		if (io->kind && !strcmp(io->kind, "twi"))
			t->twi = io;
	if (!t->twi) {
		fprintf(stderr, "mpusim: bus time: this core has no TWI module (--no-bus-time runs without it)\n");
		return -1;
	}
	/* The data addresses, from the module (the same on both MCUs). */
	const avr_twi_t *twi = t->twi;
	t->twcr = twi->twen.reg;   /* TWEN is a TWCR bit */
	t->twbr = twi->r_twbr;
	t->twsr = twi->twps.reg;   /* TWPS are TWSR bits */
	const avr_io_addr_t a = AVR_DATA_TO_IO(t->twcr);
	if (!avr->io[a].w.c) {
		fprintf(stderr, "mpusim: bus time: TWCR (0x%02x) has no simavr handler (--no-bus-time runs without it)\n", t->twcr);
		return -1;
	}
	t->twcr_write = avr->io[a].w.c;
	t->twcr_param = avr->io[a].w.param;
	/* Installed in simavr's table directly: avr_register_io_write refuses
	 * a second handler for an address. */
	avr->io[a].w.c = twcr_write;
	avr->io[a].w.param = t;
	return 0;
}
