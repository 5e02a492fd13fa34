// The command-line options of cv::StereoSGBM, run beside the model, shared by stereo_golden (with --with-opencv)
// and stereo_tb (with ground truth) so both tools take the same flags: --sgbm-mode sgbm|hh|sgbm3way|hh4,
// --sgbm-block-size, --sgbm-p1, --sgbm-p2, --sgbm-uniqueness-ratio, --sgbm-prefilter-cap, --sgbm-disp12-max-diff.
// Defaults are golden::SgbmParams's; P1 and P2, when not given, follow the block size (8 and 32 x blockSize^2).
#pragma once

#include <string>
#include <vector>

#include "golden/opencv_sgbm.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace golden {

struct SgbmOptions {
  std::string mode = sgbmModeName(SgbmParams{}.mode);
  int block_size = SgbmParams{}.block_size;
  int p1 = SgbmParams{}.p1;
  int p2 = SgbmParams{}.p2;
  int uniqueness_ratio = SgbmParams{}.uniqueness_ratio;
  int prefilter_cap = SgbmParams{}.prefilter_cap;
  int disp12_max_diff = SgbmParams{}.disp12_max_diff;
  // Set by addSgbmOptions.
  CLI::Option* p1_option = nullptr;
  CLI::Option* p2_option = nullptr;
  std::vector<CLI::Option*> all;

  // After parsing: InputError (one line) when an --sgbm-* option was given but StereoSGBM will not run;
  // `why_not` completes "has no effect without ..." (e.g. "--with-opencv").
  void checkGiven(bool sgbm_runs, const std::string& why_not) const;
  // The parameters for `disparities` (numDisparities rounded up to 16); checkSgbmParams then checks them.
  SgbmParams resolve(const stereo::SadConfig& matching) const;
};

// Adds the --sgbm-* options to app's Matching group, bound to options (which must outlive app's parse).
void addSgbmOptions(CLI::App& app, SgbmOptions& options);

}  // namespace golden
