// stereo_golden's pictures and report.html (docs/report.md, "Pictures" and "report.html"): the same pictures as
// stereo_tb writes, on the same colour scale, and a page with the command, the run, the pictures and the accuracy.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "stereo/disparity_map.hpp"
#include "stereo/ground_truth.hpp"
#include "stereo/metrics.hpp"

namespace stereo {
class OutputStage;
}

namespace golden {

struct GoldenPage {
  std::string command_line;
  std::string summary;                            // the run in one line (size, mode, window, disparities)
  const cv::Mat1b* left = nullptr;
  const stereo::DisparityMap* map = nullptr;      // the golden model's
  const stereo::DisparityMap* stereobm = nullptr; // cv::StereoBM's (--with-opencv), optional
  const stereo::DisparityMap* stereosgbm = nullptr; // cv::StereoSGBM's (--with-opencv), optional
  const stereo::GroundTruth* truth = nullptr;     // optional
  int disparities = 64;
  std::optional<stereo::Metrics> golden_metrics, stereobm_metrics, stereosgbm_metrics;
  std::string stereobm_params, stereosgbm_params;
  double golden_seconds = 0.0, stereobm_seconds = 0.0, stereosgbm_seconds = 0.0;
  std::vector<std::string> other_files;           // the tool's other files in the folder (PFM, JSON)
  std::vector<std::string> warnings;              // the run's sanity warnings (stereo::Warnings messages)
};

// Stages the pictures and report.html in `stage`; returns their names inside the folder.
std::vector<std::string> writePicturesAndPage(stereo::OutputStage& stage, const GoldenPage& page);

}  // namespace golden
