// libFuzzer's entry point for every target: runs the target's fuzzOne. Only tools/fuzz.sh builds this file
// (clang, -fsanitize=fuzzer); the normal build replays the seed corpora instead (corpus_replay_test.cpp).
#include <cstddef>
#include <cstdint>

#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  stereo_fuzz::fuzzOne(data, size);
  return 0;  // libFuzzer reserves other values
}
