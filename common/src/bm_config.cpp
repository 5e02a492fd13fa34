// Checks of the StereoBM-compatible parameters: the same constraints, in the same order of importance, as
// cv::StereoBM::compute() (OpenCV 4.6), each with a one-line message naming the command-line option.
#include "stereo/bm_config.hpp"

#include <algorithm>
#include <sstream>
#include <string>

namespace stereo {

namespace {
std::string str(int v) { return std::to_string(v); }
}  // namespace

void BmConfig::validate() const {
  if (sad.window < kMinWindow || sad.window % 2 == 0)
    throw ConfigError("window (blockSize) must be odd and >= " + str(kMinWindow) + ", got " + str(sad.window));
  if (sad.disparities <= 0 || sad.disparities % kDisparityStep != 0)
    throw ConfigError("disparities (numDisparities) must be a positive multiple of " + str(kDisparityStep) +
                      ", got " + str(sad.disparities));
  sad.validate();  // the design's window and disparity limits
  // The census cost, left-right check and median belong to the plain matcher; cv::StereoBM's own left-right check
  // is disp12-max-diff.
  if (sad.census()) throw ConfigError("cost census applies to --mode sad only");
  if (sad.lrCheck())
    throw ConfigError("lr-check applies to --mode sad only (the OpenCV mode's left-right check is disp12-max-diff)");
  if (sad.medianFilter()) throw ConfigError("median applies to --mode sad only");
  if (sad.holeFill()) throw ConfigError("hole-fill applies to --mode sad only");
  if (prefilter != BmPrefilter::kXSobel && prefilter != BmPrefilter::kNormalizedResponse)
    throw ConfigError("prefilter must be xsobel or normalized, got " + str(static_cast<int>(prefilter)));
  if (prefilter_cap < 1 || prefilter_cap > kMaxCap)
    throw ConfigError("prefilter-cap must be in [1, " + str(kMaxCap) + "], got " + str(prefilter_cap));
  if (prefilter_size < kMinPrefilterSize || prefilter_size > kMaxPrefilterSize || prefilter_size % 2 == 0)
    throw ConfigError("prefilter-size must be odd and in [" + str(kMinPrefilterSize) + ", " +
                      str(kMaxPrefilterSize) + "], got " + str(prefilter_size));
  if (texture_threshold < 0)
    throw ConfigError("texture-threshold must be >= 0, got " + str(texture_threshold));
  if (uniqueness_ratio < 0) throw ConfigError("uniqueness-ratio must be >= 0, got " + str(uniqueness_ratio));
}

void BmConfig::validateFrame(int width, int height) const {
  validate();
  sad.validateFrame(width, height);
  if (sad.window >= std::min(width, height))
    throw ConfigError("window (blockSize) " + str(sad.window) + " must be smaller than the image's width and height (" +
                      str(width) + "x" + str(height) + ")");
}

std::string BmConfig::describe() const {
  std::ostringstream s;
  s << "numDisparities=" << sad.disparities << " blockSize=" << sad.window << " minDisparity=0"
    << " preFilterType=" << (prefilter == BmPrefilter::kXSobel ? "XSOBEL" : "NORMALIZED_RESPONSE")
    << " preFilterSize=" << prefilter_size << " preFilterCap=" << prefilter_cap
    << " textureThreshold=" << texture_threshold << " uniquenessRatio=" << uniqueness_ratio
    << " speckleWindowSize=" << speckle_window_size << " speckleRange=" << speckle_range
    << " disp12MaxDiff=" << disp12_max_diff;
  return s.str();
}

}  // namespace stereo
