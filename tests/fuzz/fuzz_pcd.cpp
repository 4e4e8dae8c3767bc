/// libFuzzer target: read_pcd_bytes (tests/fuzz/fuzz_readers.hpp) on every input.

#include "tests/fuzz/fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)kinsim::fuzz::read_pcd_bytes(data, size);
  return 0;
}
