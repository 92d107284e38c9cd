# make bench: cycle counts of the math on the ATmega328P in build/mpusim, and
# flash/RAM of the compensation module -> build/bench.csv (test/bench/bench.py).
BENCH_FIRMWARES := $(BUILD)/firmware/bench_gc.elf
BENCH_SIZE_OBJS := $(BUILD)/avr/mpu6050gravity/fixed_point.o $(BUILD)/avr/mpu6050gravity/compensation.o

bench: $(BENCH_FIRMWARES) $(BENCH_SIZE_OBJS) $(MPUSIM)
	/usr/bin/python3 test/bench/bench.py --out $(BUILD)/bench.csv --size $(BENCH_SIZE_OBJS) $(BENCH_FIRMWARES)

TEST_EXTRA += $(BENCH_FIRMWARES)
