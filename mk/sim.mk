# The simulator bench: build/mpusim, a simavr program with a virtual MPU-6050.
SIM_SRCS    = $(wildcard sim/*.c)
SIM_HDRS    = $(wildcard sim/*.h)
SIM_CFLAGS  = -std=gnu99 -O2 -g -Wall -Wextra $(shell pkg-config --cflags simavr simavrparts)
SIM_LIBS    = $(shell pkg-config --libs simavr simavrparts) -lelf -lm -lpthread

$(MPUSIM): $(SIM_SRCS) $(SIM_HDRS) | tools-check
	@mkdir -p $(dir $@)
	gcc $(SIM_CFLAGS) $(SIM_SRCS) $(SIM_LIBS) -o $@

# Test firmware of the bench itself (test/sim/fw/*.c): bare avr-gcc builds,
# independent of the library in src/.
SIM_FW_SRCS := $(wildcard test/sim/fw/*.c)
SIM_FWS     := $(patsubst test/sim/fw/%.c,$(BUILD)/sim-fw/%.elf,$(SIM_FW_SRCS))

$(BUILD)/sim-fw/%.elf: test/sim/fw/%.c | tools-check
	@mkdir -p $(dir $@)
	avr-gcc -mmcu=$(MCU) -DF_CPU=$(F_CPU) -Os -Wall -Wextra -std=gnu99 $< -o $@

# The sleeper for two other MCUs: the ATmega32U4 (run with --mcu
# atmega32u4) and the ATmega2560 (refused: not simulated).
SIM_FWS += $(BUILD)/sim-fw-atmega32u4/sleeper.elf $(BUILD)/sim-fw-atmega2560/sleeper.elf
$(BUILD)/sim-fw-%/sleeper.elf: test/sim/fw/sleeper.c | tools-check
	@mkdir -p $(dir $@)
	avr-gcc -mmcu=$* -DF_CPU=$(F_CPU) -Os -Wall -Wextra -std=gnu99 $< -o $@

# Arduino Wire sketches (test/sim/sketches/NAME/NAME.ino), built as the IDE
# would: the "third-party driver" the bench must serve unchanged.
SIM_SKETCHES     := $(notdir $(wildcard test/sim/sketches/*))
SIM_SKETCH_ELFS  := $(foreach s,$(SIM_SKETCHES),$(BUILD)/sim-sketches/$(s)/$(s).ino.elf)

define SIM_SKETCH_RULE
$(BUILD)/sim-sketches/$(1)/$(1).ino.elf: $(wildcard test/sim/sketches/$(1)/*) mk/arduino-build.sh | tools-check
	@mkdir -p $(BUILD)/sim-sketches
	mk/arduino-build.sh test/sim/sketches/$(1) $(CURDIR)/$(BUILD)/sim-sketches/$(1) \
	  >$(BUILD)/sim-sketches/$(1).log 2>&1 || { cat $(BUILD)/sim-sketches/$(1).log; exit 1; }
endef
$(foreach s,$(SIM_SKETCHES),$(eval $(call SIM_SKETCH_RULE,$(s))))

# The register-map sketch for the Leonardo too (ATmega32U4: Serial1, INT on
# pin 7), run under mpusim --mcu atmega32u4.
SIM_SKETCH_LEONARDO := $(BUILD)/sim-sketches-leonardo/regmap/regmap.ino.elf
$(SIM_SKETCH_LEONARDO): $(wildcard test/sim/sketches/regmap/*) mk/arduino-build.sh | tools-check
	@mkdir -p $(BUILD)/sim-sketches-leonardo
	mk/arduino-build.sh test/sim/sketches/regmap $(CURDIR)/$(BUILD)/sim-sketches-leonardo/regmap arduino:avr:leonardo \
	  >$(BUILD)/sim-sketches-leonardo/regmap.log 2>&1 || { cat $(BUILD)/sim-sketches-leonardo/regmap.log; exit 1; }

.PHONY: sim-tests
sim-tests: $(MPUSIM) $(SIM_FWS) $(SIM_SKETCH_ELFS) $(SIM_SKETCH_LEONARDO)

TEST_EXTRA += $(SIM_FWS) $(SIM_SKETCH_ELFS) $(SIM_SKETCH_LEONARDO)
