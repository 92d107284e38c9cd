# make bench: the estimator, integrator and whole-pipeline stages
# (test/firmware/bench_filter.cpp, bench_pipeline.cpp) join the compensation
# stages of mk/bench.mk in build/bench.csv.
BENCH_FIRMWARES += $(BUILD)/firmware/bench_filter.elf $(BUILD)/firmware/bench_pipeline.elf
bench: $(BUILD)/firmware/bench_filter.elf $(BUILD)/firmware/bench_pipeline.elf
