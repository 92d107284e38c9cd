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
