// What every command-line tool of the project shares: one command-line style (--help in the same groups,
// --version), one-line errors with exit status 2, and output files that appear all together or not at all.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace stereo {

// The groups of every tool's --help, in this order. Put each option in one: `app.add_option(...)->group(cli::kInput)`.
namespace cli {
inline constexpr const char* kInput = "Input";        // images, ground truth, masks, scenes, frames
inline constexpr const char* kMatching = "Matching";  // --mode, --window, --disparities, cv::StereoBM's parameters
inline constexpr const char* kHardware = "Hardware";  // P, line-buffer width, clock, target, device, model
inline constexpr const char* kFaults = "Faults";      // seed, input gaps, output stalls, resets, fault injection
inline constexpr const char* kOutput = "Output";      // files written, waveforms, reports, progress, --quiet
inline constexpr const char* kSweep = "Sweep";        // stereo_dse: how the sweep runs and what it picks
inline constexpr const char* kBenchmark = "Benchmark";  // stereo_bench: repeats, what is timed
inline constexpr const char* kGeneral = "General";    // --help, --version
}  // namespace cli

// A library the tool is built with and its version, for --version.
struct LibraryVersion {
  std::string name, version;
};

// "<tool> <project version> (git <revision>)" and one line per library, as --version prints it.
std::string versionText(const std::string& tool, const std::vector<LibraryVersion>& libraries);

// The style every tool shares: the app's name (the usage line then reads "Usage: <tool> [OPTIONS]"),
// --help and --version in the General group, and the help's groups listed in cli::'s order, whatever order the
// options are declared in. Call it right after constructing the app.
void setUpTool(CLI::App& app, const std::string& tool, const std::vector<LibraryVersion>& libraries);

// Validators with one-line messages: "--gt-scale: must be a positive number, got 0" (CLI11's PositiveNumber
// prints its range, DBL_MAX in 309 digits). Non-numbers, NaN and infinity are refused too.
CLI::Validator positiveNumber();
CLI::Validator nonNegativeNumber();

// Exit statuses shared by the tools (documented in the README).
enum ExitStatus : int {
  kExitOk = 0,
  kExitVerificationFailed = 1,  // ran, and a check failed (mismatch, protocol violation, watchdog)
  kExitUsage = 2,               // bad command line or bad input: one-line reason on stderr
  kExitInternal = 3,            // a bug in the tool: one-line reason on stderr
};

// Parses argv into app, then runs body. CLI11 parse errors, stereo::ConfigError and stereo::InputError become
// "<tool>: <reason>" on stderr and kExitUsage; --help and --version print to stdout and return kExitOk; any other exception
// becomes kExitInternal. Returns body's status otherwise.
int runTool(const std::string& tool, CLI::App& app, int argc, char** argv, const std::function<int()>& body);

// Output files staged under temporary names inside the output folder and renamed into place by commit(), so
// a failed run leaves no partial output. The constructor creates the folder when missing and checks that it
// is writable (InputError otherwise).
class OutputStage {
 public:
  explicit OutputStage(std::string dir);
  // Removes staged files that were never committed, and the folder itself when this stage created it and it is
  // still empty (a run that fails leaves no empty output folder behind).
  ~OutputStage();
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
  bool created_ = false;  // dir did not exist before the constructor
};

}  // namespace stereo
