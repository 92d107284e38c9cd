/* TWI bus time for simavr 1.6 (mpusim's default; --no-bus-time: simavr's).
 *
 * simavr 1.6 raises TWINT 144 cycles (9 us) after an address or data byte
 * is started and at once after a START or an SLA+W, whatever TWBR and TWPS
 * say, so the driver's 14-byte burst takes about 3,300 cycles from SLA+W
 * to STOP where a 400 kHz bus needs 6,160 for its bytes alone
 * (test/sim/test_bus_time.py prints both). This module times the bus as
 * the ATmega328P's TWI does (datasheet 22.5.2: one SCL period is 16 + 2
 * TWBR 4^TWPS CPU cycles, the same on the ATmega32U4, 20.5.2):
 *   - an address or data byte: 9 periods (8 bits and the acknowledge);
 *   - a START or repeated START: 1 period, after the bus is free;
 *   - a STOP: the bus is free 1 period after it is requested.
 * It does so by moving simavr's own TWINT timer: the status codes, the
 * messages to the parts and the order of events stay simavr's. Not modelled:
 * clock stretching by a slave (the MPU-6050 does not stretch), TWSTO staying
 * set until the STOP is sent (simavr clears it at once), arbitration. */
#ifndef MPUSIM_TWI_TIMING_H
#define MPUSIM_TWI_TIMING_H

#include <stdint.h>
#include <sim_avr.h>

typedef struct twi_timing {
	avr_t *avr;
	void *twi;                /* simavr's TWI module: the param of its TWINT timer */
	avr_io_write_t twcr_write; /* simavr's TWCR handler, called first */
	void *twcr_param;
	uint16_t twcr, twbr, twsr; /* data addresses */
	uint64_t bus_free_at;     /* cycle at which the last STOP has freed the bus */
	uint64_t bytes, starts, stops; /* counts, for a test's sanity checks */
} twi_timing_t;

/* Install the model on AVR's TWI. Returns 0, or -1 with a message on
 * stderr when the core has no TWI module or its TWCR has no handler. */
int twi_timing_init(twi_timing_t *t, avr_t *avr);

/* One SCL period in CPU cycles at the current TWBR and TWPS. */
uint32_t twi_timing_period(const twi_timing_t *t);

#endif
