// libFuzzer's entry point for one target, chosen at compile time (DEM_FUZZ_TARGET).
#include "FuzzTargets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return demfuzz::DEM_FUZZ_TARGET(data, size);
}
