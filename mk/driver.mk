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

TEST_EXTRA += $(DRV_FIRMWARES)

$(DRV_LIB): $(DRV_OBJS)
	@mkdir -p $(dir $@)
	rm -f $@ && $(AVR_AR) rcs $@ $^

$(DRV_FIRMWARES): $(BUILD)/firmware/%.elf: $(BUILD)/firmware/%.o $(DRV_LIB) $(SUPPORT_AVR)
	$(AVR_CXX) $(AVR_LDFLAGS) $< $(DRV_LIB) $(SUPPORT_AVR) -lm -o $@

.PHONY: driver driver-size
driver: $(DRV_FIRMWARES)

# Flash (text + data) and RAM (data + bss) of the two driver objects.
driver-size: $(DRV_OBJS)
	$(AVR_SIZE) $^
