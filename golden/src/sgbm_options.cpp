// The --sgbm-* options on a CLI::App (see golden/sgbm_options.hpp).
#include "golden/sgbm_options.hpp"

#include <string>

#include <CLI/CLI.hpp>

#include "stereo/cli.hpp"
#include "stereo/errors.hpp"

namespace golden {

void addSgbmOptions(CLI::App& app, SgbmOptions& o) {
  std::vector<std::string> modes;
  for (const SgbmMode m : {SgbmMode::kSgbm, SgbmMode::kHH, SgbmMode::kSgbm3Way, SgbmMode::kHH4})
    modes.push_back(sgbmModeName(m));
  o.all = {
      app.add_option("--sgbm-mode", o.mode,
                     "cv::StereoSGBM's mode: sgbm = MODE_SGBM (5 paths), hh = MODE_HH (8 paths), sgbm3way = "
                     "MODE_SGBM_3WAY, hh4 = MODE_HH4 (4 paths)")
          ->check(CLI::IsMember(modes))
          ->capture_default_str(),
      app.add_option("--sgbm-block-size", o.block_size, "cv::StereoSGBM's blockSize (odd, >= 1)")->capture_default_str(),
      o.p1_option = app.add_option("--sgbm-p1", o.p1,
                                   "cv::StereoSGBM's P1 (>= 1; default " + std::to_string(SgbmParams::kP1PerWindowPixel) +
                                       " x blockSize^2, " + std::to_string(SgbmParams{}.p1) + ")"),
      o.p2_option = app.add_option("--sgbm-p2", o.p2,
                                   "cv::StereoSGBM's P2 (> P1; default " + std::to_string(SgbmParams::kP2PerWindowPixel) +
                                       " x blockSize^2, " + std::to_string(SgbmParams{}.p2) + ")"),
      app.add_option("--sgbm-uniqueness-ratio", o.uniqueness_ratio, "cv::StereoSGBM's uniquenessRatio (>= 0, percent)")
          ->capture_default_str(),
      app.add_option("--sgbm-prefilter-cap", o.prefilter_cap, "cv::StereoSGBM's preFilterCap (odd, 15..127)")
          ->capture_default_str(),
      app.add_option("--sgbm-disp12-max-diff", o.disp12_max_diff,
                     "cv::StereoSGBM's left-right check: -1 = off, or N >= 1")
          ->capture_default_str(),
  };
  for (CLI::Option* opt : o.all) opt->group(stereo::cli::kMatching);
}

void SgbmOptions::checkGiven(bool sgbm_runs, const std::string& why_not) const {
  if (sgbm_runs) return;
  for (const CLI::Option* opt : all)
    if (opt->count() > 0) throw stereo::InputError(opt->get_name() + " has no effect without " + why_not);
}

SgbmParams SgbmOptions::resolve(const stereo::SadConfig& matching) const {
  SgbmParams p = SgbmParams::fromSad(matching);
  const std::optional<SgbmMode> parsed = parseSgbmMode(mode);
  if (!parsed) throw stereo::InputError("--sgbm-mode must be sgbm, hh, sgbm3way or hh4, got '" + mode + "'");
  p.mode = *parsed;
  p.block_size = block_size;
  p.p1 = p1_option != nullptr && p1_option->count() > 0 ? p1 : SgbmParams::p1For(block_size);
  p.p2 = p2_option != nullptr && p2_option->count() > 0 ? p2 : SgbmParams::p2For(block_size);
  p.uniqueness_ratio = uniqueness_ratio;
  p.prefilter_cap = prefilter_cap;
  p.disp12_max_diff = disp12_max_diff;
  return p;
}

}  // namespace golden
