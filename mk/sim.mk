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

.PHONY: sim-tests
sim-tests: $(MPUSIM) $(SIM_FWS) $(SIM_SKETCH_ELFS)

TEST_EXTRA += $(SIM_FWS) $(SIM_SKETCH_ELFS)
