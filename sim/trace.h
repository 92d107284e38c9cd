/* Output files of a run: truth, raw samples and firmware markers as CSV,
 * and a VCD of the TWI traffic and the INT pin. A NULL path leaves that
 * output off. */
#ifndef MPUSIM_TRACE_H
#define MPUSIM_TRACE_H

#include <stdint.h>
#include <stdio.h>
#include "motion.h"

typedef struct trace {
	FILE *truth;
	FILE *samples;
	FILE *markers;
	FILE *vcd;
	uint64_t vcd_last;      /* last timestamp written to the VCD */
	int vcd_have_time;
} trace_t;

/* Opens the files that have a path; on failure writes a message to stderr
 * naming the file and returns -1. */
int trace_open(trace_t *tr, const char *truth, const char *samples,
	       const char *markers, const char *vcd);
/* Flushes and closes; returns -1 (with a message) when a write failed. */
int trace_close(trace_t *tr);

void trace_truth(trace_t *tr, const truth_t *t);
/* counts: ax ay az temp gx gy gz */
void trace_sample(trace_t *tr, double t, const int16_t counts[7]);
void trace_marker(trace_t *tr, uint64_t cycle, uint8_t value);

/* VCD signals (one-character identifiers in the file). */
enum {
	VCD_INT_PIN = 0,    /* 1 bit: level of the part's INT pin (PD2, or PD3: --int-pin) */
	VCD_TWI_START,      /* 1 bit: pulses at each START (and repeated START) */
	VCD_TWI_STOP,       /* 1 bit: pulses at each STOP */
	VCD_TWI_ADDR,       /* 8 bits: SLA+R/W byte after a START */
	VCD_TWI_DATA,       /* 8 bits: data byte written or read */
	VCD_TWI_ACK,        /* 1 bit: the part ACKed the last byte */
	VCD_NSIG
};
void trace_vcd(trace_t *tr, uint64_t cycle, int sig, uint32_t value);

#endif
