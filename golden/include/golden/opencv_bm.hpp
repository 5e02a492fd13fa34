// The same pair through cv::StereoBM, every parameter set explicitly, so reports can show golden and OpenCV
// side by side. StereoBM needs numDisparities a multiple of 16 and blockSize odd in [5, 255]; fromSad() maps
// our window and disparity count onto the nearest legal values and says what it chose.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "stereo/config.hpp"
#include "stereo/disparity_map.hpp"

namespace golden {

struct BmParams {
  int num_disparities = 64;
  int block_size = 9;
  int min_disparity = 0;
  int prefilter_type = 1;  // cv::StereoBM::PREFILTER_XSOBEL
  int prefilter_size = 9;
  int prefilter_cap = 31;
  int texture_threshold = 10;
  int uniqueness_ratio = 15;
  int speckle_window_size = 0;
  int speckle_range = 0;
  int disp12_max_diff = -1;

  // window -> blockSize (raised to 5 when smaller), disparities -> numDisparities (rounded up to a multiple of
  // 16); the remaining fields keep cv::StereoBM::create's defaults.
  static BmParams fromSad(const stereo::SadConfig& config);
  std::string describe() const;  // one line, "numDisparities=64 blockSize=9 ..."
};

struct BmResult {
  stereo::DisparityMap map;  // CV_16S output as is: frac_bits = 4, FILTERED (-16) -> invalid
  double seconds = 0.0;      // wall time of compute() alone
};

// Runs cv::StereoBM single-threaded (cv::setNumThreads(1) for the call, restored afterwards), with every
// setter called explicitly (ROIs empty = whole image). Checks first what compute() would reject, so callers get
// our error types: empty inputs or different sizes -> stereo::InputError; a parameter StereoBM refuses, or
// blockSize >= min(width, height) -> stereo::ConfigError (one line, naming the parameter).
BmResult runStereoBM(const cv::Mat1b& left, const cv::Mat1b& right, const BmParams& params);

}  // namespace golden
