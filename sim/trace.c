#include <errno.h>
#include <string.h>
#include "trace.h"

static FILE *open_out(const char *path, const char *what)
{
	FILE *f = fopen(path, "w");
	if (!f)
		fprintf(stderr, "mpusim: cannot write %s file %s: %s\n", what, path, strerror(errno));
	else
		setvbuf(f, NULL, _IOFBF, 1 << 16);
	return f;
}

static const struct { const char *name; int bits; } vcd_sig[VCD_NSIG] = {
	{ "mpu_int", 1 }, { "twi_start", 1 }, { "twi_stop", 1 },
	{ "twi_addr", 8 }, { "twi_data", 8 }, { "twi_ack", 1 },
};

int trace_open(trace_t *tr, const char *truth, const char *samples,
	       const char *markers, const char *vcd)
{
	memset(tr, 0, sizeof(*tr));
	if (truth) {
		if (!(tr->truth = open_out(truth, "truth")))
			return -1;
		fputs("t,roll,pitch,yaw,fx,fy,fz,wx,wy,wz,lin_x,lin_y,lin_z\n", tr->truth);
	}
	if (samples) {
		if (!(tr->samples = open_out(samples, "samples")))
			return -1;
		fputs("t,ax,ay,az,temp,gx,gy,gz\n", tr->samples);
	}
	if (markers) {
		if (!(tr->markers = open_out(markers, "markers")))
			return -1;
		fputs("cycle,value\n", tr->markers);
	}
	if (vcd) {
		if (!(tr->vcd = open_out(vcd, "VCD")))
			return -1;
		/* One VCD time unit is one AVR cycle at 16 MHz = 62.5 ns; VCD
		 * wants a power of ten, so the scale is 1 ns with timestamps
		 * = cycle * 62.5 rounded (exact for even cycles). */
		fputs("$comment mpusim: TWI messages and INT pin $end\n"
		      "$timescale 1ns $end\n$scope module mpu6050 $end\n", tr->vcd);
		for (int i = 0; i < VCD_NSIG; i++)
			fprintf(tr->vcd, "$var wire %d %c %s $end\n", vcd_sig[i].bits, 'A' + i,
				vcd_sig[i].name);
		fputs("$upscope $end\n$enddefinitions $end\n#0\n$dumpvars\n", tr->vcd);
		for (int i = 0; i < VCD_NSIG; i++) {
			if (vcd_sig[i].bits == 1)
				fprintf(tr->vcd, "0%c\n", 'A' + i);
			else
				fprintf(tr->vcd, "b0 %c\n", 'A' + i);
		}
		fputs("$end\n", tr->vcd);
		tr->vcd_have_time = 1;
	}
	return 0;
}

static int close_one(FILE **f, const char *what)
{
	int bad = 0;
	if (*f) {
		if (ferror(*f) || fclose(*f) != 0) {
			fprintf(stderr, "mpusim: error writing the %s file\n", what);
			bad = 1;
		}
		*f = NULL;
	}
	return bad;
}

int trace_close(trace_t *tr)
{
	int bad = close_one(&tr->truth, "truth") | close_one(&tr->samples, "samples") |
		  close_one(&tr->markers, "markers") | close_one(&tr->vcd, "VCD");
	return bad ? -1 : 0;
}

void trace_truth(trace_t *tr, const truth_t *t)
{
	if (!tr->truth)
		return;
	fprintf(tr->truth, "%.7f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
		t->t, t->roll, t->pitch, t->yaw, t->f[0], t->f[1], t->f[2],
		t->w[0], t->w[1], t->w[2], t->lin[0], t->lin[1], t->lin[2]);
}

void trace_sample(trace_t *tr, double t, const int16_t c[7])
{
	if (!tr->samples)
		return;
	fprintf(tr->samples, "%.7f,%d,%d,%d,%d,%d,%d,%d\n", t,
		c[0], c[1], c[2], c[3], c[4], c[5], c[6]);
}

void trace_marker(trace_t *tr, uint64_t cycle, uint8_t value)
{
	if (tr->markers)
		fprintf(tr->markers, "%llu,%u\n", (unsigned long long)cycle, value);
}

void trace_vcd(trace_t *tr, uint64_t cycle, int sig, uint32_t value)
{
	if (!tr->vcd)
		return;
	uint64_t ns = (cycle * 125 + 1) / 2;
	if (ns != tr->vcd_last) {
		fprintf(tr->vcd, "#%llu\n", (unsigned long long)ns);
		tr->vcd_last = ns;
	}
	if (vcd_sig[sig].bits == 1) {
		fprintf(tr->vcd, "%c%c\n", value ? '1' : '0', 'A' + sig);
	} else {
		char b[9];
		for (int i = 0; i < 8; i++)
			b[i] = (value >> (7 - i)) & 1 ? '1' : '0';
		b[8] = 0;
		fprintf(tr->vcd, "b%s %c\n", b, 'A' + sig);
	}
}
