// The same pair through cv::StereoSGBM (OpenCV's semi-global block matching), every parameter set explicitly, so
// reports can show the golden model beside the library SGM users compare with. Measured on OpenCV 4.6
// (docs/opencv_compat.md, "cv::StereoSGBM"): compute() itself refuses almost nothing but silently replaces
// several values (blockSize 0 or even, P1 <= 0, P2 <= P1, preFilterCap below 15 or even, a negative
// uniquenessRatio, disp12MaxDiff <= 0); checkSgbmParams refuses each of them instead, naming the parameter.
#pragma once

#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "stereo/config.hpp"
#include "stereo/disparity_map.hpp"

namespace golden {

// cv::StereoSGBM's modes: MODE_SGBM (5 paths, one pass), MODE_HH (the full 8 paths, two passes), MODE_SGBM_3WAY
// (5 paths, three-way parallel), MODE_HH4 (4 paths).
enum class SgbmMode { kSgbm, kHH, kSgbm3Way, kHH4 };
// The option value ("sgbm", "hh", "sgbm3way", "hh4") and OpenCV's name ("MODE_SGBM", ...).
const char* sgbmModeName(SgbmMode mode);
const char* sgbmModeOpenCvName(SgbmMode mode);
// nullopt when `name` is none of the option values.
std::optional<SgbmMode> parseSgbmMode(const std::string& name);

struct SgbmParams {
  static constexpr int kChannels = 1;  // the images are grey
  // OpenCV's documented smoothness penalties: 8 and 32 x channels x blockSize^2.
  static constexpr int kP1PerWindowPixel = 8;
  static constexpr int kP2PerWindowPixel = 32;
  static constexpr int kDefaultBlockSize = 5;
  static constexpr int kOff = -1;  // disp12MaxDiff: no left-right check
  static constexpr int p1For(int block_size) { return kP1PerWindowPixel * kChannels * block_size * block_size; }
  static constexpr int p2For(int block_size) { return kP2PerWindowPixel * kChannels * block_size * block_size; }

  int min_disparity = 0;
  int num_disparities = 64;
  int block_size = kDefaultBlockSize;
  int p1 = p1For(kDefaultBlockSize);
  int p2 = p2For(kDefaultBlockSize);
  // -1 = off. OpenCV 4.6's StereoSGBM runs any value <= 0 as 1 (the check is always on), so off is handed to it
  // as numDisparities, which no disparity pair can exceed; 0 is refused.
  int disp12_max_diff = kOff;
  int prefilter_cap = 31;
  int uniqueness_ratio = 10;
  int speckle_window_size = 0;
  int speckle_range = 0;
  SgbmMode mode = SgbmMode::kSgbm;

  // disparities -> numDisparities (rounded up to a multiple of 16); the other fields keep the defaults above.
  static SgbmParams fromSad(const stereo::SadConfig& config);
  // The value setDisp12MaxDiff receives (see disp12_max_diff).
  int openCvDisp12MaxDiff() const;
  std::string describe() const;  // one line, "numDisparities=64 blockSize=5 ... mode=MODE_SGBM"
};

// What cv::StereoSGBM would refuse or silently change, for a frame of `frame` pixels: stereo::ConfigError, one
// line naming the parameter. Tools call it before any work; runStereoSGBM calls it too.
void checkSgbmParams(const SgbmParams& params, cv::Size frame);

struct SgbmResult {
  stereo::DisparityMap map;  // CV_16S output as is: frac_bits = 4, (minDisparity - 1) x 16 -> invalid
  double seconds = 0.0;      // wall time of compute() alone
};

// Runs cv::StereoSGBM single-threaded (cv::setNumThreads(1) for the call, restored afterwards) with every setter
// called explicitly. Empty inputs or different sizes -> stereo::InputError; bad parameters -> checkSgbmParams's
// ConfigError. Columns x < minDisparity + numDisparities are always invalid; rows and the right edge are not
// (measured: OpenCV pads the window at the image border).
SgbmResult runStereoSGBM(const cv::Mat1b& left, const cv::Mat1b& right, const SgbmParams& params);

}  // namespace golden
