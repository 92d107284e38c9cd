# make bench: the estimator and integrator stages (test/firmware/bench_filter.cpp)
# join the compensation stages of mk/bench.mk in build/bench.csv.
BENCH_FIRMWARES += $(BUILD)/firmware/bench_filter.elf
bench: $(BUILD)/firmware/bench_filter.elf
