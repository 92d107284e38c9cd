/* mpusim: run an ATmega328P (or ATmega32U4) firmware at 16 MHz under simavr
 * with a virtual MPU-6050 on its TWI bus. Command line and run loop. */
#include <errno.h>
#include <fcntl.h>
#include <gelf.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_io.h>
#include <sim_cycle_timers.h>
#include <avr_uart.h>
#include <avr_twi.h>
#include <i2c_eeprom.h>
#include "scenario.h"
#include "serial_in.h"
#include "trace.h"
#include "twi_timing.h"
#include "int_response.h"
#include "vmpu6050.h"

enum { EXIT_OK = 0, EXIT_CRASH = 1, EXIT_USAGE = 2, EXIT_SCENARIO = 3 };

static const char usage_text[] =
"usage: mpusim [options] FIRMWARE.elf\n"
"Run an ATmega328P (or ATmega32U4) firmware at 16 MHz with a virtual MPU-6050\n"
"on TWI.\n"
"  --mcu NAME         atmega328p (UNO, Nano: the default) or atmega32u4\n"
"                     (Leonardo, Micro); a firmware built for another MCU\n"
"                     than NAME is refused (its interrupt vector count)\n"
"  --scenario FILE    motion and sensor script (default: still, flat, no noise)\n"
"  --seconds S        simulated time limit, decimal allowed (default 10)\n"
"  --truth FILE.csv   true motion at every sample-clock tick\n"
"  --samples FILE.csv raw counts produced at every tick while awake\n"
"  --markers FILE.csv every firmware write to GPIOR0 as cycle,value\n"
"  --seed N           noise seed, overrides the scenario's '#! seed'\n"
"  --addr 0x68|0x69   I2C address of the part (AD0 pin), default 0x68\n"
"  --int-pin N        the Arduino pin the part's INT drives: 2 (PD2, INT0),\n"
"                     the default, or 3 (PD3, INT1); on the atmega32u4 7\n"
"                     (PE6, INT6) only\n"
"  --second-part FILE a second MPU-6050 at the other address, its INT on the\n"
"                     other pin (PD3 by default), scripted by its own scenario\n"
"                     FILE (atmega328p only: the atmega32u4 has one INT pin)\n"
"  --load             print 'load: cycles= asleep= awake= samples=' on stderr\n"
"  --no-bus-time      simavr 1.6's own TWI timing: 144 cycles a byte (a START\n"
"                     and an SLA+W at once) at any bit rate. Without it the\n"
"                     bus is timed from TWBR and TWPS: a byte takes 9 SCL\n"
"                     periods of 16 + 2 TWBR 4^TWPS cycles, a START one, after\n"
"                     the bus is free (one period after a STOP)\n"
"  --no-int-response  simavr 1.6's own interrupt entry: no cycles. Without it\n"
"                     taking an interrupt costs 4 cycles, 8 when it wakes\n"
"                     the core from sleep (datasheet 6.7)\n"
"  --vcd FILE.vcd     TWI messages and INT pin as a VCD trace\n"
"  --profile FILE.csv awake CPU cycles per flash address as pc,cycles\n"
"                     (byte address; tools/profile.py sums them by function)\n"
"  --profile-window A:B  profile only from a GPIOR0 write of A to the next\n"
"                     write of B (marker values 0..255), any number of times\n"
"  --serial-in FILE   bytes for the UART's receiver: 't,text' lines, each text\n"
"                     sent from its time on (escapes \\n \\r \\t \\\\ \\xHH)\n"
"  --help             this text\n"
"UART output (USART0; USART1 on the atmega32u4, Serial1) goes to stdout\n"
"byte for byte.\n"
"exit status: 0 time limit reached or firmware stopped (cli; sleep),\n"
"             1 firmware crashed, 2 usage/argument error or unreadable ELF,\n"
"             3 scenario or serial-input error (reported as FILE:LINE: message)\n";

static void usage_error(const char *fmt, const char *arg)
{
	fprintf(stderr, "mpusim: ");
	fprintf(stderr, fmt, arg);
	fprintf(stderr, "\n%s", usage_text);
	exit(EXIT_USAGE);
}

/* ---- the MCUs ------------------------------------------------------------ */

/* What differs between the simulated MCUs, from their datasheets: the UART
 * whose output is stdout (the ATmega32U4 has USART1 only: Arduino's Serial1)
 * and its registers, the pins an INT wire can drive (the Arduino pin, its
 * port and bit), and the number of interrupt vectors, which tells an
 * avr-libc program's MCU: its flash starts with one 4-byte slot per vector
 * (count_vectors). */
