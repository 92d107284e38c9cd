/* libFuzzer target: the simulator's scenario reader (sim/scenario.c,
 * compiled into this program unchanged).
 *
 * Each input is written to an in-memory file (memfd) and read with
 * scenario_load() by its /proc/self/fd path. Checks on top of the
 * sanitizers: a refused file gets "PATH:LINE: message" with LINE within the
 * input's lines (or "PATH: message"); an accepted one has at least one
 * keyframe, strictly increasing finite times, finite values, and fault
 * windows with a known kind and start < end. */
#define _GNU_SOURCE
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "scenario.h"

static int fd = -1;
static char path[64];

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	fd = memfd_create("scenario", 0);
	if (fd < 0)
		abort();
	snprintf(path, sizeof path, "/proc/self/fd/%d", fd);
	return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	if (ftruncate(fd, 0) != 0 || pwrite(fd, data, size, 0) != (ssize_t)size)
		abort();
	long lines = 1;
	for (size_t i = 0; i < size; i++)
		lines += data[i] == '\n';

	scenario_t sc;
	char err[512];
	err[0] = '\0';
	if (scenario_load(&sc, path, err, sizeof err) != 0) {
		size_t n = strlen(path);
		if (strncmp(err, path, n) != 0 || err[n] != ':')
			abort();
		const char *p = err + n + 1;
		if (*p >= '0' && *p <= '9') {
			char *end;
			long line = strtol(p, &end, 10);
			if (line < 1 || line > lines || *end != ':' || end[1] != ' ' || end[2] == '\0')
				abort();
		} else if (*p != ' ' || p[1] == '\0') {
			abort();
		}
		return 0;
	}
	if (sc.nkf < 1 || !sc.kf)
		abort();
	for (int i = 0; i < sc.nkf; i++) {
		for (int c = 0; c < SC_NCOLS; c++)
			if (!isfinite(sc.kf[i].v[c]))
				abort();
		if (sc.kf[i].v[COL_T] < 0 || (i > 0 && !(sc.kf[i].v[COL_T] > sc.kf[i - 1].v[COL_T])))
			abort();
	}
	for (int i = 0; i < sc.nfaults; i++) {
		const fault_t *f = &sc.faults[i];
		if (f->kind < 0 || f->kind >= FAULT_KIND_COUNT || !(f->start_s < f->end_s) ||
		    !isfinite(f->start_s) || !isfinite(f->end_s) || !isfinite(f->arg))
			abort();
	}
	scenario_free(&sc);
	return 0;
}
