// What the tools need of the operating system to drive other programs: a scratch folder that cleans up after
// itself, and one child process run to completion with its output in files (no shell, so no quoting).
// stereo_dse runs stereo_tb this way, stereo_synth runs Yosys.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace stereo {

// A new folder `prefix` + 6 random characters inside `parent`, removed with everything in it when the object
// goes. Throws stereo::InputError when it cannot be made.
class ScratchDir {
 public:
  ScratchDir(const std::filesystem::path& parent, const std::string& prefix);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct ChildProcess {
  std::string program;                 // a path (not looked up on PATH)
  std::vector<std::string> args;       // after argv[0], which is `program`
  std::string working_dir;             // "" = ours
  std::string stdout_path;             // the child's standard output, truncated first
  std::string stderr_path;             // "" = the same file as stdout
  std::vector<std::string> extra_env;  // "NAME=value" set in the child before our own environment
};

// Starts the child and waits for it; returns its exit status, or -1 when a signal ended it. Throws
// stereo::InputError when it cannot be started.
int runProgram(const ChildProcess& child);

}  // namespace stereo
