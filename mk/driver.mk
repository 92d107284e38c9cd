# The TWI master and MPU-6050 driver: test firmware (test/firmware/drv_*.cpp,
# built by the top-level pattern rule) and the cycle-instrumented variant of
# the TWI master used to measure its interrupt handler.
DRV_FIRMWARES := $(patsubst test/firmware/%.cpp,$(BUILD)/firmware/%.elf,$(wildcard test/firmware/drv_*.cpp))

TEST_EXTRA += $(DRV_FIRMWARES)

.PHONY: driver driver-size
driver: $(DRV_FIRMWARES)

# Flash (text + data) and RAM (data + bss) of the two driver objects.
driver-size: $(BUILD)/avr/mpu6050gravity/twi_master.o $(BUILD)/avr/mpu6050gravity/mpu6050.o
	$(AVR_SIZE) $^
