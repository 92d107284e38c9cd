/* The virtual MPU-6050. See vmpu6050.h and sim/README.md. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <avr_ioport.h>
#include <avr_twi.h>
#include <sim_cycle_timers.h>
#include <sim_io.h>
#include "vmpu6050.h"

/* Register addresses (RM-MPU-6000A-00 section 3, register map). */
enum {
	R_XA_OFFS_H = 0x06,         /* 0x06..0x0B, undocumented user offsets */
	R_SELF_TEST_X = 0x0D,       /* 0x0D..0x10, factory trim (RM 4.1) */
	R_SELF_TEST_A = 0x10,
	R_XG_OFFS_USRH = 0x13,      /* 0x13..0x18 */
	R_SMPLRT_DIV = 0x19,
	R_CONFIG = 0x1A,
	R_GYRO_CONFIG = 0x1B,
	R_ACCEL_CONFIG = 0x1C,
	R_FIFO_EN = 0x23,
	R_I2C_MST_STATUS = 0x36,
	R_INT_PIN_CFG = 0x37,
	R_INT_ENABLE = 0x38,
	R_INT_STATUS = 0x3A,
	R_ACCEL_XOUT_H = 0x3B,      /* 0x3B..0x48: accel, temp, gyro */
	R_EXT_SENS_DATA_23 = 0x60,
	R_SIGNAL_PATH_RESET = 0x68,
	R_USER_CTRL = 0x6A,
	R_PWR_MGMT_1 = 0x6B,
	R_FIFO_COUNTH = 0x72,
	R_FIFO_COUNTL = 0x73,
	R_FIFO_R_W = 0x74,
	R_WHO_AM_I = 0x75,
};

/* Bits (RM-MPU-6000A-00 4.x). */
#define PWR1_DEVICE_RESET 0x80
#define PWR1_SLEEP 0x40
#define USER_FIFO_EN 0x40
#define USER_FIFO_RESET 0x04
#define USER_I2C_MST_RESET 0x02
#define USER_SIG_COND_RESET 0x01
#define PIN_INT_LEVEL 0x80
#define PIN_LATCH_INT_EN 0x20
#define PIN_INT_RD_CLEAR 0x10
#define INT_FIFO_OFLOW 0x10
#define INT_DATA_RDY 0x01
/* Self-test enables, bits 7..5 of GYRO_CONFIG and ACCEL_CONFIG: X, Y, Z
 * (RM 4.4, 4.5). */
#define ST_X 0x80

/* 50 us INT pulse when LATCH_INT_EN = 0 (RM 4.15): 800 cycles at 16 MHz. */
#define PULSE_CYCLES 800

/* Sensitivities (Product Specification 6.1, 6.2). */
static const double accel_lsb_per_g[4] = { 16384, 8192, 4096, 2048 };
static const double gyro_lsb_per_dps[4] = { 131, 65.5, 32.8, 16.4 };
/* DLPF bandwidths in Hz (RM 4.3); cfg 7 is reserved: treated as cfg 0. */
static const double accel_bw_hz[8] = { 260, 184, 94, 44, 21, 10, 5, 260 };
static const double gyro_bw_hz[8] = { 256, 188, 98, 42, 20, 10, 5, 256 };
/* Noise densities (Product Specification 6.1, 6.2). */
#define ACCEL_NOISE_G_PER_RTHZ 400e-6
#define GYRO_NOISE_DPS_PER_RTHZ 0.005

static double now_s(uint64_t cycle)
{
	return (double)cycle / (double)VMPU_CPU_HZ;
}

static int fault_active(const vmpu_t *m, int kind, double t, double *arg)
{
	for (int i = 0; i < m->sc->nfaults; i++) {
		const fault_t *f = &m->sc->faults[i];
		if (f->kind == kind && t >= f->start_s && t < f->end_s) {
			if (arg)
				*arg = f->arg;
			return 1;
		}
	}
	return 0;
}

/* ---- INT pin ------------------------------------------------------------ */

