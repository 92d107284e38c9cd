# The TWI master and MPU-6050 driver: test firmware (test/firmware/drv_*.cpp)
# and the cycle-instrumented variant of the TWI master used to measure its
# interrupt handler.
#
# The drv_* firmware links only the two driver objects (not the whole
# library archive): it needs nothing else, and a driver test then depends on
# the driver alone.
DRV_OBJS      := $(BUILD)/avr/mpu6050gravity/twi_master.o $(BUILD)/avr/mpu6050gravity/mpu6050.o
DRV_LIB       := $(BUILD)/avr/libmpu6050driver.a
DRV_FIRMWARES := $(patsubst test/firmware/%.cpp,$(BUILD)/firmware/%.elf,$(wildcard test/firmware/drv_*.cpp))
DRV_ISR_ELF   := $(BUILD)/firmware/drv_isrcycles.elf
DRV_ISR_OBJ   := $(BUILD)/avr/driver-isr/twi_master.o

TEST_EXTRA += $(DRV_FIRMWARES)

$(DRV_LIB): $(DRV_OBJS)
	@mkdir -p $(dir $@)
	rm -f $@ && $(AVR_AR) rcs $@ $^

$(filter-out $(DRV_ISR_ELF),$(DRV_FIRMWARES)): $(BUILD)/firmware/%.elf: $(BUILD)/firmware/%.o $(DRV_LIB) $(SUPPORT_AVR)
	$(AVR_CXX) $(AVR_LDFLAGS) $< $(DRV_LIB) $(SUPPORT_AVR) -lm -o $@

# The TWI master with GPIOR0 markers in its interrupt handler, for
# drv_isrcycles only (its object comes first, so the archive's copy of
# twi_master.o is never pulled in).
$(DRV_ISR_OBJ): src/mpu6050gravity/twi_master.cpp | tools-check
	@mkdir -p $(dir $@)
	$(AVR_CXX) $(AVR_CXXFLAGS) -DTWI_ISR_MARKERS -Werror -MMD -MP -c $< -o $@

$(DRV_ISR_ELF): $(BUILD)/firmware/drv_isrcycles.o $(DRV_ISR_OBJ) $(BUILD)/avr/mpu6050gravity/mpu6050.o $(SUPPORT_AVR)
	$(AVR_CXX) $(AVR_LDFLAGS) $(filter %.o,$^) $(SUPPORT_AVR) -lm -o $@

.PHONY: driver driver-size
driver: $(DRV_FIRMWARES)

# Flash (text + data) and RAM (data + bss) of the two driver objects.
driver-size: $(DRV_OBJS)
	$(AVR_SIZE) $^

# The driver in an Arduino sketch, built by arduino-builder as the IDE would,
# for the UNO (run in the simulator by test/driver/test_arduino.py) and the
# Mega (compile check of the INT4 / PD0-PD1 paths). The driver is staged as
# its own small library (its four files plus a one-line top-level header the
# IDE's library discovery needs; arduino-builder fails without a word when
# library.properties lacks its fields), so the check depends on the driver alone.
DRV_SKETCH_LIBS := $(BUILD)/drv-arduino-libs
DRV_SKETCH_SRCS := $(addprefix src/mpu6050gravity/,twi_master.h twi_master.cpp mpu6050.h mpu6050.cpp)
DRV_SKETCH_ELFS := $(BUILD)/drv-sketches/uno/drv_arduino/drv_arduino.ino.elf \
                   $(BUILD)/drv-sketches/mega/drv_arduino/drv_arduino.ino.elf

$(DRV_SKETCH_LIBS)/MPU6050Driver/src/MPU6050Driver.h: $(DRV_SKETCH_SRCS) mk/driver.mk
	rm -rf $(DRV_SKETCH_LIBS)/MPU6050Driver
	mkdir -p $(DRV_SKETCH_LIBS)/MPU6050Driver/src/mpu6050gravity
	cp $(DRV_SKETCH_SRCS) $(DRV_SKETCH_LIBS)/MPU6050Driver/src/mpu6050gravity/
	printf '%s\n' 'name=MPU6050Driver' 'version=0.0.0' 'author=MPU6050Gravity contributors' \
	  'maintainer=MPU6050Gravity contributors' 'sentence=The MPU6050Gravity driver alone, for tests.' \
	  'paragraph=TWI master and MPU-6050 driver.' 'category=Sensors' 'url=https://example.invalid/MPU6050Gravity' \
	  'architectures=avr' > $(DRV_SKETCH_LIBS)/MPU6050Driver/library.properties
	printf '#include "mpu6050gravity/mpu6050.h"\n' > $@

$(BUILD)/drv-sketches/%/drv_arduino/drv_arduino.ino.elf: test/driver/sketches/drv_arduino/drv_arduino.ino \
    $(DRV_SKETCH_LIBS)/MPU6050Driver/src/MPU6050Driver.h mk/arduino-build.sh | tools-check
	@mkdir -p $(dir $@)
	@mk/arduino-build.sh test/driver/sketches/drv_arduino $(dir $@) \
	  $(if $(filter mega,$*),arduino:avr:mega:cpu=atmega2560,arduino:avr:uno) $(abspath $(DRV_SKETCH_LIBS)) \
	  > $(dir $@)build.log 2>&1 || { cat $(dir $@)build.log; exit 1; }

TEST_EXTRA += $(DRV_SKETCH_ELFS)
driver: $(DRV_SKETCH_ELFS)
