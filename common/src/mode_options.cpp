#include "stereo/mode_options.hpp"

#include <CLI/CLI.hpp>

#include "stereo/cli.hpp"
#include "stereo/errors.hpp"

namespace stereo {

void addModeOptions(CLI::App& app, ModeOptions& o) {
  app.add_option("--mode", o.mode, "sad: SAD on raw grey (the reference design); opencv-bm: cv::StereoBM's algorithm")
      ->check(CLI::IsMember({kModeSad, kModeOpenCvBm}))
      ->capture_default_str()
      ->group(cli::kMatching);
  o.bm_options = {
      app.add_option("--prefilter", o.prefilter, "prefilter: xsobel or normalized (preFilterType)")
          ->check(CLI::IsMember({"xsobel", "normalized"}))
          ->capture_default_str(),
      app.add_option("--prefilter-cap", o.bm.prefilter_cap, "preFilterCap, 1..63")->capture_default_str(),
      app.add_option("--prefilter-size", o.bm.prefilter_size, "preFilterSize (normalized prefilter), odd 5..255")
          ->capture_default_str(),
      app.add_option("--texture-threshold", o.bm.texture_threshold, "textureThreshold, >= 0 (0 = off)")
          ->capture_default_str(),
      app.add_option("--uniqueness-ratio", o.bm.uniqueness_ratio, "uniquenessRatio in percent, >= 0 (0 = off)")
          ->capture_default_str(),
      app.add_option("--disp12-max-diff", o.bm.disp12_max_diff, "disp12MaxDiff in pixels (< 0 = no left-right check)")
          ->capture_default_str(),
      app.add_option("--speckle-window-size", o.bm.speckle_window_size,
                     "speckleWindowSize: largest speckle removed, pixels (0 = off)")
          ->capture_default_str(),
      app.add_option("--speckle-range", o.bm.speckle_range, "speckleRange in 1/16 pixel")->capture_default_str(),
  };
  for (CLI::Option* opt : o.bm_options) opt->group(cli::kMatching);
}

void ModeOptions::checkGiven() const {
  if (openCv()) return;
  for (const CLI::Option* opt : bm_options)
    if (opt->count() > 0) throw InputError(opt->get_name() + " needs --mode " + kModeOpenCvBm);
}

BmConfig ModeOptions::resolve(const SadConfig& sad) const {
  BmConfig b = bm;
  b.sad = sad;
  b.prefilter = prefilter == "normalized" ? BmPrefilter::kNormalizedResponse : BmPrefilter::kXSobel;
  return b;
}

}  // namespace stereo