static void pin_update(vmpu_t *m)
{
	uint8_t cfg = m->reg[R_INT_PIN_CFG];
	int active = (cfg & PIN_LATCH_INT_EN) ? m->latched_active : m->pulse_active;
	int level = (cfg & PIN_INT_LEVEL) ? !active : active;
	if (level != m->pin_level) {
		m->pin_level = level;
		avr_raise_irq(m->int_pin, level);
		trace_vcd(m->tr, m->avr->cycle, VCD_INT_PIN, level);
	}
}

static avr_cycle_count_t pulse_end(avr_t *avr, avr_cycle_count_t when, void *param)
{
	(void)avr;
	(void)when;
	vmpu_t *m = param;
	m->pulse_active = 0;
	pin_update(m);
	return 0;
}

static void int_event(vmpu_t *m, uint8_t bits, int suppress_data_rdy)
{
	m->reg[R_INT_STATUS] |= bits;
	uint8_t fire = bits & m->reg[R_INT_ENABLE] & (INT_DATA_RDY | INT_FIFO_OFLOW);
	if (suppress_data_rdy)
		fire &= ~INT_DATA_RDY;
	if (!fire)
		return;
	if (m->reg[R_INT_PIN_CFG] & PIN_LATCH_INT_EN) {
		m->latched_active = 1;
	} else {
		avr_cycle_timer_cancel(m->avr, pulse_end, m);
		m->pulse_active = 1;
		avr_cycle_timer_register(m->avr, PULSE_CYCLES, pulse_end, m);
	}
	pin_update(m);
}

static void int_clear(vmpu_t *m)
{
	m->reg[R_INT_STATUS] = 0;
	if (m->latched_active) {
		m->latched_active = 0;
		pin_update(m);
	}
}

/* ---- FIFO (RM 4.7, 4.17, 4.30..4.32) ------------------------------------ */

static void fifo_clear(vmpu_t *m)
{
	m->fifo_head = 0;
	m->fifo_count = 0;
}

static int fifo_push(vmpu_t *m, const uint8_t *b, int n)
{
	int overflow = 0;
	if (m->fifo_count + n > VMPU_FIFO_SIZE) {
		/* Drop the oldest bytes to make room. */
		int drop = m->fifo_count + n - VMPU_FIFO_SIZE;
		m->fifo_head = (m->fifo_head + drop) % VMPU_FIFO_SIZE;
		m->fifo_count -= drop;
		overflow = 1;
	}
	for (int i = 0; i < n; i++)
		m->fifo[(m->fifo_head + m->fifo_count++) % VMPU_FIFO_SIZE] = b[i];
	return overflow;
}

static uint8_t fifo_pop(vmpu_t *m)
{
	/* Reading an empty FIFO returns 0 (documented choice). */
	if (!m->fifo_count)
		return 0;
	uint8_t v = m->fifo[m->fifo_head];
	m->fifo_head = (m->fifo_head + 1) % VMPU_FIFO_SIZE;
	m->fifo_count--;
	return v;
}

/* ---- registers ---------------------------------------------------------- */

static void copy_out(vmpu_t *m)
{
	for (int i = 0; i < 7; i++) {
		m->reg[R_ACCEL_XOUT_H + 2 * i] = (uint8_t)((uint16_t)m->internal[i] >> 8);
		m->reg[R_ACCEL_XOUT_H + 2 * i + 1] = (uint8_t)m->internal[i];
	}
	m->copy_pending = 0;
}

/* Clear data registers: mask bit 0 accel, 1 temp, 2 gyro. */
static void clear_data(vmpu_t *m, int accel, int temp, int gyro)
{
	for (int i = 0; i < 7; i++)
		if ((i < 3 && accel) || (i == 3 && temp) || (i > 3 && gyro))
			m->internal[i] = 0;
	if (accel)
		memset(m->accel_hold, 0, sizeof(m->accel_hold));
	if (!m->selected)
		copy_out(m);
	else
		m->copy_pending = 1;
}

