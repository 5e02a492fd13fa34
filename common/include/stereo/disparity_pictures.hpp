// Pictures of a run for people: disparity maps in colour with a colour bar and a legend, the ground truth on the
// same scale, and an error map over the grey left image. stereo_tb and stereo_golden write the same files with
// these functions (docs/report.md, "Pictures"); the numbers stay in the PFM files and report.json.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "stereo/disparity_map.hpp"
#include "stereo/ground_truth.hpp"

namespace stereo {

class OutputStage;

// The colour scale's ends in pixels of disparity, shared by every picture of a run so that one colour means one
// disparity in all of them.
struct DisparityRange {
  double low = 0.0;
  double high = 1.0;
};
// The ground truth's known range (floor of its smallest, ceiling of its largest value) when truth is given and
// has a known pixel, else 0 .. disparities - 1.
DisparityRange pictureRange(const GroundTruth* truth, int disparities);

// A disparity image (pixels, non-finite = no value) in colour (OpenCV's JET from `range.low` to `range.high`,
// clamped), the pixels without a value black, with a title above and a colour bar on the right: tick labels in
// pixels and a black swatch named `no_value` (e.g. "invalid (no disparity)"). Images under 240 rows are enlarged
// by a whole factor (nearest neighbour) so that the text stays legible next to them.
cv::Mat3b disparityPicture(const cv::Mat1f& disparity, DisparityRange range, const std::string& title,
                           const std::string& no_value);
cv::Mat3b disparityPicture(const DisparityMap& map, DisparityRange range, const std::string& title);
cv::Mat3b groundTruthPicture(const GroundTruth& truth, DisparityRange range, const std::string& title);

// The error bins of errorPicture, in legend order.
struct ErrorBins {
  long long good = 0;        // |estimate - truth| <= 1 px
  long long up_to_2 = 0;     // 1 < error <= 2 px
  long long up_to_4 = 0;     // 2 < error <= 4 px
  long long over_4 = 0;      // error > 4 px
  long long no_output = 0;   // ground truth known, estimate invalid
  long long unknown = 0;     // no ground truth
};
ErrorBins errorBins(const DisparityMap& map, const GroundTruth& truth);
// The grey left image, dimmed, with each pixel whose error exceeds 1 px coloured by its error bin (yellow 1..2,
// orange 2..4, red > 4 px) and the pixels with ground truth but no output in blue; a legend names each colour with
// its share of the ground-truth pixels. Sizes must match (InputError).
cv::Mat3b errorPicture(const DisparityMap& map, const GroundTruth& truth, const cv::Mat1b& left,
                       const std::string& title);

// Writes a picture as PNG (InputError when it cannot).
void writePicture(const std::string& path, const cv::Mat3b& picture);

// One picture file of a run, as the HTML page lists it.
struct PictureFile {
  std::string file;     // name inside the output folder
  std::string caption;  // what it shows
};
// The pictures of one run, all on pictureRange(truth, disparities): disparity.png (`map`, titled `map_title`),
// and when given gt.png, error.png (`map` against `truth` over `left`), stereobm.png (`stereobm`) and
// stereosgbm.png (`stereosgbm`). Each file is staged in `stage` (written at its commit). Returns the files in that order.
struct RunPictures {
  const cv::Mat1b* left = nullptr;
  const DisparityMap* map = nullptr;
  std::string map_title;
  const GroundTruth* truth = nullptr;       // optional
  const DisparityMap* stereobm = nullptr;   // optional: cv::StereoBM's map of the same pair
  std::string stereobm_title = "cv::StereoBM";
  const DisparityMap* stereosgbm = nullptr; // optional: cv::StereoSGBM's map of the same pair
  std::string stereosgbm_title = "cv::StereoSGBM";
  int disparities = 64;
};
std::vector<PictureFile> writeRunPictures(OutputStage& stage, const RunPictures& pictures);

}  // namespace stereo