typedef struct mcu_pin {
	int arduino;
	char port;
	int bit;
} mcu_pin_t;

typedef struct mcu {
	const char *name;       /* simavr core and --mcu value */
	const char *label;
	char uart;              /* simavr UART name */
	uint16_t ucsra;         /* UCSRnA's data address: UCSRnB +1, UBRRnL +4, UBRRnH +5 */
	int vectors;
	mcu_pin_t pins[2];      /* INT pins, the default first; arduino 0: none */
} mcu_t;

static const mcu_t mcus[] = {
	{ "atmega328p", "ATmega328P", '0', 0xC0, 26, { { 2, 'D', 2 }, { 3, 'D', 3 } } },
	{ "atmega32u4", "ATmega32U4", '1', 0xC8, 43, { { 7, 'E', 6 }, { 0, 0, 0 } } },
};
/* Vector counts of MCUs that are not simulated, for a clear refusal. */
static const struct { int vectors; const char *label; } other_mcus[] = {
	{ 57, "ATmega2560 or ATmega1280 (Mega)" },
};

static const mcu_t *mcu = &mcus[0];

/* The INT pin an --int-pin value names: its Arduino number in decimal,
 * exactly ("2", not "02" or "0x2"). */
static const mcu_pin_t *mcu_pin(const char *arg)
{
	for (int i = 0; i < 2; i++) {
		char name[8];
		snprintf(name, sizeof name, "%d", mcu->pins[i].arduino);
		if (mcu->pins[i].arduino && !strcmp(arg, name))
			return &mcu->pins[i];
	}
	return NULL;
}

/* The number of interrupt vectors of an avr-libc program: the 4-byte slots
 * at the start of the loaded flash that are a JMP (1001 010k kkkk 110k), or
 * an RJMP and a NOP (what linker relaxation makes of a JMP, as the Arduino
 * IDE's Mega builds have). When the ELF has the symbol __trampolines_start,
 * the count stops there: avr-libc's linker scripts put only gcc's switch
 * tables (word addresses, never those patterns below 64 KB) between the
 * vectors and it, and the program's PROGMEM data after it, so data that
 * happens to look like JMPs is not counted. */
static int count_vectors(const char *path, const avr_t *avr)
{
	uint32_t end = avr->flashend + 1;
	if (elf_version(EV_CURRENT) != EV_NONE) {
		int fd = open(path, O_RDONLY);
		Elf *e = fd >= 0 ? elf_begin(fd, ELF_C_READ, NULL) : NULL;
		Elf_Scn *scn = NULL;
		int found = 0;
		while (e && !found && (scn = elf_nextscn(e, scn)) != NULL) {
			GElf_Shdr sh;
			if (!gelf_getshdr(scn, &sh) || sh.sh_type != SHT_SYMTAB || !sh.sh_entsize)
				continue;
			Elf_Data *d = elf_getdata(scn, NULL);
			size_t count = d ? sh.sh_size / sh.sh_entsize : 0;
			for (size_t i = 0; i < count; i++) {
				GElf_Sym sym;
				const char *name;
				if (gelf_getsym(d, (int)i, &sym) && (name = elf_strptr(e, sh.sh_link, sym.st_name)) &&
				    !strcmp(name, "__trampolines_start")) {
					if (sym.st_value < end)
						end = (uint32_t)sym.st_value;
					found = 1;
					break;
				}
			}
		}
		if (e)
			elf_end(e);
		if (fd >= 0)
			close(fd);
	}
	int n = 0;
	for (uint32_t a = 0; a + 4 <= end; a += 4, n++) {
		uint16_t w = (uint16_t)(avr->flash[a] | (avr->flash[a + 1] << 8));
		uint16_t w2 = (uint16_t)(avr->flash[a + 2] | (avr->flash[a + 3] << 8));
		if ((w & 0xFE0E) != 0x940C && !((w & 0xF000) == 0xC000 && w2 == 0x0000))
			break;
	}
	return n;
}

/* ---- simavr hooks ------------------------------------------------------- */

static uint64_t asleep_cycles;
static int_response_t int_response;   /* its fields are read only when it is on */

static void sleep_hook(avr_t *avr, avr_cycle_count_t how_long)
{
	/* Replaces the wall-clock pacing. The core then advances avr->cycle by
	 * 1 + how_long (sim_avr.c, avr_callback_run_raw). */
	(void)avr;
	asleep_cycles += how_long + 1;
	int_response_slept(&int_response);
}

