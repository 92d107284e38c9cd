# Where the awake cycles of the 1 kHz load firmware go (build/firmware/load.elf:
# DLPF 1, interrupt-driven reads, a CSV row every 20 samples), per function
# and per sample:
#
#   make profile   build/profile.txt
#
# The run: still and flat with the datasheet's noise (seed 5), the part's
# clock 0.1 % fast (as test/load/test_load.py: a mean over every phase
# against the AVR's 1 ms timer, not the one begin() happened to leave), 6 simulated
# seconds, profiled from begin()'s return on (marker 4; the firmware's
# marker 5, the sensor put to sleep, comes after 60 s: not in this run).
# The count for "per" is the samples taken in that window (marker 1).
PROFILE_DIR := $(BUILD)/profile

.PHONY: profile
profile: $(BUILD)/firmware/load.elf $(MPUSIM)
	@mkdir -p $(PROFILE_DIR)
	@printf '#! noise datasheet\n#! seed 5\n#! clock_ppm 1000\nt,roll,pitch,yaw,ax,ay,az\n0,0,0,0,0,0,0\n' > $(PROFILE_DIR)/still.csv
	$(MPUSIM) --scenario $(PROFILE_DIR)/still.csv --seconds 6 --load --profile $(PROFILE_DIR)/load.csv \
	  --profile-window 4:5 --markers $(PROFILE_DIR)/markers.csv $< > /dev/null
	@n=$$(awk -F, 'NR > 1 { if ($$2 == 4) on = 1; else if ($$2 == 5) on = 0; else if (on && $$2 == 1) n++ } \
	  END { print n + 0 }' $(PROFILE_DIR)/markers.csv); \
	  echo "load.elf at 1 kHz, $$n samples from begin() on; cycles a sample in the third column"; \
	  /usr/bin/python3 tools/profile.py $< $(PROFILE_DIR)/load.csv --top 40 --per $$n > $(PROFILE_DIR)/table.tmp \
	  && mv $(PROFILE_DIR)/table.tmp $(BUILD)/profile.txt && cat $(BUILD)/profile.txt
