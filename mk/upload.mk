# Flashing a board, and what the firmware costs.
#
#   make upload PORT=/dev/ttyACM0                 the pipeline firmware (build/firmware/pipeline.elf)
#   make upload PORT=/dev/ttyACM0 EXAMPLE=Name    an example's UNO build
#   make size                                     flash and RAM of the pipeline firmware and every example
#
# Upload: Debian's avrdude through the UNO's bootloader (optiboot, 115200
# baud): avrdude -c arduino -p atmega328p -b 115200 -P $(PORT). For a Nano
# with the old bootloader pass UPLOAD_BAUD=57600. Without PORT it prints what
# to pass and fails.
UPLOAD_BAUD ?= 115200
UPLOAD_HEX  := $(BUILD)/upload/$(if $(EXAMPLE),$(EXAMPLE),pipeline).hex
# Empty for an unknown EXAMPLE, so upload-check names it (instead of make
# failing on a missing target).
UPLOAD_ELF  := $(if $(EXAMPLE),$(if $(wildcard examples/$(EXAMPLE)/$(EXAMPLE).ino),build/examples/uno/$(EXAMPLE)/$(EXAMPLE).ino.elf),$(BUILD)/firmware/pipeline.elf)

.PHONY: upload size upload-check
upload-check:
	@if [ -z "$(PORT)" ]; then \
	  echo "upload: no PORT. Pass the board's serial port, e.g." >&2; \
	  echo "  make upload PORT=/dev/ttyACM0                 (pipeline firmware)" >&2; \
	  echo "  make upload PORT=/dev/ttyACM0 EXAMPLE=ReadAngles" >&2; \
	  echo "examples: $(EXAMPLE_NAMES)" >&2; exit 2; fi
	@if [ -n "$(EXAMPLE)" ] && [ ! -f examples/$(EXAMPLE)/$(EXAMPLE).ino ]; then \
	  echo "upload: no example '$(EXAMPLE)' (examples/$(EXAMPLE)/$(EXAMPLE).ino); there are: $(EXAMPLE_NAMES)" >&2; exit 2; fi
	@if [ ! -e "$(PORT)" ]; then echo "upload: $(PORT) does not exist (board plugged in? ls /dev/ttyACM* /dev/ttyUSB*)" >&2; exit 2; fi

upload: upload-check $(UPLOAD_HEX)
	avrdude -c arduino -p atmega328p -b $(UPLOAD_BAUD) -P $(PORT) -D -U flash:w:$(UPLOAD_HEX):i

# Always converted again (it is cheap): a hex can never be older than the
# ELF it is flashed for, even under make -o.
.PHONY: upload-force
$(BUILD)/upload/%.hex: $(UPLOAD_ELF) upload-force | upload-check
	@mkdir -p $(dir $@)
	avr-objcopy -O ihex -R .eeprom $(UPLOAD_ELF) $@

# avr-size: text + data is flash, data + bss is static RAM (the stack comes
# out of what is left of the 2048 bytes on the UNO).
size: $(BUILD)/firmware/pipeline.elf $(EXAMPLE_UNO_ELFS)
	@printf '%-28s %8s %8s\n' "firmware (UNO)" "flash" "RAM"
	@for e in $^; do \
	  [ -f "$$e" ] || { echo "size: no $$e" >&2; exit 1; }; \
	  avr-size -A "$$e" | awk -v n="$$(basename $$e .elf | sed "s/\.ino$$//")" \
	    '$$1==".text"{t=$$2} $$1==".data"{d=$$2} $$1==".bss"{b=$$2} \
	     END{printf "%-28s %8d %8d\n", n, t+d, d+b}'; \
	done
