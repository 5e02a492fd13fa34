// The one source of truth for the matching definition and the pipeline's structural parameters.
// Golden model, SystemC model and testbench all read these types; every constraint is checked here,
// with a message naming the parameter, and derived widths are computed here, never retyped.
// Plain C++17, no dependencies: rtl_model/ includes it without pulling in OpenCV.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace stereo {

// Raised for a parameter or input outside what the design supports; what() is one line.
class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Limits of the design, shared by checks and documentation.
struct Limits {
  static constexpr int kMinWindow = 3;
  static constexpr int kMaxWindow = 31;
  static constexpr int kMinDisparities = 1;
  static constexpr int kMaxDisparities = 256;
  static constexpr int kMaxLineWidth = 8192;  // the column counter is 13 bits wide
  static constexpr int kMaxHeight = 8192;     // the row counter is 13 bits wide
};

// SAD block matching as both models define it: cost(x, y, d) = sum over the w x w window of
// |L(x + i, y + j) - R(x + i - d, y + j)|, d in [0, disparities), winner-take-all, ties to the
// larger disparity (cv::StereoBM's rule). Valid output region: rows [r, H - r) and columns
// [disparities - 1 + r, W - r), r = window / 2 (cv::StereoBM's region with minDisparity 0).
struct SadConfig {
  int window = 9;
  int disparities = 64;

  int radius() const { return window / 2; }
  int firstValidColumn() const { return disparities - 1 + radius(); }
  // Smallest frame the definition accepts: at least one valid column (and row) plus one column of margin,
  // i.e. width >= disparities + window, height >= window.
  int minWidth() const { return disparities + window; }
  int minHeight() const { return window; }
  // Largest window SAD: window^2 * 255.
  std::uint32_t maxCost() const { return static_cast<std::uint32_t>(window) * window * 255u; }

  // Throws ConfigError with a one-line reason.
  void validate() const;
  // Throws ConfigError when a width x height frame cannot be processed with this definition.
  void validateFrame(int width, int height) const;
};

// Structural parameters of the FPGA pipeline, fixed at elaboration.
struct PipelineConfig {
  SadConfig sad;
  int parallel_units = 64;  // P: physical SAD units; must divide sad.disparities
  int max_width = 1024;     // line-buffer depth: widest line the elaborated design accepts

  // The SAD array evaluates P disparities per cycle, so each pixel takes D / P cycles.
  int sweeps() const { return sad.disparities / parallel_units; }
  // Bits of one window cost (ceil(log2(maxCost + 1))), one column cost and one disparity index.
  int costBits() const { return bitsFor(sad.maxCost()); }
  int columnCostBits() const { return bitsFor(static_cast<std::uint32_t>(sad.window) * 255u); }
  int disparityBits() const { return bitsFor(static_cast<std::uint32_t>(sad.disparities - 1)); }
  int columnBits() const { return bitsFor(static_cast<std::uint32_t>(max_width - 1)); }
  // Register levels of the winner-take-all comparator tree over P costs: ceil(log2 P) (none for one unit).
  int wtaLevels() const { return parallel_units <= 1 ? 0 : bitsFor(static_cast<std::uint32_t>(parallel_units - 1)); }

  void validate() const;
  void validateFrame(int width, int height) const;

  static int bitsFor(std::uint32_t max_value) {
    int bits = 1;
    while (bits < 32 && (max_value >> bits) != 0u) ++bits;
    return bits;
  }
};

}  // namespace stereo
