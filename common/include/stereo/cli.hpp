// What every command-line tool of the project shares: one-line errors with exit status 2, and output files
// that appear all together or not at all.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace stereo {

// Exit statuses shared by the tools (documented in the README).
enum ExitStatus : int {
  kExitOk = 0,
  kExitVerificationFailed = 1,  // ran, and a check failed (mismatch, protocol violation, watchdog)
  kExitUsage = 2,               // bad command line or bad input: one-line reason on stderr
  kExitInternal = 3,            // a bug in the tool: one-line reason on stderr
};

// Parses argv into app, then runs body. CLI11 parse errors, stereo::ConfigError and stereo::InputError become
// "<tool>: <reason>" on stderr and kExitUsage; --help prints the help and returns kExitOk; any other exception
// becomes kExitInternal. Returns body's status otherwise.
int runTool(const std::string& tool, CLI::App& app, int argc, char** argv, const std::function<int()>& body);

// Output files staged under temporary names inside the output folder and renamed into place by commit(), so
// a failed run leaves no partial output. The constructor creates the folder when missing and checks that it
// is writable (InputError otherwise).
class OutputStage {
 public:
  explicit OutputStage(std::string dir);
  ~OutputStage();  // removes staged files that were never committed
  OutputStage(const OutputStage&) = delete;
  OutputStage& operator=(const OutputStage&) = delete;

  // Temporary path to write `name` (a file name inside dir, or an absolute/relative path elsewhere) to.
  std::string stage(const std::string& name);
  // Renames every staged file to its final name; throws InputError if a rename fails.
  void commit();
  const std::string& dir() const { return dir_; }

 private:
  struct Entry {
    std::string temp, final_path;
  };
  std::string dir_;
  std::vector<Entry> entries_;
  bool committed_ = false;
};

}  // namespace stereo
