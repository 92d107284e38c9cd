# make bench: cycle counts on the ATmega328P in build/mpusim, flash/RAM of the
# compensation module (test/bench/bench.py), the TWI handler time per read and
# the size of the smallest pipeline sketch (test/bench/bench_extra.py) ->
# build/bench.csv, then the README's table (tools/bench_table.py).
BENCH_FIRMWARES := $(BUILD)/firmware/bench_gc.elf
# Counted: the objects the compensation links (gcComputeMatrix, gcApply,
# gcLinear, gcCompensate, gcLinearBody and what they call; test_budget.py
# checks that nothing else is needed). Shown apart: the rest of the math.
BENCH_SIZE_OBJS := $(BUILD)/avr/mpu6050gravity/fixed_point.o $(BUILD)/avr/mpu6050gravity/compensation.o
BENCH_OTHER_OBJS := $(addprefix $(BUILD)/avr/mpu6050gravity/,fixed_scalar.o fixed_angle.o fixed_sat.o compensation_proj.o)

bench: $(BENCH_FIRMWARES) $(BENCH_SIZE_OBJS) $(BENCH_OTHER_OBJS) $(MPUSIM) $(BUILD)/firmware/drv_isrcycles.elf
	/usr/bin/python3 test/bench/bench.py --out $(BUILD)/bench.csv --size $(BENCH_SIZE_OBJS) \
	  --size-other $(BENCH_OTHER_OBJS) $(BENCH_FIRMWARES)
	/usr/bin/python3 test/bench/bench_extra.py --out $(BUILD)/bench.csv
	@echo
	@/usr/bin/python3 tools/bench_table.py

TEST_EXTRA += $(BENCH_FIRMWARES)
