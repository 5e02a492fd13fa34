// The SAD matching definition (SadConfig), the design's limits and the error type of every parameter check.
// Part of the one source of truth for parameters (stereo/config.hpp gathers them). Plain C++17, no dependencies.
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

// Bits of an unsigned register holding 0 .. max_value (at least 1).
inline int bitsFor(std::uint32_t max_value) {
  int bits = 1;
  while (bits < 32 && (max_value >> bits) != 0u) ++bits;
  return bits;
}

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

}  // namespace stereo
