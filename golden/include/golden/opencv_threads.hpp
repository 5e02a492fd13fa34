// OpenCV's thread count held at one for a scope, so cv::StereoBM and cv::StereoSGBM are timed on one core, as the
// golden model runs, and give the same result on every machine; and the one way both are run and read.
#pragma once

#include <chrono>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>

#include "stereo/disparity_map.hpp"

namespace golden {

// Restores OpenCV's thread count when the scope ends, also when compute() throws.
class SingleThreadScope {
 public:
  SingleThreadScope() : previous_(cv::getNumThreads()) { cv::setNumThreads(1); }
  ~SingleThreadScope() { cv::setNumThreads(previous_); }
  SingleThreadScope(const SingleThreadScope&) = delete;
  SingleThreadScope& operator=(const SingleThreadScope&) = delete;

 private:
  int previous_;
};

// One compute() of an OpenCV matcher on one thread: its CV_16S codes as a map (frac_bits 4, the no-output code
// 16 (minDisparity - 1) invalid) and the wall time of compute() alone.
struct MatcherRun {
  stereo::DisparityMap map;
  double seconds = 0.0;
};
inline MatcherRun computeCodes(cv::StereoMatcher& matcher, const cv::Mat& left, const cv::Mat& right,
                               int min_disparity) {
  cv::Mat disparity;
  MatcherRun run;
  {
    const SingleThreadScope single_thread;
    const auto start = std::chrono::steady_clock::now();
    matcher.compute(left, right, disparity);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  CV_Assert(disparity.type() == CV_16SC1 && disparity.size() == left.size());
  const short no_output = static_cast<short>(16 * (min_disparity - 1));
  run.map.frac_bits = 4;
  run.map.value = disparity;
  run.map.valid = disparity != no_output;
  return run;
}

}  // namespace golden