static void uart_hook(struct avr_irq_t *irq, uint32_t value, void *param)
{
	(void)irq;
	(void)param;
	putchar((int)(value & 0xFF));
}

/* --profile-window: counting switches on at a GPIOR0 write of prof_on and
 * off at one of prof_off (-1: no window, always on). */
static int prof_on = -1, prof_off = -1, prof_active = 1;

static void gpior0_write(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
	avr->data[addr] = v;
	if (v == prof_on)
		prof_active = 1;
	else if (v == prof_off)
		prof_active = 0;
	trace_marker(param, avr->cycle, v);
}

/* --serial-in: one byte per timer call into the UART's receiver, at its time
 * or one character time (10 bits at the baud rate set in UBRR0/U2X0) after
 * the previous byte, whichever is later. A byte waits while the receiver
 * is off (RXEN0 clear, e.g. before Serial.begin()): it is delivered once it
 * is on, not lost (a host would lose it; a test wants it). */
typedef struct serial_feed {
	const serial_in_t *in;
	size_t next;
	avr_irq_t *irq;
} serial_feed_t;

static avr_cycle_count_t byte_cycles(avr_t *avr)
{
	/* ATmega328P: UCSR0A 0xC0 (U2X0 bit 1), UBRR0L 0xC4, UBRR0H 0xC5;
	 * ATmega32U4: UCSR1A 0xC8 (U2X1), UBRR1L 0xCC, UBRR1H 0xCD. */
	const uint16_t a = mcu->ucsra;
	uint32_t ubrr = avr->data[a + 4] | ((uint32_t)(avr->data[a + 5] & 0x0F) << 8);
	uint32_t div = (avr->data[a] & 0x02) ? 8u : 16u;
	return (avr_cycle_count_t)10u * div * (ubrr + 1u);
}

static avr_cycle_count_t serial_timer(avr_t *avr, avr_cycle_count_t when, void *param)
{
	serial_feed_t *f = param;
	if (f->next >= f->in->count)
		return 0;
	/* UCSRnB: RXENn bit 4. */
	if (!(avr->data[mcu->ucsra + 1] & 0x10))
		return when + (avr_cycle_count_t)(VMPU_CPU_HZ / 1000);   /* look again in 1 ms */
	avr_raise_irq(f->irq, f->in->bytes[f->next].value);
	f->next++;
	if (f->next >= f->in->count)
		return 0;
	avr_cycle_count_t at = (avr_cycle_count_t)(f->in->bytes[f->next].t_s * (double)VMPU_CPU_HZ + 0.5);
	avr_cycle_count_t gap = when + byte_cycles(avr);
	return at > gap ? at : gap;
}

static avr_cycle_count_t end_timer(avr_t *avr, avr_cycle_count_t when, void *param)
{
	/* Nothing to do: it wakes a sleeping core at the time limit. */
	(void)avr;
	(void)when;
	(void)param;
	return 0;
}

static void quiet_logger(avr_t *avr, const int level, const char *fmt, va_list ap)
{
	/* Errors and warnings on stderr, never on stdout (stdout is the UART). */
	if (level > (avr ? avr->log : LOG_WARNING) || level > LOG_WARNING)
		return;
	vfprintf(stderr, fmt, ap);
}

