// stereo_golden's options on a CLI::App (see golden/tool_options.hpp).
#include "golden/tool_options.hpp"

#include <string>

#include <CLI/CLI.hpp>

#include "stereo/cli.hpp"
#include "stereo/progress.hpp"

namespace golden {

void addToolOptions(CLI::App& app, ToolOptions& opt) {
  // An empty file name would otherwise read as "not given": --gt "" would drop the ground truth, and with it the
  // --gt-scale and --mask that need it, without a word.
  const CLI::Validator file_name(
      [](std::string& value) { return value.empty() ? std::string("a file name must not be empty") : std::string(); },
      "FILE");
  namespace group = stereo::cli;
  auto* left = app.add_option("--left", opt.left, "left image (converted to grey)")
                   ->check(file_name)
                   ->group(group::kInput);
  auto* right = app.add_option("--right", opt.right, "right image (converted to grey)")
                    ->check(file_name)
                    ->group(group::kInput);
  auto* gt = app.add_option("--gt", opt.gt, "left-view ground truth (PGM/PNG with 0 = unknown, or PFM)")
                 ->check(file_name)
                 ->group(group::kInput);
  auto* gt_scale = app.add_option("--gt-scale", opt.gt_scale, "ground-truth value / scale = disparity in pixels (PFM: 1)")
      ->check(stereo::positiveNumber())
      ->group(group::kInput);
  auto* window = app.add_option("--window", opt.sad.window,
                                 "window size (odd; 1 too with --aggregation sgm); default 9, or 21 (StereoBM's "
                                 "blockSize) with --mode opencv-bm")
                     ->group(group::kMatching);
  app.add_option("--disparities", opt.sad.disparities, "disparities searched: 0 .. N-1")
      ->capture_default_str()
      ->group(group::kMatching);
  app.add_option("--out-dir", opt.out_dir,
                 "writes disparity.pfm, the pictures and report.html here (created when missing); without it no "
                 "files but --json, as stereo_tb")
      ->group(group::kOutput);
  auto* mask = app.add_option("--mask", opt.mask, "evaluation mask (metrics also over the mask)")
                   ->check(file_name)
                   ->group(group::kInput);
  app.add_option("--mask-kind", opt.mask_kind, "how to read --mask (default: from its file name, as stereo_tb)")
      ->check(CLI::IsMember({"nonocc", "all", "disc", "mask0nocc", "known"}))
      ->needs(mask)
      ->group(group::kInput);
  app.add_flag("--with-opencv", opt.with_opencv,
               "also run cv::StereoBM and cv::StereoSGBM and write DIR/disparity_opencv.pfm and "
               "DIR/disparity_opencv_sgbm.pfm: StereoBM with --mode opencv-bm's parameters (and count the pixels "
               "that differ), with --mode sad with the window raised to 5; StereoSGBM with the --sgbm-* options; "
               "disparities rounded up to 16")
      ->group(group::kOutput);
  app.add_option("--report,--json", opt.json, "write the numbers as JSON (a bare file name goes into --out-dir)")
      ->group(group::kOutput);
  stereo::addModeOptions(app, opt.matching);
  stereo::addMatchingOptions(app, opt.stages);
  addSgbmOptions(app, opt.sgbm);
  stereo::addProgressOption(app, opt.progress);
  stereo::addSceneOptions(app, opt.scene);
  CLI::Option* scene = app.get_option("--scene");
  scene->excludes(left)->excludes(right);
  CLI::Option* disparities = app.get_option("--disparities");
  // --mode opencv-bm changes the window's default, and a scene the disparities', so the tool must know whether
  // they were given. The images and ground truth come from --left/--right/--gt or from --scene.
  app.parse_complete_callback([&opt, window, disparities, left, right, gt, gt_scale, mask, scene] {
    opt.window_given = window->count() > 0;
    opt.disparities_given = disparities->count() > 0;
    const bool from_scene = scene->count() > 0;
    if (!from_scene && left->count() == 0) throw CLI::RequiredError("--left (or --scene)");
    if (!from_scene && right->count() == 0) throw CLI::RequiredError("--right (or --scene)");
    if (gt_scale->count() > 0 && gt->count() == 0 && !from_scene) throw CLI::RequiresError("--gt-scale", "--gt or --scene");
    if (mask->count() > 0 && gt->count() == 0 && !from_scene) throw CLI::RequiresError("--mask", "--gt or --scene");
  });
}

}  // namespace golden
