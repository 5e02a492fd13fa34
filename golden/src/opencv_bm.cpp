// Runs cv::StereoBM with every parameter set explicitly, single-threaded and timed, and returns its CV_16S output
// as a stereo::DisparityMap, so reports can put OpenCV's figures beside the golden model's.
#include "golden/opencv_bm.hpp"

#include <algorithm>
#include <utility>
#include <sstream>

#include <opencv2/calib3d.hpp>

#include "golden/opencv_threads.hpp"
#include "stereo/errors.hpp"

namespace golden {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw stereo::ConfigError("cv::StereoBM: " + what);
}

// The checks cv::StereoBM::compute() makes (docs/stereobm_behaviour.md), as ConfigError instead of cv::Exception.
void validate(const BmParams& p, cv::Size frame) {
  const std::string got = ", got ";
  require(p.num_disparities > 0 && p.num_disparities % 16 == 0,
          "numDisparities must be a positive multiple of 16" + got + std::to_string(p.num_disparities));
  require(p.block_size % 2 == 1 && p.block_size >= 5 && p.block_size <= 255,
          "blockSize must be odd and in [5, 255]" + got + std::to_string(p.block_size));
  require(p.block_size < std::min(frame.width, frame.height),
          "blockSize " + std::to_string(p.block_size) + " must be smaller than the image's width and height (" +
              std::to_string(frame.width) + "x" + std::to_string(frame.height) + ")");
  require(p.prefilter_type == cv::StereoBM::PREFILTER_NORMALIZED_RESPONSE ||
              p.prefilter_type == cv::StereoBM::PREFILTER_XSOBEL,
          "preFilterType must be 0 (normalized response) or 1 (x-Sobel)" + got + std::to_string(p.prefilter_type));
  require(p.prefilter_size % 2 == 1 && p.prefilter_size >= 5 && p.prefilter_size <= 255,
          "preFilterSize must be odd and in [5, 255]" + got + std::to_string(p.prefilter_size));
  require(p.prefilter_cap >= 1 && p.prefilter_cap <= 63,
          "preFilterCap must be in [1, 63]" + got + std::to_string(p.prefilter_cap));
  require(p.texture_threshold >= 0, "textureThreshold must be >= 0" + got + std::to_string(p.texture_threshold));
  require(p.uniqueness_ratio >= 0, "uniquenessRatio must be >= 0" + got + std::to_string(p.uniqueness_ratio));
}

}  // namespace

BmParams BmParams::fromSad(const stereo::SadConfig& config) {
  BmParams p;
  p.block_size = std::max(config.window, 5);
  p.num_disparities = (config.disparities + 15) / 16 * 16;
  return p;
}

std::string BmParams::describe() const {
  std::ostringstream s;
  s << "numDisparities=" << num_disparities << " blockSize=" << block_size << " minDisparity=" << min_disparity
    << " preFilterType=" << (prefilter_type == cv::StereoBM::PREFILTER_XSOBEL ? "XSOBEL" : "NORMALIZED_RESPONSE")
    << " preFilterSize=" << prefilter_size << " preFilterCap=" << prefilter_cap
    << " textureThreshold=" << texture_threshold << " uniquenessRatio=" << uniqueness_ratio
    << " speckleWindowSize=" << speckle_window_size << " speckleRange=" << speckle_range
    << " disp12MaxDiff=" << disp12_max_diff;
  return s.str();
}

BmResult runStereoBM(const cv::Mat1b& left, const cv::Mat1b& right, const BmParams& params) {
  if (left.empty() || right.empty()) throw stereo::InputError("cv::StereoBM: an input image is empty");
  if (left.size() != right.size())
    throw stereo::InputError("cv::StereoBM: left image is " + std::to_string(left.cols) + "x" +
                             std::to_string(left.rows) + " but right image is " + std::to_string(right.cols) +
                             "x" + std::to_string(right.rows));
  validate(params, left.size());

  cv::Ptr<cv::StereoBM> bm = cv::StereoBM::create(params.num_disparities, params.block_size);
  bm->setNumDisparities(params.num_disparities);
  bm->setBlockSize(params.block_size);
  bm->setMinDisparity(params.min_disparity);
  bm->setPreFilterType(params.prefilter_type);
  bm->setPreFilterSize(params.prefilter_size);
  bm->setPreFilterCap(params.prefilter_cap);
  bm->setTextureThreshold(params.texture_threshold);
  bm->setUniquenessRatio(params.uniqueness_ratio);
  bm->setSpeckleWindowSize(params.speckle_window_size);
  bm->setSpeckleRange(params.speckle_range);
  bm->setDisp12MaxDiff(params.disp12_max_diff);
  bm->setSmallerBlockSize(0);  // unused by OpenCV 4.6's StereoBM; set so no state is left implicit
  bm->setROI1(cv::Rect());     // empty ROIs: the valid region is computed from the whole image
  bm->setROI2(cv::Rect());

  MatcherRun run = computeCodes(*bm, left, right, params.min_disparity);
  return BmResult{std::move(run.map), run.seconds};
}

}  // namespace golden
