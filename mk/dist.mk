# make dist: the library as the Arduino IDE installs it (Sketch > Include
# Library > Add .ZIP Library), build/dist/MPU6050Gravity-<version>.zip with
# one top folder MPU6050Gravity/: library.properties, keywords.txt, LICENSE,
# README.md, CHANGELOG.md, src/, examples/. Nothing else: no build output,
# no sim/ (GPL-3, links simavr), no test/. src/ and examples/ are taken as in
# the working tree, minus what git ignores (build junk).
DIST_VERSION := $(shell sed -n 's/^version=//p' library.properties)
DIST_ZIP     := $(BUILD)/dist/MPU6050Gravity-$(DIST_VERSION).zip
DIST_TOP     := library.properties keywords.txt LICENSE README.md CHANGELOG.md
DIST_TREE     = $(shell git ls-files --cached --others --exclude-standard src examples 2>/dev/null)

.PHONY: dist
dist: $(DIST_ZIP)

$(DIST_ZIP): $(wildcard $(DIST_TOP)) $(DIST_TREE) mk/dist.mk
	@for f in $(DIST_TOP); do [ -f "$$f" ] || { echo "dist: $$f is missing: the ZIP needs it" >&2; exit 1; }; done
	@[ -n "$(DIST_VERSION)" ] || { echo "dist: library.properties has no version=" >&2; exit 1; }
	rm -rf $(BUILD)/dist/stage && mkdir -p $(BUILD)/dist/stage/MPU6050Gravity
	cp $(DIST_TOP) $(BUILD)/dist/stage/MPU6050Gravity/
	tar -cf - $(DIST_TREE) | tar -xf - -C $(BUILD)/dist/stage/MPU6050Gravity
	rm -f $@.tmp && cd $(BUILD)/dist/stage && zip -qrX $(abspath $@.tmp) MPU6050Gravity
	mv $@.tmp $@
	@echo "dist: $@"

# The ZIP in make test only once every file it needs exists (README.md is
# written separately); test/arduino/test_dist.py reports a missing one.
ifeq ($(words $(wildcard $(DIST_TOP))),$(words $(DIST_TOP)))
TEST_EXTRA += $(DIST_ZIP)
endif
