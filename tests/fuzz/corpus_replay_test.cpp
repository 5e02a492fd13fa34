// Replays one fuzz target's seed corpus (tests/fuzz/corpus/<target>/) as a unit test of the normal build, and
// under the sanitizer build: every seed runs without breaking the target's contract, seeds named ok_* are
// accepted and seeds named bad_* rejected (so the corpus keeps reaching both paths), other names (inputs kept from
// fuzzing findings) only have to run cleanly. FUZZ_CORPUS_DIR and FUZZ_CORPUS_SUITE come from
// tests/fuzz/CMakeLists.txt.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz_target.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<fs::path> seeds() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(FUZZ_CORPUS_DIR)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// FUZZ_CORPUS_SUITE names the suite after the target (e.g. PfmFuzzCorpus), so CTest's test names stay unique.
TEST(FUZZ_CORPUS_SUITE, EverySeedKeepsTheContractAndIsSortedAsNamed) {
  const std::vector<fs::path> files = seeds();
  int accepted = 0, rejected = 0;
  for (const fs::path& file : files) {
    const std::string name = file.filename().string();
    const std::vector<std::uint8_t> bytes = readBytes(file);
    const stereo_fuzz::Outcome outcome = stereo_fuzz::fuzzOne(bytes.data(), bytes.size());
    if (startsWith(name, "ok_")) {
      EXPECT_EQ(outcome, stereo_fuzz::Outcome::kAccepted) << name << " was rejected";
    } else if (startsWith(name, "bad_")) {
      EXPECT_EQ(outcome, stereo_fuzz::Outcome::kRejected) << name << " was accepted";
    }
    (outcome == stereo_fuzz::Outcome::kAccepted ? accepted : rejected) += 1;
  }
  // A corpus on one side only would leave the fuzzer far from the other.
  EXPECT_GT(accepted, 0) << "no seed in " << FUZZ_CORPUS_DIR << " is accepted";
  EXPECT_GT(rejected, 0) << "no seed in " << FUZZ_CORPUS_DIR << " is rejected";
}

}  // namespace
