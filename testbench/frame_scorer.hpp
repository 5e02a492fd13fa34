// stereo_tb's per-frame scoring: each frame as the testbench hands it over once its outputs are checked. The
// delivered map (the hardware's, with the speckle filter after it in the OpenCV mode when asked for) is compared with
// cv::StereoBM (the OpenCV mode must equal it at every pixel) and scored against the frame's ground truth. The first
// complete frame's map is the one the run writes out and summarises.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "golden/opencv_bm.hpp"
#include "golden/opencv_sgbm.hpp"
#include "report.hpp"
#include "run_inputs.hpp"
#include "stereo/config.hpp"
#include "stereo/disparity_map.hpp"
#include "stereo/metrics.hpp"
#include "testbench.hpp"

namespace tb {

// One line of report.json's per-frame table.
struct FrameRow {
  FrameOutcome outcome;              // output and frame pointers cleared: they do not outlive the callback
  long long opencv_mismatches = -1;  // OpenCV mode: pixels of the delivered map that differ from cv::StereoBM
  // With disp12MaxDiff: pixels where the golden model's left-right check gives another answer with cv::StereoBM's
  // votes (border columns included) than with the valid region's, which the hardware has (-1 without the check).
  long long border_vote_pixels = -1;
  long long opencv_unexplained = 0;  // pixels differing from cv::StereoBM that are not such a pixel (or the reverse)
  std::optional<stereo::Metrics> model, opencv_bm, opencv_sgbm;
  bool passed = false;
};

class FrameScorer {
 public:
  // `truth` may be empty (no accuracy); `mask` may be empty (no masked scores). `keep_stereobm`: run cv::StereoBM on
  // the delivered frame even without ground truth or the OpenCV mode (its picture). `sgbm`: cv::StereoSGBM's
  // parameters, run on every frame with ground truth and scored beside cv::StereoBM (nullopt: not run).
  FrameScorer(const stereo::PipelineConfig& config, GroundTruthFrames& truth, const cv::Mat1b& mask,
              bool keep_stereobm, std::optional<golden::SgbmParams> sgbm = std::nullopt);

  // The testbench's frame callback.
  void operator()(const FrameOutcome& f);
  // After the run: the golden model's time (report.json's simulation.golden_seconds).
  void finish(double golden_seconds);

  const std::vector<FrameRow>& rows() const { return rows_; }
  const stereo::PipelineConfig& config() const { return config_; }
  // The first complete frame: its map, left image, index and cv::StereoBM's map (when run); nullopt when every
  // frame was cut by a reset.
  const std::optional<stereo::DisparityMap>& delivered() const { return delivered_; }
  const cv::Mat1b& deliveredLeft() const { return delivered_left_; }
  std::size_t deliveredIndex() const { return delivered_index_; }
  const stereo::DisparityMap* deliveredStereoBm() const {
    return delivered_stereobm_ ? &*delivered_stereobm_ : nullptr;
  }
  // cv::StereoSGBM's map of the delivered frame (when it had ground truth and StereoSGBM ran).
  const stereo::DisparityMap* deliveredStereoSgbm() const {
    return delivered_stereosgbm_ ? &*delivered_stereosgbm_ : nullptr;
  }
  // The delivered frame's accuracy (nullopt without ground truth) and the golden map's on the same frame.
  const std::optional<Accuracy>& accuracy() const { return accuracy_; }
  const std::optional<stereo::Metrics>& goldenAccuracy() const { return golden_accuracy_; }
  // The first scored frame's scores over the mask (model, cv::StereoBM).
  const std::optional<stereo::Metrics>& maskedModel() const { return masked_model_; }
  const std::optional<stereo::Metrics>& maskedStereoBm() const { return masked_bm_; }
  const std::optional<stereo::Metrics>& maskedStereoSgbm() const { return masked_sgbm_; }
  // OpenCV mode: the delivered maps' pixels that differ from cv::StereoBM, of how many compared.
  long long opencvMismatches() const { return opencv_mismatches_; }
  long long opencvCompared() const { return opencv_compared_; }
  // With disp12MaxDiff: of opencvMismatches(), the border-vote pixels (FrameRow); the run must have no others.
  long long opencvBorderVotePixels() const { return opencv_border_votes_; }
  long long opencvUnexplained() const { return opencv_unexplained_; }
  double goldenSeconds() const { return acc_.golden_seconds; }
  double opencvBmSeconds() const { return acc_.opencv_bm_seconds; }

  // report.json's per-frame table (docs/report.md).
  nlohmann::json frameTable(const PairSequence& pairs) const;

 private:
  stereo::PipelineConfig config_;
  stereo::BmConfig bm_config_;
  golden::BmParams bm_params_;
  std::optional<golden::SgbmParams> sgbm_params_;
  GroundTruthFrames& truth_;
  cv::Mat1b mask_;
  bool keep_stereobm_;

  std::vector<FrameRow> rows_;
  std::optional<stereo::DisparityMap> delivered_;
  cv::Mat1b delivered_left_;
  std::size_t delivered_index_ = 0;
  std::optional<stereo::DisparityMap> delivered_stereobm_, delivered_stereosgbm_;
  std::optional<stereo::Metrics> golden_accuracy_;
  Accuracy acc_;
  std::optional<Accuracy> accuracy_;
  long long opencv_mismatches_ = 0, opencv_compared_ = 0, opencv_border_votes_ = 0, opencv_unexplained_ = 0;
  std::optional<stereo::Metrics> masked_model_, masked_bm_, masked_sgbm_;
};

}  // namespace tb
