/* Firmware for the bus-time checks: a bare interrupt-driven TWI master
 * that runs one transaction to the MPU-6050 (0x68) at each of five bit
 * rates and marks, in GPIOR0, the instant before each TWCR write that
 * starts a bus action and the entry of the interrupt it ends with. mpusim
 * --markers gives both cycles, so a test can take the bus time of each
 * action from their distance:
 *   START, SLA+W, register 0x75, repeated START, SLA+R, one byte (NACK),
 *   STOP, then a START at once (it must wait for the bus to be free), SLA+W,
 *   a STOP and a START in one write (datasheet 22.9.2: STOP then START),
 *   and a STOP.
 * Markers: 100 + k at the start of setting k; 10 + i before action i; 20 +
 * i when its interrupt is entered (i = 0..9); 200 at the end (cli; sleep).
 * A status other than the expected one ends the run with marker 250 + i. */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <stdint.h>

/* TWBR, TWPS: SCL periods of 40, 160, 592, 336 and 400 cycles. */
static const uint8_t settings[][2] = { { 12, 0 }, { 72, 0 }, { 72, 1 }, { 10, 2 }, { 3, 3 } };
#define N_SETTINGS (sizeof settings / sizeof settings[0])

#define CMD_GO ((1 << TWINT) | (1 << TWEN) | (1 << TWIE))
#define CMD_START (CMD_GO | (1 << TWSTA))
#define CMD_STOP ((1 << TWINT) | (1 << TWEN) | (1 << TWSTO))

static volatile uint8_t action, done;

/* The status each action must end with (simavr 1.6 reports 0x28 for an
 * ACKed SLA+W, where the datasheet has 0x18: both are taken). Action 6,
 * the STOP, has no interrupt. */
static const uint8_t expect[] = { 0x08, 0x18, 0x28, 0x10, 0x40, 0x58, 0x00, 0x08, 0x18, 0x08 };

static void go(uint8_t i, uint8_t cmd)
{
	action = i;
	GPIOR0 = (uint8_t)(10 + i);
	TWCR = cmd;
}

ISR(TWI_vect)
{
	const uint8_t i = action;
	GPIOR0 = (uint8_t)(20 + i);
	const uint8_t st = TWSR & 0xF8;
	if (st != expect[i] && !((i == 1 || i == 8) && st == 0x28)) {
		GPIOR0 = (uint8_t)(250 + i);
		TWCR = 0;
		done = 2;
		return;
	}
	switch (i) {
	case 0: TWDR = 0xD0; go(1, CMD_GO); break;     /* SLA+W */
	case 1: TWDR = 0x75; go(2, CMD_GO); break;     /* WHO_AM_I */
	case 2: go(3, CMD_START); break;               /* repeated START */
	case 3: TWDR = 0xD1; go(4, CMD_GO); break;     /* SLA+R */
	case 4: go(5, CMD_GO); break;                  /* one byte, NACK */
	case 5:
		(void)TWDR;
		go(6, CMD_STOP);                           /* STOP: no interrupt */
		while (TWCR & (1 << TWSTO)) {
		}
		go(7, CMD_START);                          /* START right after it */
		break;
	case 7: TWDR = 0xD0; go(8, CMD_GO); break;     /* SLA+W */
	case 8: go(9, CMD_STOP | (1 << TWSTA) | (1 << TWIE)); break;   /* STOP and START in one write */
	default:
		TWCR = CMD_STOP;
		done = 1;
		break;
	}
}

int main(void)
{
	sei();
	for (uint8_t k = 0; k < N_SETTINGS; k++) {
		/* Far from the last setting's STOP (one period of up to 592
		 * cycles): this START does not wait for the bus. */
		__builtin_avr_delay_cycles(2000);
		GPIOR0 = (uint8_t)(100 + k);
		TWBR = settings[k][0];
		TWSR = settings[k][1];
		done = 0;
		go(0, CMD_START);
		while (!done) {
		}
		if (done != 1)
			break;
	}
	GPIOR0 = 200;
	cli();
	sleep_mode();
	for (;;) {
	}
}
