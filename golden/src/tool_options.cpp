// stereo_golden's options on a CLI::App (see golden/tool_options.hpp).
#include "golden/tool_options.hpp"

#include <string>

#include <CLI/CLI.hpp>

#include "stereo/progress.hpp"

namespace golden {

void addToolOptions(CLI::App& app, ToolOptions& opt) {
  // An empty file name would otherwise read as "not given": --gt "" would drop the ground truth, and with it the
  // --gt-scale and --mask that need it, without a word.
  const CLI::Validator file_name(
      [](std::string& value) { return value.empty() ? std::string("a file name must not be empty") : std::string(); },
      "FILE");
  app.add_option("--left", opt.left, "left image (converted to grey)")->required()->check(file_name);
  app.add_option("--right", opt.right, "right image (converted to grey)")->required()->check(file_name);
  auto* gt = app.add_option("--gt", opt.gt, "left-view ground truth (PGM/PNG with 0 = unknown, or PFM)")
                 ->check(file_name);
  app.add_option("--gt-scale", opt.gt_scale, "ground-truth value / scale = disparity in pixels (PFM: 1)")
      ->needs(gt);
  auto* window = app.add_option("--window", opt.sad.window,
                                 "window size (odd); default 9, or 21 (StereoBM's blockSize) with --mode opencv-bm");
  app.add_option("--disparities", opt.sad.disparities, "disparities searched: 0 .. N-1")->capture_default_str();
  app.add_option("--out-dir", opt.out_dir, "output folder (created when missing)")->capture_default_str();
  auto* mask =
      app.add_option("--mask", opt.mask, "evaluation mask (metrics also over the mask)")->needs(gt)->check(file_name);
  auto* kind = app.add_option("--mask-kind", opt.mask_kind, "how to read --mask")
                   ->check(CLI::IsMember({"nonocc", "all", "disc", "mask0nocc"}))
                   ->needs(mask);
  mask->needs(kind);
  app.add_flag("--with-opencv", opt.with_opencv,
               "also run cv::StereoBM and write DIR/disparity_opencv.pfm: with --mode opencv-bm, with the same "
               "parameters (and count the pixels that differ); with --mode sad, window raised to 5 and disparities "
               "rounded up to 16");
  app.add_option("--json", opt.json, "write the numbers as JSON (a bare file name goes into --out-dir)");
  stereo::addModeOptions(app, opt.matching);
  stereo::addMatchingOptions(app, opt.stages);
  stereo::addProgressOption(app, opt.progress);
  // --mode opencv-bm changes the window's default, so the tool must know whether --window was given.
  app.parse_complete_callback([&opt, window] { opt.window_given = window->count() > 0; });
}

}  // namespace golden
