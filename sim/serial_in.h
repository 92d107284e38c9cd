/* --serial-in FILE: bytes for the firmware's UART receiver, each line at
 * its own simulated time. Format (sim/README.md): a header line "t,text",
 * then one "SECONDS,TEXT" per line, times non-decreasing; TEXT is every
 * character after the first comma, with the escapes \n \r \t \\ and \xHH
 * (two hex digits). Blank lines and lines starting with '#' are skipped.
 * Strict: any defect is reported as "FILE:LINE: what" and the file is
 * refused as a whole. */
#ifndef MPUSIM_SERIAL_IN_H
#define MPUSIM_SERIAL_IN_H

#include <stddef.h>
#include <stdint.h>

typedef struct serial_byte {
	double t_s;      /* earliest time it may be delivered */
	uint8_t value;
} serial_byte_t;

typedef struct serial_in {
	serial_byte_t *bytes;
	size_t count;
} serial_in_t;

/* 0 on success; else -1 with "FILE:LINE: what" (or "FILE: what") in err. */
int serial_in_load(serial_in_t *s, const char *path, char *err, size_t errlen);
void serial_in_free(serial_in_t *s);

#endif
