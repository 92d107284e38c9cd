# The estimator, integrator and wide products: the host twin of the AVR
# identity firmware (test/firmware/filter_vectors.cpp) and the filter tools.
$(BUILD)/host-filter/filter_vectors_host: test/firmware/filter_vectors.cpp $(HOST_LIB) | tools-check
	@mkdir -p $(dir $@)
	$(HOST_CXX) $(HOST_CXXFLAGS) $< $(HOST_LIB) -o $@

TEST_EXTRA += $(BUILD)/host-filter/filter_vectors_host $(BUILD)/firmware/filter_vectors.elf
