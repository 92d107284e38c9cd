# libFuzzer targets (clang, with ASan and UBSan): the row parser of gc-eval
# (tools/gc_eval.cpp, compiled into its harness) and the simulator's
# scenario reader (sim/scenario.c, compiled unchanged into its harness).
# test/fuzz/test_fuzz.py runs each for a bounded number of inputs from a
# seed corpus it writes at test time.
#
#   make fuzz                          build both
#   build/fuzz/fuzz_scenario -runs=1000000 DIR   a longer run by hand
FUZZ_DIR   := $(BUILD)/fuzz
FUZZ_FLAGS := -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
              -fno-omit-frame-pointer
FUZZ_BINS  := $(FUZZ_DIR)/fuzz_gc_eval $(FUZZ_DIR)/fuzz_scenario

$(FUZZ_DIR)/fuzz_gc_eval: test/fuzz/fuzz_gc_eval.cpp tools/gc_eval.cpp $(HOST_LIB_SRCS) $(wildcard $(LIB_DIR)/*.h) | tools-check
	@mkdir -p $(dir $@)
	clang++ -std=c++11 -Wall -Wextra $(FUZZ_FLAGS) -Isrc $< $(HOST_LIB_SRCS) -lm -o $@

$(FUZZ_DIR)/fuzz_scenario: test/fuzz/fuzz_scenario.c sim/scenario.c sim/scenario.h | tools-check
	@mkdir -p $(dir $@)
	clang -std=gnu99 -Wall -Wextra $(FUZZ_FLAGS) -Isim $< sim/scenario.c -lm -o $@

.PHONY: fuzz
fuzz: $(FUZZ_BINS)

TEST_EXTRA += $(FUZZ_BINS)
