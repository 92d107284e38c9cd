/* Firmware that crashes the simulated core: a store past the end of the
 * ATmega328P's 2 KiB SRAM (data space ends at 0x08FF), which simavr treats
 * as a fatal bus error. Used to test mpusim's exit status 1. */
#include <avr/io.h>
#include <stdint.h>

int main(void)
{
	volatile uint8_t *beyond = (volatile uint8_t *)0x1F00;
	GPIOR0 = 1;
	*beyond = 0x55;
	for (;;) {
	}
}
