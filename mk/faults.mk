# Fault handling: the simulator scenarios of test/faults/ (one per fault
# kind, and the 10-minute soak) run build/firmware/pipeline.elf, built by
# the top-level pattern rules; the firmware's own soak variant
# (test/firmware/soak.cpp: the watchdog on) too.
#
#   make faults        the firmware and the bench the fault tests need
.PHONY: faults
faults: $(BUILD)/firmware/pipeline.elf $(BUILD)/firmware/soak.elf $(MPUSIM)

TEST_EXTRA += $(BUILD)/firmware/soak.elf
