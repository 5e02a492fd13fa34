// Progress of a tool's long steps on stderr: the step's name, its percentage and the time left, on one line that
// updates in place on a terminal, or a line every few seconds otherwise (a log, CI). `--progress auto|always|never`
// chooses: auto = only when stderr is a terminal. update() is cheap enough to call once per simulation step (one
// clock read; nothing is printed more often than the line's period).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace CLI {
class App;
}

namespace stereo {

enum class ProgressMode { kAuto, kAlways, kNever };

// --progress auto|always|never into `mode` (default auto).
void addProgressOption(CLI::App& app, std::string& mode);
ProgressMode parseProgressMode(const std::string& mode);

class Progress {
 public:
  // `tool` prefixes each line. Shown when mode is kAlways, or kAuto and `out` is a terminal. On a terminal the line
  // is redrawn every 0.25 s; otherwise a line is written every `line_period_s` seconds.
  Progress(std::string tool, ProgressMode mode, std::FILE* out = stderr, double line_period_s = 5.0);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  bool enabled() const { return enabled_; }
  bool terminal() const { return terminal_; }

  // A new step of `total` units (e.g. output pixels, frames); `unit` names them. Off a terminal its first line is
  // written at once.
  void start(const std::string& step, double total, const std::string& unit);
  // `done` units of the current step are complete (0 .. total).
  void update(double done);
  // The step is complete: the terminal line is cleared; in line mode a final line says how long it took, when the
  // step lasted longer than one line period (a short step leaves the log alone).
  void finish();

  // "42 %, 1:05 left" for `done` of `total` after `elapsed_s` seconds; before 1 % (or 0.5 s) no estimate, then
  // "0 %, 0:12 elapsed" once a second has passed.
  static std::string describe(double done, double total, double elapsed_s);

 private:
  using Clock = std::chrono::steady_clock;
  void print(bool final_line);

  std::string tool_, step_, unit_;
  std::FILE* out_;
  bool enabled_ = false, terminal_ = false, active_ = false, printed_ = false;
  double total_ = 0.0, done_ = 0.0, period_s_;
  Clock::time_point started_, last_print_;
  std::size_t last_width_ = 0;
};

}  // namespace stereo
