// A test's own scratch folder: <temp>/<prefix><name>_<pid>, emptied when made and removed with the object, so
// tests run side by side (ctest -j, the ASan build) never share one.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace tooltest {

class ScratchDir {
 public:
  ScratchDir(const std::string& prefix, const std::string& name)
      : path_(std::filesystem::temp_directory_path() / (prefix + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  // Named after the running test.
  explicit ScratchDir(const std::string& prefix)
      : ScratchDir(prefix, ::testing::UnitTest::GetInstance()->current_test_info()->name()) {}
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  operator const std::filesystem::path&() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace tooltest
