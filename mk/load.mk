# The 1 kHz load test and the FIFO mode (test/load/): variants of
# test/firmware/load.cpp (which the top-level rules build as
# build/firmware/load.elf: DLPF 1, interrupt-driven reads, no blocking).
#
#   make load     the variants and the bench the load tests need
#
# Variant NAME -> build/load/NAME.elf, compiled with LOAD_FLAGS_NAME.
LOAD_VARIANTS := dlpf4 auto_block50 fifo fifo_block50 fifo_block200 bus100
LOAD_FLAGS_dlpf4         := -DLOAD_DLPF=4
LOAD_FLAGS_auto_block50  := -DLOAD_BLOCK_MS=50 -DLOAD_BLOCK_EVERY_MS=500 -DLOAD_RUN_MS=5000
LOAD_FLAGS_fifo          := -DLOAD_FIFO=1 -DLOAD_DLPF=2 -DLOAD_RUN_MS=5000
LOAD_FLAGS_fifo_block50  := -DLOAD_FIFO=1 -DLOAD_BLOCK_MS=50 -DLOAD_BLOCK_EVERY_MS=500 -DLOAD_RUN_MS=10000
LOAD_FLAGS_fifo_block200 := -DLOAD_FIFO=1 -DLOAD_BLOCK_MS=200 -DLOAD_BLOCK_EVERY_MS=1000 -DLOAD_RUN_MS=10000
LOAD_FLAGS_bus100        := -DLOAD_DIVIDER=1 -DLOAD_BUS_100K=1 -DLOAD_RUN_MS=10000
LOAD_ELFS := $(patsubst %,$(BUILD)/load/%.elf,$(LOAD_VARIANTS))

.PHONY: load
load: $(BUILD)/firmware/load.elf $(LOAD_ELFS) $(MPUSIM)

TEST_EXTRA += $(LOAD_ELFS)

LOAD_OBJS := $(LOAD_ELFS:.elf=.o)

# Static patterns: the dependency files (build/load/*.d, included by the
# Makefile) must not match a rule of ours.
$(LOAD_OBJS): $(BUILD)/load/%.o: test/firmware/load.cpp | tools-check
	@mkdir -p $(dir $@)
	$(AVR_CXX) $(AVR_CXXFLAGS) $(LOAD_FLAGS_$*) -MMD -MP -c $< -o $@

$(LOAD_ELFS): $(BUILD)/load/%.elf: $(BUILD)/load/%.o $(LIB_AVR) $(SUPPORT_AVR)
	$(AVR_CXX) $(AVR_LDFLAGS) $< $(LIB_AVR) $(SUPPORT_AVR) -lm -o $@