static void device_reset(vmpu_t *m)
{
	memset(m->reg, 0, sizeof(m->reg));
	m->reg[R_PWR_MGMT_1] = PWR1_SLEEP;      /* RM 4.28: reset value 0x40 */
	m->reg[R_WHO_AM_I] = m->sc->whoami;     /* RM 4.32: 0x68 */
	/* The factory trim (RM 4.1): XA_TEST[4:2] and XG_TEST in SELF_TEST_X
	 * (Y, Z alike), the accel codes' bits 1:0 in SELF_TEST_A. */
	const uint8_t *c = m->sc->st_code;
	for (int i = 0; i < 3; i++)
		m->reg[R_SELF_TEST_X + i] = (uint8_t)(((c[i] >> 2) << 5) | c[3 + i]);
	m->reg[R_SELF_TEST_A] = (uint8_t)(((c[0] & 3) << 4) | ((c[1] & 3) << 2) | (c[2] & 3));
	memset(m->internal, 0, sizeof(m->internal));
	memset(m->accel_hold, 0, sizeof(m->accel_hold));
	m->copy_pending = 0;
	fifo_clear(m);
	m->latched_active = 0;
	avr_cycle_timer_cancel(m->avr, pulse_end, m);
	m->pulse_active = 0;
	m->next_accel_cycle = 0;
	pin_update(m);
}

static int read_only(uint8_t r)
{
	return r == R_I2C_MST_STATUS || (r >= R_INT_STATUS && r <= R_EXT_SENS_DATA_23) ||
	       r == R_FIFO_COUNTH || r == R_FIFO_COUNTL || r == R_WHO_AM_I;
}

static void write_reg(vmpu_t *m, uint8_t r, uint8_t v)
{
	if (r >= VMPU_NREGS || read_only(r))
		return;
	switch (r) {
	case R_PWR_MGMT_1:
		if (v & PWR1_DEVICE_RESET) {
			device_reset(m);
			return;
		}
		m->reg[r] = v;
		break;
	case R_USER_CTRL:
		if (v & USER_FIFO_RESET)
			fifo_clear(m);
		if (v & USER_SIG_COND_RESET)
			clear_data(m, 1, 1, 1);
		/* The reset bits clear themselves (RM 4.27). */
		m->reg[r] = v & ~(USER_FIFO_RESET | USER_I2C_MST_RESET | USER_SIG_COND_RESET);
		break;
	case R_SIGNAL_PATH_RESET:
		/* GYRO_RESET[2] ACCEL_RESET[1] TEMP_RESET[0] (RM 4.26). */
		clear_data(m, v & 0x02, v & 0x01, v & 0x04);
		m->reg[r] = 0;
		break;
	case R_FIFO_R_W:
		fifo_push(m, &v, 1);
		break;
	case R_INT_PIN_CFG:
	case R_INT_ENABLE:
		m->reg[r] = v;
		pin_update(m);
		break;
	default:
		m->reg[r] = v;
		break;
	}
}

static uint8_t read_reg(vmpu_t *m, uint8_t r)
{
	uint8_t v;
	if (r >= VMPU_NREGS) {
		v = 0;
	} else if (r == R_FIFO_COUNTH) {
		m->count_latch = m->fifo_count;
		v = (uint8_t)(m->count_latch >> 8);
	} else if (r == R_FIFO_COUNTL) {
		/* A burst COUNTH, COUNTL reads one consistent count. */
		if (m->last_read != R_FIFO_COUNTH)
			m->count_latch = m->fifo_count;
		v = (uint8_t)m->count_latch;
	} else if (r == R_FIFO_R_W) {
		v = fifo_pop(m);
	} else if (r == R_WHO_AM_I) {
		double arg;
		v = fault_active(m, FAULT_WHOAMI, now_s(m->avr->cycle), &arg) ? (uint8_t)arg : m->reg[r];
	} else {
		v = m->reg[r];
	}
	m->last_read = r;
	/* INT_STATUS clears on read; with INT_RD_CLEAR any read clears it. */
	if (r == R_INT_STATUS || (m->reg[R_INT_PIN_CFG] & PIN_INT_RD_CLEAR))
		int_clear(m);
	return v;
}

/* ---- TWI slave ---------------------------------------------------------- */

