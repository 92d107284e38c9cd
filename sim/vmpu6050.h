/* The virtual MPU-6050: register map, I2C slave on simavr's TWI, sample
 * clock, FIFO and INT pin. Written from the MPU-6000/MPU-6050 Product
 * Specification rev 3.4 and the Register Map RM-MPU-6000A-00 rev 4.2
 * (section numbers below refer to the register map). */
#ifndef MPUSIM_VMPU6050_H
#define MPUSIM_VMPU6050_H

#include <stdint.h>
#include <sim_avr.h>
#include <sim_irq.h>
#include "motion.h"
#include "noise.h"
#include "scenario.h"
#include "trace.h"

#define VMPU_NREGS 128
#define VMPU_FIFO_SIZE 1024
#define VMPU_CPU_HZ 16000000ULL

typedef struct vmpu {
	avr_t *avr;
	const scenario_t *sc;
	trace_t *tr;
	motion_t motion;
	avr_irq_t *irq;             /* our two TWI IRQs (input, output) */
	avr_irq_t *int_pin;         /* PD2, PD3 or PE6 (--int-pin; a second part the other) */
	uint8_t addr7;

	uint8_t reg[VMPU_NREGS];
	int16_t internal[7];        /* newest sample: ax ay az temp gx gy gz */
	int copy_pending;           /* a sample arrived during a transaction */

	/* bus */
	int selected;               /* 0 idle, 1 addressed for write, 2 for read */
	int first_write;            /* next written byte is the register pointer */
	uint8_t ptr;
	int last_read;              /* register read last in this transaction, -1 */
	uint16_t count_latch;       /* FIFO count latched by reading FIFO_COUNTH */

	/* FIFO */
	uint8_t fifo[VMPU_FIFO_SIZE];
	uint16_t fifo_head, fifo_count;

	/* INT pin */
	int pin_level;
	int pulse_active, latched_active;

	/* sample clock */
	uint64_t next_accel_cycle;
	int16_t accel_hold[3];
	uint64_t samples;           /* samples produced while awake */
	uint64_t ticks;
	double clock_scale;         /* 1 + clock_ppm 1e-6: the part's clock against the AVR's */
	double tick_frac;           /* the fraction of a cycle the last tick carried */

	prng_t noise, spikes;
	uint8_t *reset_done;        /* per fault: reset fault already applied */
	uint8_t vcd_pulse;          /* start/stop VCD pulse to lower */
} vmpu_t;

/* Attach the part to the AVR's TWI 0 and its INT pin to port int_port, bit
 * int_bit (e.g. 'D', 2: Arduino pin 2 on the UNO, INT0; 'E', 6: pin 7 on the
 * Leonardo, INT6), address 0x68 or 0x69, start its sample clock. Returns 0,
 * or -1 on allocation failure. */
int vmpu_init(vmpu_t *m, avr_t *avr, const scenario_t *sc, uint8_t addr7, char int_port,
	      int int_bit, trace_t *tr, uint64_t seed);

#endif
