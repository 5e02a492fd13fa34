// What every fuzz target in tests/fuzz provides and uses. A target is one function, fuzzOne, that feeds one input
// to a parser of the project and checks the parser's contract; it is linked either with libFuzzer's entry point
// (libfuzzer_entry.cpp, built by tools/fuzz.sh with clang) or with the seed-corpus replay test
// (corpus_replay_test.cpp, a unit test of the normal build).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace stereo_fuzz {

enum class Outcome {
  kAccepted,  // the parser returned a result, and the result kept the contract
  kRejected,  // the parser threw stereo::InputError (or the tool's equivalent), as it must for bad input
};

// Defined once per target. Anything other than a clean result or an InputError (another exception, a crash, a
// broken contract) must end the process, so that libFuzzer and the replay test both see it.
Outcome fuzzOne(const std::uint8_t* data, std::size_t size);

// A broken contract: say which, and abort (libFuzzer keeps the input as a crash artifact).
[[noreturn]] inline void contractBroken(const char* what) {
  std::fprintf(stderr, "fuzz contract broken: %s\n", what);
  std::abort();
}

inline void require(bool condition, const char* what) {
  if (!condition) contractBroken(what);
}

// A file holding one fuzz input, in /dev/shm when it exists (the parsers take paths; memory-backed files keep
// tens of thousands of runs a second possible). The name carries the process id, so parallel runs do not meet.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& name) : path_(folder() / (prefix() + name)) {}
  ~ScratchFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  // Replaces the file's content; a failure to write is the harness's fault, not the parser's.
  void write(const std::uint8_t* data, std::size_t size) const {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) contractBroken("cannot write the scratch file (harness failure)");
  }
  std::string path() const { return path_.string(); }
  // The scratch folder itself, for checks on paths the parser builds from it.
  static std::filesystem::path folder() {
    std::error_code ec;
    if (std::filesystem::is_directory("/dev/shm", ec)) return "/dev/shm";
    return std::filesystem::temp_directory_path();
  }

 private:
  static std::string prefix() { return "stereo_fuzz_" + std::to_string(::getpid()) + "_"; }
  std::filesystem::path path_;
};

}  // namespace stereo_fuzz