static void vcd_msg(vmpu_t *m, int sig, uint32_t v)
{
	if (!m->tr->vcd)
		return;
	uint64_t c = m->avr->cycle;
	if (m->vcd_pulse & 1)
		trace_vcd(m->tr, c, VCD_TWI_START, 0);
	if (m->vcd_pulse & 2)
		trace_vcd(m->tr, c, VCD_TWI_STOP, 0);
	m->vcd_pulse = 0;
	trace_vcd(m->tr, c, sig, v);
	if (sig == VCD_TWI_START)
		m->vcd_pulse |= 1;
	if (sig == VCD_TWI_STOP)
		m->vcd_pulse |= 2;
}

static void end_transaction(vmpu_t *m)
{
	m->selected = 0;
	if (m->copy_pending)
		copy_out(m);
}

static void twi_hook(struct avr_irq_t *irq, uint32_t value, void *param)
{
	(void)irq;
	vmpu_t *m = param;
	avr_twi_msg_irq_t v;
	v.u.v = value;
	uint8_t msg = v.u.twi.msg, addr = v.u.twi.addr, data = v.u.twi.data;
	double t = now_s(m->avr->cycle);

	if (msg & TWI_COND_STOP) {
		vcd_msg(m, VCD_TWI_STOP, 1);
		if (m->selected)
			end_transaction(m);
	}
	if (msg & TWI_COND_START) {
		vcd_msg(m, VCD_TWI_START, 1);
		vcd_msg(m, VCD_TWI_ADDR, addr);
		if ((addr >> 1) == m->addr7 && !fault_active(m, FAULT_ABSENT, t, NULL)) {
			/* Repeated START keeps the register pointer. */
			m->selected = (addr & 1) ? 2 : 1;
			m->first_write = 1;
			m->last_read = -1;
			avr_raise_irq(m->irq + TWI_IRQ_INPUT, avr_twi_irq_msg(TWI_COND_ACK, addr, 1));
			vcd_msg(m, VCD_TWI_ACK, 1);
		} else {
			if (m->selected)
				end_transaction(m);
			vcd_msg(m, VCD_TWI_ACK, 0);
		}
		return;
	}
	if (m->selected == 1 && (msg & TWI_COND_WRITE)) {
		vcd_msg(m, VCD_TWI_DATA, data);
		if (fault_active(m, FAULT_NACK_DATA, t, NULL)) {
			vcd_msg(m, VCD_TWI_ACK, 0);
			return;
		}
		avr_raise_irq(m->irq + TWI_IRQ_INPUT, avr_twi_irq_msg(TWI_COND_ACK, addr, 1));
		vcd_msg(m, VCD_TWI_ACK, 1);
		if (m->first_write) {
			m->ptr = data;
			m->first_write = 0;
		} else {
			write_reg(m, m->ptr, data);
			m->ptr++;
		}
	} else if (m->selected == 2 && (msg & TWI_COND_READ)) {
		uint8_t r = m->ptr;
		uint8_t b = read_reg(m, r);
		if (r != R_FIFO_R_W)            /* FIFO_R_W does not advance */
			m->ptr++;
		avr_raise_irq(m->irq + TWI_IRQ_INPUT, avr_twi_irq_msg(TWI_COND_READ, addr, b));
		vcd_msg(m, VCD_TWI_DATA, b);
	}
}

/* ---- sample clock --------------------------------------------------------- */

static uint64_t sample_period(const vmpu_t *m)
{
	uint8_t dlpf = m->reg[R_CONFIG] & 7;
	/* Gyro output rate: 8 kHz for DLPF_CFG 0 and 7, else 1 kHz (RM 4.2). */
	uint64_t base = (dlpf == 0 || dlpf == 7) ? VMPU_CPU_HZ / 8000 : VMPU_CPU_HZ / 1000;
	return base * (1 + (uint64_t)m->reg[R_SMPLRT_DIV]);
}

/* The next tick's distance in AVR cycles: sample_period() on the part's
 * own clock (clock_ppm), the fractions carried from tick to tick so that
 * the mean period is exact. At clock_ppm 0 every period is sample_period()
 * itself. */
static uint64_t next_period(vmpu_t *m)
{
	double p = (double)sample_period(m) / m->clock_scale + m->tick_frac;
	uint64_t whole = (uint64_t)p;
	m->tick_frac = p - (double)whole;
	return whole ? whole : 1;
}