int main(int argc, char **argv)
{
	const char *scenario_path = NULL, *truth = NULL, *samples = NULL,
		   *markers = NULL, *vcd = NULL, *elf = NULL, *profile = NULL,
		   *serial_path = NULL, *second_path = NULL;
	double seconds = 10.0;
	uint64_t seed = 0;
	int have_seed = 0, load = 0, bus_time = 1, int_resp = 1;
	uint8_t addr7 = 0x68;
	const char *int_pin_arg = NULL;   /* --int-pin, checked against --mcu */

	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
			fputs(usage_text, stderr);
			return EXIT_OK;
		}
		if (!strcmp(a, "--load")) {
			load = 1;
			continue;
		}
		if (!strcmp(a, "--no-int-response")) {
			int_resp = 0;
			continue;
		}
		if (!strcmp(a, "--no-bus-time")) {
			bus_time = 0;
			continue;
		}
		if (a[0] == '-' && a[1] == '-') {
			static const char *const with_value[] = {
				"--scenario", "--seconds", "--truth", "--seed", "--addr",
				"--markers", "--samples", "--vcd", "--profile", "--profile-window",
				"--serial-in", "--second-part", "--int-pin", "--mcu", NULL
			};
			int known = 0;
			for (int k = 0; with_value[k]; k++)
				if (!strcmp(a, with_value[k]))
					known = 1;
			if (!known)
				usage_error("unknown option '%s'", a);
			if (i + 1 >= argc)
				usage_error("option '%s' needs a value", a);
			const char *v = argv[++i];
			if (!strcmp(a, "--scenario")) {
				scenario_path = v;
			} else if (!strcmp(a, "--seconds")) {
				if (parse_double(v, &seconds) || !(seconds > 0) || seconds > 1e6)
					usage_error("--seconds: '%s' is not a time in seconds (0 < S <= 1e6)", v);
			} else if (!strcmp(a, "--truth")) {
				truth = v;
			} else if (!strcmp(a, "--samples")) {
				samples = v;
			} else if (!strcmp(a, "--markers")) {
				markers = v;
			} else if (!strcmp(a, "--vcd")) {
				vcd = v;
			} else if (!strcmp(a, "--profile")) {
				profile = v;
			} else if (!strcmp(a, "--second-part")) {
				second_path = v;
			} else if (!strcmp(a, "--serial-in")) {
				serial_path = v;
			} else if (!strcmp(a, "--profile-window")) {
				unsigned on, off;
				char end;
				if (sscanf(v, "%u:%u%c", &on, &off, &end) != 2 || on > 255 || off > 255 || on == off)
					usage_error("--profile-window: '%s' is not A:B, two different marker values 0..255", v);
				prof_on = (int)on;
				prof_off = (int)off;
				prof_active = 0;
			} else if (!strcmp(a, "--seed")) {
				if (parse_u64(v, &seed))
					usage_error("--seed: '%s' is not an unsigned integer", v);
				have_seed = 1;
			} else if (!strcmp(a, "--addr")) {
				uint64_t ad;
				if (parse_u64(v, &ad) || (ad != 0x68 && ad != 0x69))
					usage_error("--addr: '%s' is not 0x68 or 0x69", v);
				addr7 = (uint8_t)ad;
			} else if (!strcmp(a, "--int-pin")) {
				int_pin_arg = v;
			} else if (!strcmp(a, "--mcu")) {
				const mcu_t *m = NULL;
				for (size_t k = 0; k < sizeof mcus / sizeof mcus[0]; k++)
					if (!strcmp(v, mcus[k].name))
						m = &mcus[k];
				if (!m)
					usage_error("--mcu: '%s' is not atmega328p or atmega32u4", v);
				mcu = m;
			}
			continue;
		}
		if (a[0] == '-' && a[1] != '\0')
			usage_error("unknown option '%s'", a);
		if (elf)
			usage_error("more than one firmware given ('%s')", a);
		elf = a;
	}
	if (!elf)
		usage_error("%s", "no firmware ELF given");
	const mcu_pin_t *pin = &mcu->pins[0], *pin2 = NULL;
	if (int_pin_arg) {
		pin = mcu_pin(int_pin_arg);
		if (!pin) {
			if (mcu->pins[1].arduino)
				usage_error("--int-pin: '%s' is not 2 or 3 (PD2, PD3)", int_pin_arg);
			usage_error("--int-pin: '%s' is not 7 (PE6): the atmega32u4's pins 2 and 3 are SDA and SCL",
				    int_pin_arg);
		}
	}
	if (second_path) {
		pin2 = pin == &mcu->pins[0] ? &mcu->pins[1] : &mcu->pins[0];
		if (!pin2->arduino)
			usage_error("--second-part: the %s has no second INT pin for it", mcu->name);
	}

	static serial_in_t serial;
	if (serial_path) {
		char err[512];
		if (serial_in_load(&serial, serial_path, err, sizeof(err))) {
			fprintf(stderr, "mpusim: %s\n", err);
			return EXIT_SCENARIO;
		}
	}

	scenario_t sc;
	if (scenario_path) {
		char err[512];
		if (scenario_load(&sc, scenario_path, err, sizeof(err))) {
			fprintf(stderr, "mpusim: %s\n", err);
			return EXIT_SCENARIO;
		}
	} else {
		/* Still and flat: one keyframe at t = 0, identity, no noise. */
		scenario_default(&sc);
		sc.kf = calloc(1, sizeof(keyframe_t));
		if (!sc.kf)
			return EXIT_USAGE;
		sc.nkf = 1;
	}
	if (have_seed)
		sc.seed = seed;
	scenario_t sc2;
	if (second_path) {
		char err[512];
		if (scenario_load(&sc2, second_path, err, sizeof(err))) {
			fprintf(stderr, "mpusim: %s\n", err);
			scenario_free(&sc);
			return EXIT_SCENARIO;
		}
	}

	FILE *probe = fopen(elf, "rb");
	if (!probe) {
		fprintf(stderr, "mpusim: cannot open firmware %s: %s\n", elf, strerror(errno));
		return EXIT_USAGE;
	}
	fclose(probe);

	avr_global_logger_set(quiet_logger);
	elf_firmware_t fw;
	memset(&fw, 0, sizeof(fw));
	if (elf_read_firmware(elf, &fw) != 0 || fw.flashsize == 0) {
		fprintf(stderr, "mpusim: %s is not a readable AVR ELF firmware\n", elf);
		return EXIT_USAGE;
	}
	/* Always the --mcu core at 16 MHz, whatever an .mmcu section says; the
	 * section's trace and console requests are ignored too. */
	fw.frequency = (uint32_t)VMPU_CPU_HZ;
	fw.tracecount = 0;
	fw.command_register_addr = 0;
	fw.console_register_addr = 0;
	avr_t *avr = avr_make_mcu_by_name(mcu->name);
	if (!avr) {
		fprintf(stderr, "mpusim: simavr has no %s core\n", mcu->name);
		return EXIT_USAGE;
	}
	avr_init(avr);
	avr->frequency = (uint32_t)VMPU_CPU_HZ;
	avr_load_firmware(avr, &fw);
	const int nvec = count_vectors(elf, avr);
	if (nvec != mcu->vectors) {
		for (size_t k = 0; k < sizeof mcus / sizeof mcus[0]; k++)
			if (nvec == mcus[k].vectors) {
				fprintf(stderr, "mpusim: %s has %d interrupt vectors, as built for the %s, not the %s "
					"this run simulates: use --mcu %s\n", elf, nvec, mcus[k].label, mcu->label,
					mcus[k].name);
				return EXIT_USAGE;
			}
		for (size_t k = 0; k < sizeof other_mcus / sizeof other_mcus[0]; k++)
			if (nvec == other_mcus[k].vectors) {
				fprintf(stderr, "mpusim: %s has %d interrupt vectors, as built for the %s, which mpusim "
					"does not simulate\n", elf, nvec, other_mcus[k].label);
				return EXIT_USAGE;
			}
	}
	avr->frequency = (uint32_t)VMPU_CPU_HZ;
	avr->sleep = sleep_hook;

	trace_t tr;
	if (trace_open(&tr, truth, samples, markers, vcd)) {
		trace_close(&tr);
		return EXIT_USAGE;
	}

	uint32_t flags = 0;
	avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS(mcu->uart), &flags);
	flags &= ~AVR_UART_FLAG_STDIO;
	avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS(mcu->uart), &flags);
	avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ(mcu->uart), UART_IRQ_OUTPUT),
				uart_hook, NULL);
	avr_register_io_write(avr, 0x3E /* GPIOR0, data address */, gpior0_write, &tr);

	static vmpu_t mpu;
	if (vmpu_init(&mpu, avr, &sc, addr7, pin->port, pin->bit, &tr, sc.seed)) {
		fprintf(stderr, "mpusim: out of memory\n");
		return EXIT_USAGE;
	}
	/* --second-part: the other address (AD0 the other way), INT on the other
	 * pin of the two (PD3 unless --int-pin 3), no
	 * trace files of its own; its noise seeded apart from the first's, so
	 * two parts with the same scenario do not read the same noise. */
	static vmpu_t mpu2;
	static trace_t tr2;
	if (second_path) {
		trace_open(&tr2, NULL, NULL, NULL, NULL);
		if (vmpu_init(&mpu2, avr, &sc2, (uint8_t)(addr7 ^ 1u), pin2->port, pin2->bit, &tr2,
			      sc2.seed ^ 0x5345434F4E44ULL)) {
			fprintf(stderr, "mpusim: out of memory\n");
			return EXIT_USAGE;
		}
	}

	/* A second device on the bus, for bus-sharing tests: simavr's generic
	 * I2C EEPROM, 256 bytes at 0x50 (SLA 0xA0/0xA1; mask 0x01 matches only
	 * the R/W bit, so it answers nothing else). Erased to 0xFF. */
	static i2c_eeprom_t eeprom;
	i2c_eeprom_init(avr, &eeprom, 0xA0, 0x01, NULL, 256);
	i2c_eeprom_attach(avr, &eeprom, AVR_IOCTL_TWI_GETIRQ(0));

	static twi_timing_t bus;
	if (bus_time && twi_timing_init(&bus, avr)) {
		trace_close(&tr);
		return EXIT_USAGE;
	}
	if (int_resp && int_response_init(&int_response, avr)) {
		fprintf(stderr, "mpusim: an interrupt vector without its IRQ\n");
		trace_close(&tr);
		return EXIT_USAGE;
	}

	uint64_t limit = (uint64_t)(seconds * (double)VMPU_CPU_HZ + 0.5);
	avr_cycle_timer_register(avr, limit, end_timer, NULL);

	static serial_feed_t feed;
	if (serial.count) {
		feed.in = &serial;
		feed.next = 0;
		feed.irq = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ(mcu->uart), UART_IRQ_INPUT);
		avr_cycle_count_t at = (avr_cycle_count_t)(serial.bytes[0].t_s * (double)VMPU_CPU_HZ + 0.5);
		avr_cycle_timer_register(avr, at > avr->cycle ? at - avr->cycle : 1, serial_timer, &feed);
	}

	/* Profile: every avr_run() step executes one instruction (or takes an
	 * interrupt, or sleeps); its cycles, less those the sleep hook counted,
	 * go to the address the step started at. The sum is the awake total of
	 * --load (with no window). Interrupt entry (4 cycles in the core's model) is charged to
	 * the instruction it interrupted. */
	FILE *prof = NULL;
	uint64_t *prof_cycles = NULL;
	const uint32_t prof_words = (uint32_t)(avr->flashend + 1) / 2;
	if (prof_on >= 0 && !profile)
		usage_error("--profile-window needs --profile FILE.csv%s", "");
	if (profile) {
		prof = fopen(profile, "w");
		prof_cycles = calloc(prof_words, sizeof *prof_cycles);
		if (!prof || !prof_cycles) {
			fprintf(stderr, "mpusim: --profile: cannot write '%s': %s\n", profile,
				prof ? "out of memory" : strerror(errno));
			if (prof)
				fclose(prof);
			free(prof_cycles);
			trace_close(&tr);
			return EXIT_USAGE;
		}
	}

	int state = cpu_Running;
	while (avr->cycle < limit) {
		const avr_flashaddr_t pc = avr->pc;
		const avr_cycle_count_t c0 = avr->cycle;
		const uint64_t s0 = asleep_cycles;
		if (int_resp)
			int_response_step(&int_response);
		state = avr_run(avr);
		if (prof_cycles && prof_active && pc / 2 < prof_words)
			prof_cycles[pc / 2] += (avr->cycle - c0) - (asleep_cycles - s0);
		if (state == cpu_Done || state == cpu_Crashed)
			break;
	}
	fflush(stdout);

	int rc = EXIT_OK;
	if (state == cpu_Crashed) {
		fprintf(stderr, "mpusim: firmware crashed at cycle %llu (PC 0x%04x)\n",
			(unsigned long long)avr->cycle, (unsigned)avr->pc);
		rc = EXIT_CRASH;
	}
	if (load) {
		uint64_t total = avr->cycle;
		uint64_t asleep = asleep_cycles > total ? total : asleep_cycles;
		fprintf(stderr, "load: cycles=%llu asleep=%llu awake=%llu samples=%llu\n",
			(unsigned long long)total, (unsigned long long)asleep,
			(unsigned long long)(total - asleep), (unsigned long long)mpu.samples);
	}
	if (prof) {
		fprintf(prof, "pc,cycles\n");
		for (uint32_t w = 0; w < prof_words; w++)
			if (prof_cycles[w])
				fprintf(prof, "0x%04x,%llu\n", (unsigned)(w * 2),
					(unsigned long long)prof_cycles[w]);
		if (fclose(prof) != 0 && rc == EXIT_OK) {
			fprintf(stderr, "mpusim: --profile: error writing '%s'\n", profile);
			rc = EXIT_USAGE;
		}
		free(prof_cycles);
	}
	if (trace_close(&tr) && rc == EXIT_OK)
		rc = EXIT_USAGE;
	if (fflush(stdout) != 0 && rc == EXIT_OK)
		rc = EXIT_USAGE;
	scenario_free(&sc);
	if (second_path)
		scenario_free(&sc2);
	serial_in_free(&serial);
	return rc;
}
