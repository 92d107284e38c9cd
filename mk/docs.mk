# make docs: the API reference (Doxygen over the public headers, Doxyfile)
# into build/docs/html. Any doxygen warning fails the target, its lines
# printed from build/docs/doxygen.log.
DOCS_INDEX := $(BUILD)/docs/html/index.html

.PHONY: docs
docs: $(DOCS_INDEX)

$(DOCS_INDEX): Doxyfile mk/docs.mk $(wildcard src/*.h src/*/*.h) | tools-check
	@rm -rf $(BUILD)/docs && mkdir -p $(BUILD)/docs
	@doxygen Doxyfile || { echo "docs: doxygen failed:" >&2; cat $(BUILD)/docs/doxygen.log >&2; rm -f $@; exit 1; }
	@if [ -s $(BUILD)/docs/doxygen.log ]; then \
	  echo "docs: doxygen warnings:" >&2; cat $(BUILD)/docs/doxygen.log >&2; rm -f $@; exit 1; fi
	@echo "docs: $@"