static int16_t sat16(double x)
{
	double r = floor(x + 0.5);
	if (r > 32767.0)
		return 32767;
	if (r < -32768.0)
		return -32768;
	return (int16_t)r;
}

static int16_t reg16(const vmpu_t *m, uint8_t r)
{
	return (int16_t)(((uint16_t)m->reg[r] << 8) | m->reg[r + 1]);
}

/* The self-test response of axis i (0..2 accel, 3..5 gyro) in g or deg/s:
 * the factory trim of its code (RM 4.1: accel FT = 4096 x 0.34 x
 * (0.92 / 0.34)^((code - 1) / 30) LSB at +-8 g; gyro FT = 25 x 131 x
 * 1.046^(code - 1) LSB at +-250 deg/s, negative on Y) off by the
 * scenario's error. Code 0 (no trim) responds as code 1. */
static double st_response(const vmpu_t *m, int i)
{
	int code = m->sc->st_code[i] ? m->sc->st_code[i] : 1;
	double ft;
	if (i < 3)
		ft = 4096.0 * 0.34 * pow(0.92 / 0.34, (code - 1) / 30.0) / 4096.0;
	else
		ft = (i == 4 ? -25.0 : 25.0) * 131.0 * pow(1.046, code - 1) / 131.0;
	return ft * (1.0 + m->sc->st_error_pct[i] / 100.0);
}

static void make_sample(vmpu_t *m, uint64_t when, const truth_t *tr)
{
	uint8_t dlpf = m->reg[R_CONFIG] & 7;
	int afs = (m->reg[R_ACCEL_CONFIG] >> 3) & 3, fs = (m->reg[R_GYRO_CONFIG] >> 3) & 3;
	double alsb = accel_lsb_per_g[afs], glsb = gyro_lsb_per_dps[fs];
	int noise = m->sc->noise_datasheet;
	int16_t c[7];

	/* The accelerometer output rate is 1 kHz (RM 4.2): at a faster sample
	 * rate the same accel sample repeats. */
	if (when >= m->next_accel_cycle) {
		double sa = ACCEL_NOISE_G_PER_RTHZ * sqrt(accel_bw_hz[dlpf] * M_PI / 2);
		for (int i = 0; i < 3; i++) {
			double g = tr->f[i] + m->sc->accel_bias_g[i];
			if (m->reg[R_ACCEL_CONFIG] & (ST_X >> i))
				g += st_response(m, i);
			if (noise)
				g += sa * prng_gauss(&m->noise);
			/* Offset registers count at the +-16 g scale (2048 LSB/g). */
			double off = reg16(m, R_XA_OFFS_H + 2 * i) * (alsb / 2048.0);
			m->accel_hold[i] = sat16(g * alsb + off);
		}
		/* The next 1 kHz instant of the part's clock. */
		double q = (double)(VMPU_CPU_HZ / 1000) / m->clock_scale;
		m->next_accel_cycle = (uint64_t)ceil((floor((double)when / q) + 1.0) * q);
	}
	for (int i = 0; i < 3; i++)
		c[i] = m->accel_hold[i];
	/* Temperature: T = raw / 340 + 36.53 (RM 4.18). */
	c[3] = sat16((m->sc->temp_c - 36.53) * 340.0);
	double sg = GYRO_NOISE_DPS_PER_RTHZ * sqrt(gyro_bw_hz[dlpf] * M_PI / 2);
	for (int i = 0; i < 3; i++) {
		double w = tr->w[i] + m->sc->gyro_bias_dps[i];
		if (m->reg[R_GYRO_CONFIG] & (ST_X >> i))
			w += st_response(m, 3 + i);
		if (noise)
			w += sg * prng_gauss(&m->noise);
		/* Offset registers count at the +-1000 deg/s scale (32.8 LSB/dps). */
		double off = reg16(m, R_XG_OFFS_USRH + 2 * i) * (glsb / 32.8);
		c[4 + i] = sat16(w * glsb + off);
	}

	double t = tr->t, arg;
	if (fault_active(m, FAULT_SATURATE, t, NULL)) {
		/* Stuck at positive full scale on all six axes. */
		for (int i = 0; i < 7; i++)
			if (i != 3)
				c[i] = 32767;
	}
	if (fault_active(m, FAULT_SPIKES, t, &arg)) {
		double p = arg * (double)sample_period(m) / (double)VMPU_CPU_HZ;
		if (prng_uniform(&m->spikes) < p) {
			int axis = (int)(prng_next(&m->spikes) % 6);
			int idx = axis < 3 ? axis : axis + 1;
			c[idx] = (prng_next(&m->spikes) & 1) ? 32767 : -32768;
		}
	}
	memcpy(m->internal, c, sizeof(c));
}

