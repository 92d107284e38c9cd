# The ATmega32U4 (Arduino Leonardo, Micro): the library, the test support
# and a few test firmwares built for it, for mpusim --mcu atmega32u4
# (test/driver/test_board_pins.py, test/pipeline/test_atmega32u4.py). Same
# flags as the ATmega328P build but the MCU; objects in build/avr32u4/,
# firmware in build/firmware-32u4/.
FW32U4_NAMES := drv_board_pins pipeline load
FW32U4       := $(addprefix $(BUILD)/firmware-32u4/,$(addsuffix .elf,$(FW32U4_NAMES)))
AVR32U4_CXXFLAGS := $(subst -mmcu=$(MCU),-mmcu=atmega32u4,$(AVR_CXXFLAGS))
LIB_32U4_OBJS     := $(patsubst src/%.cpp,$(BUILD)/avr32u4/%.o,$(LIB_SRCS))
SUPPORT_32U4_OBJS := $(patsubst test/support/%.cpp,$(BUILD)/avr32u4/support/%.o,$(SUPPORT_SRCS))
LIB_32U4          := $(BUILD)/avr32u4/libmpu6050gravity.a

TEST_EXTRA += $(FW32U4)

$(BUILD)/avr32u4/%.o: src/%.cpp | tools-check
	@mkdir -p $(dir $@)
	$(AVR_CXX) $(AVR32U4_CXXFLAGS) -Werror -MMD -MP -c $< -o $@

$(BUILD)/avr32u4/support/%.o: test/support/%.cpp | tools-check
	@mkdir -p $(dir $@)
	$(AVR_CXX) $(AVR32U4_CXXFLAGS) -MMD -MP -c $< -o $@

$(BUILD)/avr32u4/firmware/%.o: test/firmware/%.cpp | tools-check
	@mkdir -p $(dir $@)
	$(AVR_CXX) $(AVR32U4_CXXFLAGS) -MMD -MP -c $< -o $@

$(LIB_32U4): $(LIB_32U4_OBJS)
	rm -f $@ && $(AVR_AR) rcs $@ $^

$(BUILD)/firmware-32u4/%.elf: $(BUILD)/avr32u4/firmware/%.o $(LIB_32U4) $(SUPPORT_32U4_OBJS)
	@mkdir -p $(dir $@)
	$(AVR_CXX) $(subst -mmcu=$(MCU),-mmcu=atmega32u4,$(AVR_LDFLAGS)) $< $(LIB_32U4) $(SUPPORT_32U4_OBJS) -lm -o $@
