/// libFuzzer target: read_scene_bytes (tests/fuzz/fuzz_readers.hpp) on every input.

#include "tests/fuzz/fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)kinsim::fuzz::read_scene_bytes(data, size);
  return 0;
}