static avr_cycle_count_t tick(avr_t *avr, avr_cycle_count_t when, void *param)
{
	(void)avr;
	vmpu_t *m = param;
	truth_t tr;
	double t = now_s(when);

	motion_eval(&m->motion, t, &tr);
	trace_truth(m->tr, &tr);
	m->ticks++;

	for (int i = 0; i < m->sc->nfaults; i++) {
		const fault_t *f = &m->sc->faults[i];
		if (f->kind == FAULT_RESET && !m->reset_done[i] && t >= f->start_s) {
			m->reset_done[i] = 1;
			device_reset(m);
		}
	}

	if (!(m->reg[R_PWR_MGMT_1] & PWR1_SLEEP)) {
		if (!fault_active(m, FAULT_FREEZE, t, NULL))
			make_sample(m, when, &tr);
		/* The user-facing registers follow only while the bus is idle. */
		if (m->selected)
			m->copy_pending = 1;
		else
			copy_out(m);

		uint8_t events = INT_DATA_RDY;
		if (m->reg[R_USER_CTRL] & USER_FIFO_EN) {
			uint8_t en = m->reg[R_FIFO_EN], b[14];
			int n = 0;
			for (int i = 0; i < 7; i++) {
				/* ACCEL[3] covers X/Y/Z, TEMP[7], XG[6], YG[5], ZG[4]. */
				int on = i < 3 ? (en & 0x08) : i == 3 ? (en & 0x80) : (en & (0x40 >> (i - 4)));
				if (on) {
					b[n++] = (uint8_t)((uint16_t)m->internal[i] >> 8);
					b[n++] = (uint8_t)m->internal[i];
				}
			}
			if (n && fifo_push(m, b, n))
				events |= INT_FIFO_OFLOW;
		}
		int_event(m, events, fault_active(m, FAULT_NO_INT, t, NULL));
		m->samples++;
		trace_sample(m->tr, t, m->internal);
	}
	return when + next_period(m);
}

int vmpu_init(vmpu_t *m, avr_t *avr, const scenario_t *sc, uint8_t addr7, char int_port,
	      int int_bit, trace_t *tr, uint64_t seed)
{
	memset(m, 0, sizeof(*m));
	m->avr = avr;
	m->sc = sc;
	m->tr = tr;
	m->addr7 = addr7;
	m->last_read = -1;
	motion_init(&m->motion, sc);
	prng_seed(&m->noise, seed);
	/* A separate stream, so spike faults do not shift the noise sequence. */
	prng_seed(&m->spikes, seed ^ 0x5350494B45530000ULL);
	m->reset_done = calloc(sc->nfaults ? sc->nfaults : 1, 1);
	if (!m->reset_done)
		return -1;

	static const char *names[2] = { "8>mpu6050.twi.in", "32<mpu6050.twi.out" };
	m->irq = avr_alloc_irq(&avr->irq_pool, 0, 2, names);
	avr_irq_register_notify(m->irq + TWI_IRQ_OUTPUT, twi_hook, m);
	avr_connect_irq(m->irq + TWI_IRQ_INPUT,
			avr_io_getirq(avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_INPUT));
	avr_connect_irq(avr_io_getirq(avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_OUTPUT),
			m->irq + TWI_IRQ_OUTPUT);

	m->int_pin = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(int_port), int_bit);
	m->pin_level = -1;                  /* force the first drive */
	device_reset(m);                    /* idles INT at its inactive level */

	m->clock_scale = 1.0 + sc->clock_ppm * 1e-6;
	avr_cycle_timer_register(avr, next_period(m), tick, m);
	return 0;
}
