#include "frame_scorer.hpp"

#include <utility>

#include "golden/bm.hpp"
#include "matching_report.hpp"

namespace tb {

FrameScorer::FrameScorer(const stereo::PipelineConfig& config, GroundTruthFrames& truth, const cv::Mat1b& mask,
                         bool keep_stereobm, std::optional<golden::SgbmParams> sgbm)
    : config_(config),
      bm_config_(config.bmConfig()),
      bm_params_(config.openCvMode() ? golden::toBmParams(bm_config_) : golden::BmParams::fromSad(config.sad)),
      sgbm_params_(std::move(sgbm)),
      truth_(truth),
      mask_(mask),
      keep_stereobm_(keep_stereobm) {}

void FrameScorer::operator()(const FrameOutcome& f) {
  FrameRow row;
  row.outcome = f;
  row.outcome.frame = nullptr;
  row.outcome.output = nullptr;
  row.passed = !f.abandoned && f.value_mismatches == 0 && f.validity_mismatches == 0 &&
               f.compared_pixels == static_cast<long long>(f.output->value.total());
  if (!f.abandoned) {
    stereo::DisparityMap out = *f.output;
    if (config_.openCvMode() && bm_config_.speckleFilter()) {
      const cv::Mat1b speckles =
          golden::speckleRejects(out.value, out.valid, bm_config_.speckle_window_size, bm_config_.speckle_range);
      out.valid.setTo(0, speckles);
      out.value.setTo(stereo::BmConfig::kFiltered, speckles);
    }
    std::optional<golden::BmResult> opencv_run;
    std::optional<golden::SgbmResult> sgbm_run;
    if (config_.openCvMode()) {
      opencv_run = golden::runStereoBM(f.frame->left, f.frame->right, bm_params_);
      row.opencv_mismatches = stereo::DisparityMap::mismatches(out, opencv_run->map);
      row.opencv_unexplained = row.opencv_mismatches;
      if (bm_config_.leftRightCheck()) {
        // The hardware's check has only the valid region's votes: it may differ from cv::StereoBM exactly where
        // the golden model's answer with all of OpenCV's votes differs from its answer with those.
        const cv::Mat1b border = stereo::DisparityMap::differences(
            golden::computeBm(f.frame->left, f.frame->right, bm_config_),
            golden::computeBm(f.frame->left, f.frame->right, bm_config_, golden::BmVoters::kValidRegion));
        row.border_vote_pixels = cv::countNonZero(border);
        // On OpenCV's 32-bit path its own check is corrupt (docs/stereobm_behaviour.md): no verdict there.
        row.opencv_unexplained =
            bm_config_.openCvShortPath()
                ? cv::countNonZero(stereo::DisparityMap::differences(out, opencv_run->map) != border)
                : 0;
        opencv_border_votes_ += row.border_vote_pixels;
      }
      opencv_mismatches_ += row.opencv_mismatches;
      opencv_unexplained_ += row.opencv_unexplained;
      opencv_compared_ += static_cast<long long>(out.value.total());
      row.passed = row.passed && row.opencv_unexplained == 0;
    }
    if (!truth_.empty()) {
      const stereo::GroundTruth& gt = truth_.at(f.index);
      const stereo::Scores model_scores = stereo::score(out, gt, mask_);
      row.model = model_scores.all;
      if (!opencv_run) opencv_run = golden::runStereoBM(f.frame->left, f.frame->right, bm_params_);
      const stereo::Scores bm_scores = stereo::score(opencv_run->map, gt, mask_);
      row.opencv_bm = bm_scores.all;
      std::optional<stereo::Scores> sgbm_scores;
      if (sgbm_params_) {
        sgbm_run = golden::runStereoSGBM(f.frame->left, f.frame->right, *sgbm_params_);
        sgbm_scores = stereo::score(sgbm_run->map, gt, mask_);
        row.opencv_sgbm = sgbm_scores->all;
      }
      if (!masked_model_ && model_scores.masked) {
        masked_model_ = model_scores.masked;
        masked_bm_ = bm_scores.masked;
        if (sgbm_scores) masked_sgbm_ = sgbm_scores->masked;
      }
    }
    if (!delivered_) {
      acc_.lr_rejected = lrRejectedFraction(out, config_.sad);
      delivered_left_ = f.frame->left;
      delivered_index_ = f.index;
      if (keep_stereobm_ && !opencv_run) opencv_run = golden::runStereoBM(f.frame->left, f.frame->right, bm_params_);
      if (opencv_run) delivered_stereobm_ = opencv_run->map;
      if (sgbm_run) delivered_stereosgbm_ = sgbm_run->map;
      if (!truth_.empty()) golden_accuracy_ = stereo::score(f.frame->expected, truth_.at(f.index)).all;
      delivered_ = std::move(out);
      if (row.model) {
        acc_.model = *row.model;
        acc_.opencv_bm = row.opencv_bm;
        acc_.opencv_bm_params = bm_params_.describe();
        acc_.opencv_bm_seconds = opencv_run->seconds;
        if (sgbm_run) {
          acc_.opencv_sgbm = row.opencv_sgbm;
          acc_.opencv_sgbm_params = sgbm_params_->describe();
          acc_.opencv_sgbm_seconds = sgbm_run->seconds;
        }
        accuracy_ = acc_;
      }
    }
  }
  rows_.push_back(row);
}

void FrameScorer::finish(double golden_seconds) {
  acc_.golden_seconds = golden_seconds;
  if (accuracy_) accuracy_->golden_seconds = golden_seconds;
}

nlohmann::json FrameScorer::frameTable(const PairSequence& pairs) const {
  nlohmann::json table = nlohmann::json::array();
  for (const FrameRow& r : rows_) {
    const FrameOutcome& f = r.outcome;
    nlohmann::json j{{"frame", f.index},
                     {"left", pairs.left(f.index)},
                     {"right", pairs.right(f.index)},
                     {"passed", r.passed},
                     {"abandoned", f.abandoned},
                     {"compared_pixels", f.compared_pixels},
                     {"golden_mismatches", f.value_mismatches},
                     {"validity_mismatches", f.validity_mismatches},
                     {"first_input_cycle", f.timing.first_input},
                     {"last_output_cycle", f.timing.last_output},
                     {"cycles", f.timing.last_output - f.timing.first_input},
                     {"latency_cycles", f.timing.latency_max}};
    if (r.opencv_mismatches >= 0) j["opencv_mismatches"] = r.opencv_mismatches;
    if (r.border_vote_pixels >= 0) j["opencv_border_vote_pixels"] = r.border_vote_pixels;
    if (!truth_.empty()) j["gt"] = truth_.files()[f.index];
    if (r.model) j["accuracy"] = {{"bad1", r.model->bad1}, {"bad2", r.model->bad2}, {"avg_err", r.model->avg_err},
                                  {"coverage", r.model->coverage}};
    if (r.opencv_bm) j["accuracy"]["opencv_bm_bad1"] = r.opencv_bm->bad1;
    if (r.opencv_sgbm) j["accuracy"]["opencv_sgbm_bad1"] = r.opencv_sgbm->bad1;
    table.push_back(j);
  }
  return table;
}

}  // namespace tb
