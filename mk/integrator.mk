# The integrator's host twin of the AVR identity firmware at the int32
# limits (test/firmware/integ_vectors.cpp, test/pipeline/
# test_integrator_identity.py).
$(BUILD)/host-filter/integ_vectors_host: test/firmware/integ_vectors.cpp $(HOST_LIB) | tools-check
	@mkdir -p $(dir $@)
	$(HOST_CXX) $(HOST_CXXFLAGS) $< $(HOST_LIB) -o $@

TEST_EXTRA += $(BUILD)/host-filter/integ_vectors_host $(BUILD)/firmware/integ_vectors.elf
