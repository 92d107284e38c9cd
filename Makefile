# MPU6050Gravity: library, firmware, simulator bench and tests.
#
#   make test    build everything and run the whole suite
#   make demo    run the pipeline firmware in the simulator and show it
#   make bench   cycle counts and sizes on the ATmega328P -> build/bench.csv
#   make deps    install the Debian packages everything needs
#
# Build output goes to build/ only.

BUILD    := build
MCU      := atmega328p
F_CPU    := 16000000UL

AVR_CXX  := avr-g++
AVR_AR   := avr-ar
AVR_SIZE := avr-size
AVR_COMMON := -mmcu=$(MCU) -DF_CPU=$(F_CPU) -Os -Wall -Wextra \
              -ffunction-sections -fdata-sections
AVR_CXXFLAGS := $(AVR_COMMON) -std=gnu++11 -fno-exceptions -fno-rtti \
              -fno-threadsafe-statics -Isrc -Itest/support
AVR_LDFLAGS  := -mmcu=$(MCU) -Wl,--gc-sections

HOST_CXX := g++
HOST_CXXFLAGS := -std=c++11 -O2 -g -Wall -Wextra -Werror -Isrc -Itest/host

LIB_DIR      := src/mpu6050gravity
LIB_SRCS     := $(wildcard $(LIB_DIR)/*.cpp)
LIB_AVR_OBJS := $(patsubst src/%.cpp,$(BUILD)/avr/%.o,$(LIB_SRCS))
LIB_AVR      := $(BUILD)/avr/libmpu6050gravity.a

# The pure math: no register, no interrupt. Built for the host as well, where
# it gives bit-identical results (checked by the tests).
# Everything but the files that touch AVR registers, interrupts or EEPROM.
HOST_EXCLUDE   := twi_master mpu6050 mpu6050_self_test calibration_store pipeline pipeline_int_pin
HOST_LIB_SRCS  := $(filter-out $(addprefix $(LIB_DIR)/,$(addsuffix .cpp,$(HOST_EXCLUDE))),$(LIB_SRCS))
HOST_LIB_OBJS  := $(patsubst src/%.cpp,$(BUILD)/host/%.o,$(HOST_LIB_SRCS))
HOST_LIB       := $(BUILD)/host/libmpu6050gravity-math.a

SUPPORT_SRCS := $(wildcard test/support/*.cpp)
SUPPORT_OBJS := $(patsubst test/support/%.cpp,$(BUILD)/avr/support/%.o,$(SUPPORT_SRCS))
SUPPORT_AVR  := $(BUILD)/avr/libfwsupport.a

FIRMWARE_SRCS := $(wildcard test/firmware/*.cpp)
FIRMWARES     := $(patsubst test/firmware/%.cpp,$(BUILD)/firmware/%.elf,$(FIRMWARE_SRCS))

HOST_TEST_SRCS := $(wildcard test/host/test_*.cpp)
HOST_TESTS     := $(patsubst test/host/%.cpp,$(BUILD)/host/%,$(HOST_TEST_SRCS))
HOST_TEST_COMMON := $(filter-out $(HOST_TEST_SRCS),$(wildcard test/host/*.cpp))

TOOL_SRCS := $(wildcard tools/*.cpp)
TOOLS     := $(patsubst tools/%.cpp,$(BUILD)/%,$(subst _,-,$(TOOL_SRCS)))

MPUSIM := $(BUILD)/mpusim

.PHONY: all deps tools-check test demo bench clean firmware host sim

all: firmware host sim

deps:
	@mk/deps.sh

# Every build rule waits on this: a missing tool installs the dependencies.
tools-check:
	@mk/check-tools.sh

firmware: $(FIRMWARES)
host: $(HOST_TESTS) $(TOOLS)
sim: $(MPUSIM)

# ---- AVR ---------------------------------------------------------------
$(BUILD)/avr/%.o: src/%.cpp | tools-check
	@mkdir -p $(dir $@)
	$(AVR_CXX) $(AVR_CXXFLAGS) -Werror -MMD -MP -c $< -o $@

$(BUILD)/avr/support/%.o: test/support/%.cpp | tools-check
	@mkdir -p $(dir $@)
	$(AVR_CXX) $(AVR_CXXFLAGS) -MMD -MP -c $< -o $@

$(LIB_AVR): $(LIB_AVR_OBJS)
	@mkdir -p $(dir $@)
	rm -f $@ && $(AVR_AR) rcs $@ $^

$(SUPPORT_AVR): $(SUPPORT_OBJS)
	@mkdir -p $(dir $@)
	rm -f $@ && $(AVR_AR) rcs $@ $^

$(BUILD)/firmware/%.o: test/firmware/%.cpp | tools-check
	@mkdir -p $(dir $@)
	$(AVR_CXX) $(AVR_CXXFLAGS) -MMD -MP -c $< -o $@

$(BUILD)/firmware/%.elf: $(BUILD)/firmware/%.o $(LIB_AVR) $(SUPPORT_AVR)
	$(AVR_CXX) $(AVR_LDFLAGS) $< $(LIB_AVR) $(SUPPORT_AVR) -lm -o $@

# ---- host --------------------------------------------------------------
$(BUILD)/host/%.o: src/%.cpp | tools-check
	@mkdir -p $(dir $@)
	$(HOST_CXX) $(HOST_CXXFLAGS) -MMD -MP -c $< -o $@

$(HOST_LIB): $(HOST_LIB_OBJS)
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $^

$(BUILD)/host/test_%: test/host/test_%.cpp $(HOST_TEST_COMMON) $(HOST_LIB) | tools-check
	@mkdir -p $(dir $@)
	$(HOST_CXX) $(HOST_CXXFLAGS) $< $(HOST_TEST_COMMON) $(HOST_LIB) -lm -o $@

# Host tools: tools/NAME_WITH_UNDERSCORES.cpp -> build/name-with-dashes.
define tool_rule
$(BUILD)/$(subst _,-,$(1)): tools/$(1).cpp $(HOST_LIB) | tools-check
	@mkdir -p $(BUILD)
	$(HOST_CXX) $(HOST_CXXFLAGS) $$< $(HOST_LIB) -lm -o $$@
endef
$(foreach t,$(basename $(notdir $(TOOL_SRCS))),$(eval $(call tool_rule,$(t))))

# ---- fragments: simulator, Arduino builds, benchmarks, demo ---------------
-include $(wildcard mk/*.mk)

# ---- test ----------------------------------------------------------------
test: all $(TEST_EXTRA)
	@test/run.sh

clean:
	rm -rf $(BUILD)

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
