// OpenCV's thread count held at one for a scope, so cv::StereoBM and cv::StereoSGBM are timed on one core, as the
// golden model runs, and give the same result on every machine.
#pragma once

#include <opencv2/core/utility.hpp>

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

}  // namespace golden
