# Arduino builds: every example under examples/ built by arduino-builder,
# as the IDE would, for the UNO (run in the simulator by the tests) and, for
# the compile checks, the Nano, the Mega and the Leonardo (ATmega32U4).
# -warnings all; the logs are checked by test/examples/test_builds.py. An
# example listed in EXAMPLES_NOT_ON_<board> must fail there with the
# library's own message (IntOnPin3: pin 3 is SCL on the Leonardo).
#
#   make examples        every example for every board (the refused ones: their logs)
#   make examples-uno    the UNO builds only (what the simulator runs)
EXAMPLE_NAMES := $(notdir $(wildcard examples/*))
ARDUINO_BOARDS := uno nano mega leonardo
EXAMPLES_NOT_ON_leonardo := IntOnPin3
LIB_FILES := library.properties $(wildcard keywords.txt src/*.h src/*/*.h src/*/*.cpp)

FQBN_uno  := arduino:avr:uno
FQBN_nano := arduino:avr:nano:cpu=atmega328
FQBN_mega := arduino:avr:mega:cpu=atmega2560
FQBN_leonardo := arduino:avr:leonardo

# build/examples/<board>/<Name>/build.log, ending "arduino-build.sh exit
# status N", and beside it <Name>.ino.elf when the build succeeded. The log
# target itself never fails, so one broken example does not stop `make test`
# from running every test (test/examples/test_builds.py reports it, with the
# log); the ELF target (make examples, make size, make upload) fails with the
# log printed.
define example_rule
build/examples/$(1)/$(2)/build.log: $(wildcard examples/$(2)/*) $(LIB_FILES) mk/arduino-build.sh | tools-check
	@mkdir -p build/examples/$(1)/$(2); rm -f build/examples/$(1)/$(2)/$(2).ino.elf
	@rc=0; mk/arduino-build.sh examples/$(2) build/examples/$(1)/$(2) $(FQBN_$(1)) > $$@.tmp 2>&1 || rc=$$$$?; \
	  echo "arduino-build.sh exit status $$$$rc" >> $$@.tmp; mv $$@.tmp $$@; \
	  $(if $(filter $(2),$(EXAMPLES_NOT_ON_$(1))),[ $$$$rc != 0 ] || echo "examples: $(2) built for $(1) where it must fail: see $$@" >&2,[ $$$$rc = 0 ] || echo "examples: $(2) failed to build for $(1): see $$@" >&2)
build/examples/$(1)/$(2)/$(2).ino.elf: build/examples/$(1)/$(2)/build.log
	@[ -f $$@ ] || { cat $$<; echo "examples: no $$@ (build failed, log above)" >&2; exit 1; }
endef
$(foreach b,$(ARDUINO_BOARDS),$(foreach e,$(EXAMPLE_NAMES),$(eval $(call example_rule,$(b),$(e)))))

EXAMPLE_ELFS := $(foreach b,$(ARDUINO_BOARDS),$(foreach e,$(filter-out $(EXAMPLES_NOT_ON_$(b)),$(EXAMPLE_NAMES)),build/examples/$(b)/$(e)/$(e).ino.elf))
# The builds that must fail: their logs (test_builds.py reads the message).
EXAMPLE_REFUSED_LOGS := $(foreach b,$(ARDUINO_BOARDS),$(foreach e,$(EXAMPLES_NOT_ON_$(b)),build/examples/$(b)/$(e)/build.log))
EXAMPLE_UNO_ELFS := $(foreach e,$(EXAMPLE_NAMES),build/examples/uno/$(e)/$(e).ino.elf)

# Test sketches (test/arduino/sketches/NAME), UNO: those that must NOT build
# (test/arduino/test_wire_conflict.py checks the error message), the warning
# canary (test/examples/test_builds.py) and sketches run in the simulator
# (wire_faults: test/arduino/test_wire_transport.py). The build runs, its log
# and exit status land in build/arduino-sketches/NAME.log whatever the
# outcome; an ELF, when there is one, in build/arduino-sketches/NAME/.
SKETCH_TESTS := $(notdir $(wildcard test/arduino/sketches/*))
SKETCH_TEST_LOGS := $(foreach s,$(SKETCH_TESTS),build/arduino-sketches/$(s).log)
define sketch_test_rule
build/arduino-sketches/$(1).log: $(wildcard test/arduino/sketches/$(1)/*) $(LIB_FILES) mk/arduino-build.sh | tools-check
	@mkdir -p build/arduino-sketches; rm -f build/arduino-sketches/$(1)/$(1).ino.elf
	@rc=0; mk/arduino-build.sh test/arduino/sketches/$(1) build/arduino-sketches/$(1) > $$@.tmp 2>&1 || rc=$$$$?; \
	  echo "arduino-build.sh exit status $$$$rc" >> $$@.tmp; mv $$@.tmp $$@
endef
$(foreach s,$(SKETCH_TESTS),$(eval $(call sketch_test_rule,$(s))))

.PHONY: examples examples-uno
examples: $(EXAMPLE_ELFS) $(EXAMPLE_REFUSED_LOGS)
examples-uno: $(EXAMPLE_UNO_ELFS)
EXAMPLE_LOGS := $(foreach b,$(ARDUINO_BOARDS),$(foreach e,$(EXAMPLE_NAMES),build/examples/$(b)/$(e)/build.log))
TEST_EXTRA += $(EXAMPLE_LOGS) $(SKETCH_TEST_LOGS)
