#include "stereo/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <CLI/CLI.hpp>

namespace stereo {

void addProgressOption(CLI::App& app, std::string& mode) {
  app.add_option("--progress", mode,
                 "progress with percentage and time left on stderr: auto (only on a terminal), always (a line every "
                 "few seconds when stderr is not a terminal), never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->capture_default_str();
}

ProgressMode parseProgressMode(const std::string& mode) {
  if (mode == "auto") return ProgressMode::kAuto;
  if (mode == "always") return ProgressMode::kAlways;
  if (mode == "never") return ProgressMode::kNever;
  throw std::invalid_argument("progress mode must be auto, always or never, not '" + mode + "'");
}

Progress::Progress(std::string tool, ProgressMode mode, std::FILE* out, double line_period_s)
    : tool_(std::move(tool)), out_(out), period_s_(line_period_s) {
  terminal_ = ::isatty(::fileno(out_)) != 0;
  enabled_ = mode == ProgressMode::kAlways || (mode == ProgressMode::kAuto && terminal_);
}

Progress::~Progress() {
  if (active_) finish();
}

std::string Progress::describe(double done, double total, double elapsed_s) {
  const double fraction = total > 0 ? std::clamp(done / total, 0.0, 1.0) : 0.0;
  char text[64];
  std::snprintf(text, sizeof text, "%3.0f %%", 100.0 * fraction);
  std::string out = text;
  if (fraction >= 0.01 && elapsed_s >= 0.5 && fraction < 1.0) {
    const long long left = std::llround(elapsed_s * (1.0 - fraction) / fraction);
    std::snprintf(text, sizeof text, ", %lld:%02lld left", left / 60, left % 60);
    out += text;
  } else if (fraction < 1.0 && elapsed_s >= 1.0) {
    // No estimate yet (a step of few units, e.g. one frame of a reference model): at least the time it has taken.
    const long long taken = std::llround(elapsed_s);
    std::snprintf(text, sizeof text, ", %lld:%02lld elapsed", taken / 60, taken % 60);
    out += text;
  }
  return out;
}

void Progress::start(const std::string& step, double total, const std::string& unit) {
  if (active_) finish();
  step_ = step;
  unit_ = unit;
  total_ = total;
  done_ = 0.0;
  active_ = true;
  printed_ = false;
  started_ = last_print_ = Clock::now();
  // In a log, say at once what the tool is doing; the figures follow every line period.
  if (enabled_ && !terminal_) print(false);
}

void Progress::update(double done) {
  if (!enabled_ || !active_) return;
  done_ = done;
  const Clock::time_point now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since < (terminal_ ? 0.25 : period_s_)) return;
  last_print_ = now;
  print(false);
}

void Progress::print(bool final_line) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - started_).count();
  char counts[96];
  std::snprintf(counts, sizeof counts, " (%.0f of %.0f %s)", done_, total_, unit_.c_str());
  std::string line = tool_ + ": " + step_ + " ";
  if (final_line) {
    char took[48];
    std::snprintf(took, sizeof took, "done in %.1f s", elapsed);
    line += took;
  } else {
    line += describe(done_, total_, elapsed) + counts;
  }
  if (terminal_) {
    const std::size_t width = line.size();
    if (width < last_width_) line.append(last_width_ - width, ' ');
    std::fprintf(out_, "\r%s", line.c_str());
    last_width_ = width;
  } else {
    std::fprintf(out_, "%s\n", line.c_str());
  }
  std::fflush(out_);
  printed_ = true;
}

void Progress::finish() {
  if (!active_) return;
  active_ = false;
  if (!enabled_ || !printed_) return;
  if (terminal_) {
    std::fprintf(out_, "\r%s\r", std::string(last_width_, ' ').c_str());
    std::fflush(out_);
    last_width_ = 0;
  } else {
    done_ = total_;
    print(true);
  }
}

}  // namespace stereo
