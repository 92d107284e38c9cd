# Arduino builds: every example under examples/ built by arduino-builder,
# as the IDE would, for the UNO (run in the simulator by the tests) and, for
# the compile checks, the Nano and the Mega.
EXAMPLE_NAMES := $(notdir $(wildcard examples/*))
ARDUINO_BOARDS := uno nano mega
LIB_FILES := library.properties $(wildcard src/*.h src/*/*.h src/*/*.cpp)

# build/examples/<board>/<Name>/<Name>.ino.elf, log in build.log beside it.
define example_rule
build/examples/$(1)/$(2)/$(2).ino.elf: examples/$(2)/$(2).ino $(LIB_FILES) mk/arduino-build.sh | tools-check
	@mkdir -p build/examples/$(1)/$(2)
	@mk/arduino-build.sh examples/$(2) build/examples/$(1)/$(2) $(3) > build/examples/$(1)/$(2)/build.log 2>&1 \
	  || { cat build/examples/$(1)/$(2)/build.log; exit 1; }
endef
$(foreach e,$(EXAMPLE_NAMES),$(eval $(call example_rule,uno,$(e),arduino:avr:uno)))
$(foreach e,$(EXAMPLE_NAMES),$(eval $(call example_rule,nano,$(e),arduino:avr:nano:cpu=atmega328)))
$(foreach e,$(EXAMPLE_NAMES),$(eval $(call example_rule,mega,$(e),arduino:avr:mega:cpu=atmega2560)))

EXAMPLE_ELFS := $(foreach b,$(ARDUINO_BOARDS),$(foreach e,$(EXAMPLE_NAMES),build/examples/$(b)/$(e)/$(e).ino.elf))

.PHONY: examples
examples: $(EXAMPLE_ELFS)
TEST_EXTRA += $(EXAMPLE_ELFS)
