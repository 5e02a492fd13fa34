// Runs cv::StereoSGBM with every parameter set explicitly, single-threaded and timed, and returns its CV_16S
// output as a stereo::DisparityMap, so reports can put OpenCV's semi-global figures beside the golden model's.
#include "golden/opencv_sgbm.hpp"

#include <algorithm>
#include <utility>
#include <sstream>
#include <stdexcept>

#include <opencv2/calib3d.hpp>

#include "golden/opencv_threads.hpp"
#include "stereo/errors.hpp"

namespace golden {

namespace {

struct ModeName {
  SgbmMode mode;
  const char* option;
  const char* opencv;
  int value;
};

constexpr ModeName kModes[] = {
    {SgbmMode::kSgbm, "sgbm", "MODE_SGBM", cv::StereoSGBM::MODE_SGBM},
    {SgbmMode::kHH, "hh", "MODE_HH", cv::StereoSGBM::MODE_HH},
    {SgbmMode::kSgbm3Way, "sgbm3way", "MODE_SGBM_3WAY", cv::StereoSGBM::MODE_SGBM_3WAY},
    {SgbmMode::kHH4, "hh4", "MODE_HH4", cv::StereoSGBM::MODE_HH4},
};

const ModeName& modeName(SgbmMode mode) {
  for (const ModeName& m : kModes)
    if (m.mode == mode) return m;
  throw std::logic_error("cv::StereoSGBM: unknown mode " + std::to_string(static_cast<int>(mode)));
}

void requireSgbm(bool ok, const std::string& what) {
  if (!ok) throw stereo::ConfigError("cv::StereoSGBM: " + what);
}

// Below 15 OpenCV 4.6 runs preFilterCap as 15 and an even value as the next odd one (measured); above 127 its
// 8-bit clipped image (0 .. 2 x cap) overflows.
constexpr int kMinPrefilterCap = 15;
constexpr int kMaxPrefilterCap = 127;

}  // namespace

const char* sgbmModeName(SgbmMode mode) { return modeName(mode).option; }
const char* sgbmModeOpenCvName(SgbmMode mode) { return modeName(mode).opencv; }

std::optional<SgbmMode> parseSgbmMode(const std::string& name) {
  for (const ModeName& m : kModes)
    if (name == m.option) return m.mode;
  return std::nullopt;
}

SgbmParams SgbmParams::fromSad(const stereo::SadConfig& config) {
  SgbmParams p;
  p.num_disparities = (config.disparities + 15) / 16 * 16;
  return p;
}

int SgbmParams::openCvDisp12MaxDiff() const { return disp12_max_diff == kOff ? num_disparities : disp12_max_diff; }

std::string SgbmParams::describe() const {
  std::ostringstream s;
  s << "numDisparities=" << num_disparities << " blockSize=" << block_size << " minDisparity=" << min_disparity
    << " P1=" << p1 << " P2=" << p2 << " disp12MaxDiff="
    << (disp12_max_diff == kOff ? std::string("off") : std::to_string(disp12_max_diff))
    << " preFilterCap=" << prefilter_cap << " uniquenessRatio=" << uniqueness_ratio
    << " speckleWindowSize=" << speckle_window_size << " speckleRange=" << speckle_range
    << " mode=" << sgbmModeOpenCvName(mode);
  return s.str();
}

void checkSgbmParams(const SgbmParams& p, cv::Size frame) {
  const std::string got = ", got ";
  requireSgbm(p.num_disparities > 0 && p.num_disparities % 16 == 0,
              "numDisparities must be a positive multiple of 16" + got + std::to_string(p.num_disparities));
  requireSgbm(p.block_size >= 1 && p.block_size % 2 == 1,
              "blockSize must be odd and >= 1 (OpenCV would run " + std::to_string(p.block_size) + " as " +
                  std::to_string(p.block_size <= 0 ? SgbmParams::kDefaultBlockSize : p.block_size | 1) + ")" + got +
                  std::to_string(p.block_size));
  requireSgbm(p.block_size < std::min(frame.width, frame.height),
              "blockSize " + std::to_string(p.block_size) + " must be smaller than the image's width and height (" +
                  std::to_string(frame.width) + "x" + std::to_string(frame.height) + ")");
  requireSgbm(p.p1 >= 1, "P1 must be >= 1 (OpenCV would run it as 2)" + got + std::to_string(p.p1));
  requireSgbm(p.p2 > p.p1 && p.p2 <= SgbmParams::kMaxP2,
              "P2 must be greater than P1 (" + std::to_string(p.p1) + ") and at most " +
                  std::to_string(SgbmParams::kMaxP2) + " (OpenCV's 16-bit costs)" + got + std::to_string(p.p2));
  requireSgbm(p.disp12_max_diff == SgbmParams::kOff || p.disp12_max_diff >= 1,
              "disp12MaxDiff must be -1 (off) or >= 1 (OpenCV runs 0 as 1)" + got + std::to_string(p.disp12_max_diff));
  requireSgbm(p.prefilter_cap % 2 == 1 && p.prefilter_cap >= kMinPrefilterCap && p.prefilter_cap <= kMaxPrefilterCap,
              "preFilterCap must be odd and in [" + std::to_string(kMinPrefilterCap) + ", " +
                  std::to_string(kMaxPrefilterCap) + "] (OpenCV runs it as max(cap, 15) | 1)" + got +
                  std::to_string(p.prefilter_cap));
  requireSgbm(p.uniqueness_ratio >= 0,
              "uniquenessRatio must be >= 0 (OpenCV would run a negative one as 10)" + got +
                  std::to_string(p.uniqueness_ratio));
  requireSgbm(p.speckle_window_size >= 0,
              "speckleWindowSize must be >= 0" + got + std::to_string(p.speckle_window_size));
  requireSgbm(p.speckle_range >= 0, "speckleRange must be >= 0" + got + std::to_string(p.speckle_range));
  modeName(p.mode);  // throws for a value outside the enum
}

SgbmResult runStereoSGBM(const cv::Mat1b& left, const cv::Mat1b& right, const SgbmParams& params) {
  if (left.empty() || right.empty()) throw stereo::InputError("cv::StereoSGBM: an input image is empty");
  if (left.size() != right.size())
    throw stereo::InputError("cv::StereoSGBM: left image is " + std::to_string(left.cols) + "x" +
                             std::to_string(left.rows) + " but right image is " + std::to_string(right.cols) +
                             "x" + std::to_string(right.rows));
  checkSgbmParams(params, left.size());

  cv::Ptr<cv::StereoSGBM> sgbm =
      cv::StereoSGBM::create(params.min_disparity, params.num_disparities, params.block_size);
  sgbm->setMinDisparity(params.min_disparity);
  sgbm->setNumDisparities(params.num_disparities);
  sgbm->setBlockSize(params.block_size);
  sgbm->setP1(params.p1);
  sgbm->setP2(params.p2);
  sgbm->setDisp12MaxDiff(params.openCvDisp12MaxDiff());
  sgbm->setPreFilterCap(params.prefilter_cap);
  sgbm->setUniquenessRatio(params.uniqueness_ratio);
  sgbm->setSpeckleWindowSize(params.speckle_window_size);
  sgbm->setSpeckleRange(params.speckle_range);
  sgbm->setMode(modeName(params.mode).value);

  MatcherRun run = computeCodes(*sgbm, left, right, params.min_disparity);
  return SgbmResult{std::move(run.map), run.seconds};
}

}  // namespace golden
