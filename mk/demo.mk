# make demo: the pipeline firmware in the simulator on the default scenario,
# a readable table, errors against the truth, and build/demo.png.
DEMO_SCENARIO ?= sim/scenarios/demo.csv
.PHONY: demo
demo: $(MPUSIM) $(BUILD)/firmware/pipeline.elf $(BUILD)/firmware/pipeline_paper.elf
	@tools/demo.py $(DEMO_SCENARIO)
