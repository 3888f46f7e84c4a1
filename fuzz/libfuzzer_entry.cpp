// The libFuzzer entry point of one harness; HEXPEN_FUZZ_TARGET names the target (fuzz/targets.hpp).
#include "fuzz/targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hexpen::fuzz::HEXPEN_FUZZ_TARGET(data, size);
}
