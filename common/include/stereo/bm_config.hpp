// Parameters of the OpenCV StereoBM-compatible mode: cv::StereoBM's fields under its names (snake_case) and
// with its defaults (StereoBM::create()), checked against the constraints cv::StereoBM::compute() enforces,
// plus the project's own SadConfig limits (the hardware's window and disparity range). Derived widths for the
// hardware are computed here, never retyped. Plain C++17, no OpenCV: the SystemC model reads it too.
//
// Field matrix (OpenCV 4.6 name -> here):
//   numDisparities -> sad.disparities   blockSize -> sad.window      minDisparity -> always 0 in this project
//   preFilterType -> prefilter          preFilterCap -> prefilter_cap preFilterSize -> prefilter_size
//   textureThreshold, uniquenessRatio, disp12MaxDiff, speckleWindowSize, speckleRange -> same names
//   ROI1/ROI2 -> always empty (whole image)   smallerBlockSize -> unused by OpenCV 4.6
#pragma once

#include <cstdint>
#include <string>

#include "stereo/sad_config.hpp"

namespace stereo {

// Numbered as cv::StereoBM::PREFILTER_NORMALIZED_RESPONSE (0) and PREFILTER_XSOBEL (1).
enum class BmPrefilter : int { kNormalizedResponse = 0, kXSobel = 1 };

struct BmConfig {
  // window = blockSize, disparities = numDisparities; OpenCV's defaults are 21 and 64.
  SadConfig sad{21, 64};
  BmPrefilter prefilter = BmPrefilter::kXSobel;
  int prefilter_cap = 31;       // prefiltered pixels lie in [0, 2 cap]; cap is the "zero" level
  int prefilter_size = 9;       // normalized-response prefilter only: odd box size
  int texture_threshold = 10;   // FILTERED when the window's texture sum is below it (0 = off)
  int uniqueness_ratio = 15;    // percent; 0 = off
  int disp12_max_diff = -1;     // left-right check tolerance in pixels; < 0 = off
  int speckle_window_size = 0;  // largest speckle (pixels) removed; 0 = off
  int speckle_range = 0;        // neighbour difference within a speckle, in 1/16 pixel (as StereoBM passes it)

  static constexpr int kMinWindow = 5;     // cv::StereoBM: blockSize odd, >= 5
  static constexpr int kMaxCap = 63;       // preFilterCap in [1, 63]
  static constexpr int kMinPrefilterSize = 5;
  static constexpr int kMaxPrefilterSize = 255;
  static constexpr int kDisparityStep = 16;  // numDisparities a multiple of 16
  static constexpr int kFracBits = 4;        // CV_16S output: disparity * 16
  // cv::StereoBM's 16-bit ("useShorts") path applies when prefilter_cap <= 31 and window <= 21; both paths give
  // the same disparities, but only the 16-bit one computes the left-right check correctly (OpenCV 4.6 bug).
  static constexpr int kShortPathMaxCap = 31;
  static constexpr int kShortPathMaxWindow = 21;

  // OpenCV's constraints and the SadConfig limits; throws ConfigError with a one-line reason.
  void validate() const;
  // validate(), the SadConfig frame checks, and window < min(width, height) as cv::StereoBM requires.
  void validateFrame(int width, int height) const;

  bool leftRightCheck() const { return disp12_max_diff >= 0; }
  bool speckleFilter() const { return speckle_window_size > 0 && speckle_range >= 0; }
  bool openCvShortPath() const { return prefilter_cap <= kShortPathMaxCap && sad.window <= kShortPathMaxWindow; }

  // The CV_16S code of a rejected pixel: 16 * (minDisparity - 1) with minDisparity 0.
  static constexpr std::int16_t kFiltered = -16;

  // Largest values the datapath holds, and their widths in bits (stereo::bitsFor).
  std::uint32_t maxPrefiltered() const { return 2u * static_cast<std::uint32_t>(prefilter_cap); }
  std::uint32_t windowArea() const {
    return static_cast<std::uint32_t>(sad.window) * static_cast<std::uint32_t>(sad.window);
  }
  // Window SAD over prefiltered pixels: window^2 * 2 cap.
  std::uint32_t maxCost() const { return windowArea() * maxPrefiltered(); }
  // Texture sum: window^2 * max |P - cap| = window^2 * cap.
  std::uint32_t maxTextureSum() const { return windowArea() * static_cast<std::uint32_t>(prefilter_cap); }
  int prefilteredBits() const { return bitsFor(maxPrefiltered()); }
  int costBits() const { return bitsFor(maxCost()); }
  int columnCostBits() const {
    return bitsFor(static_cast<std::uint32_t>(sad.window) * maxPrefiltered());
  }
  int textureSumBits() const { return bitsFor(maxTextureSum()); }
  int disparityBits() const { return bitsFor(static_cast<std::uint32_t>(sad.disparities - 1)); }
  // Signed CV_16S output: largest code 16 (D - 1) + 8 (the sub-pixel step adds at most half a pixel), plus sign.
  int outputBits() const {
    return bitsFor(static_cast<std::uint32_t>(16 * (sad.disparities - 1) + 8)) + 1;
  }

  // One line, OpenCV's names: "numDisparities=64 blockSize=21 preFilterType=XSOBEL ...".
  std::string describe() const;
};

}  // namespace stereo
