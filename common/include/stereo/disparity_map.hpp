// A disparity map as every producer in this project returns it: integer values with a fixed number of
// fractional bits, and a validity flag beside each value (never a magic disparity).
#pragma once

#include <opencv2/core.hpp>

namespace stereo {

struct DisparityMap {
  cv::Mat1s value;      // disparity * 2^frac_bits; meaningful only where valid
  cv::Mat1b valid;      // 255 = a disparity was produced, 0 = outside the valid region or filtered
  int frac_bits = 0;    // 0 for plain SAD (whole pixels); 4 for cv::StereoBM's CV_16S output

  // Disparity in pixels, +inf where invalid (the Middlebury PFM convention for "no value").
  cv::Mat1f toFloat() const;
  // Number of pixels whose value or validity differs between a and b (value compared only where both are valid).
  static long long mismatches(const DisparityMap& a, const DisparityMap& b, long long* validity_mismatches = nullptr);
  // 255 at each pixel mismatches() counts, 0 elsewhere.
  static cv::Mat1b differences(const DisparityMap& a, const DisparityMap& b);
};

}  // namespace stereo
