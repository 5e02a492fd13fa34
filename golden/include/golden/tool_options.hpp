// stereo_golden's command line: what it holds once parsed, and the declaration of every option on a CLI::App.
// Apart from the tool's main so that a fuzz target (tests/fuzz/fuzz_golden_cli.cpp) parses exactly the tool's
// option set without loading images or running a model.
#pragma once

#include <optional>
#include <string>

#include "golden/sgbm_options.hpp"
#include "stereo/config.hpp"
#include "stereo/matching_options.hpp"
#include "stereo/mode_options.hpp"
#include "stereo/scene_options.hpp"

namespace CLI {
class App;
}

namespace golden {

struct ToolOptions {
  std::string left, right;
  std::string gt;
  std::optional<double> gt_scale;
  stereo::ModeOptions matching;  // --mode and cv::StereoBM's parameters
  stereo::MatchingOptions stages;  // the matching stages: --cost, --census-window, --lr-check, --median (--mode sad)
  stereo::SadConfig sad;
  bool window_given = false;     // --window was on the command line (set when parsing completes)
  std::string out_dir;           // "" = no disparity files, pictures or page (as stereo_tb); --json still written
  std::string mask;
  std::string mask_kind;         // one of nonocc, all, disc, mask0nocc when mask is given
  bool with_opencv = false;
  SgbmOptions sgbm;              // cv::StereoSGBM's --sgbm-* parameters (with --with-opencv)
  std::string json;
  // Pictures, report.html and progress (docs/report.md): the command line the page shows, --progress.
  std::string command_line;
  std::string progress = "auto";
  stereo::SceneOptions scene;     // --scene/--frame-id: images, ground truth, mask and disparities from a folder
  bool disparities_given = false; // --disparities was on the command line (set when parsing completes)
};

// Declares stereo_golden's options on app, bound to options (which must outlive app's parse). The images come
// from --left and --right or from --scene (not both); --gt-scale and --mask need ground truth (--gt or --scene).
void addToolOptions(CLI::App& app, ToolOptions& options);

}  // namespace golden
