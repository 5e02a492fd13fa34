// stereo_golden: runs a golden model on one rectified pair, writes its disparity map as a Middlebury PFM, and,
// given ground truth, prints Middlebury metrics (optionally beside cv::StereoBM's and cv::StereoSGBM's). Two models: --mode sad (plain
// SAD on raw grey, golden/sad.hpp, or with --cost census, --lr-check N and --median 3 the census cost, left-right
// check and median stages, and with --aggregation sgm semi-global matching, golden/sgm.hpp) and --mode opencv-bm (the cv::StereoBM-compatible model, golden/bm.hpp, whose
// PFM carries the CV_16S code / 16 exactly). Bad input of any kind gives a one-line reason on stderr and exit
// status 2, and leaves no output file behind.
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>

#include "golden/bm.hpp"
#include "golden/opencv_bm.hpp"
#include "golden/opencv_sgbm.hpp"
#include "golden/report_page.hpp"
#include "golden/sad.hpp"
#include "golden/tool_options.hpp"
#include "stereo/bm_config.hpp"
#include "stereo/cli.hpp"
#include "stereo/output_paths.hpp"
#include "stereo/config.hpp"
#include "stereo/errors.hpp"
#include "stereo/html_page.hpp"
#include "stereo/progress.hpp"
#include "stereo/ground_truth.hpp"
#include "stereo/metrics_json.hpp"
#include "stereo/image_io.hpp"
#include "stereo/metrics.hpp"
#include "stereo/mode_options.hpp"
#include "stereo/sanity.hpp"
#include "stereo/warnings.hpp"

namespace {

constexpr const char* kTool = "stereo_golden";

using Options = golden::ToolOptions;

const std::map<std::string, stereo::MaskKind>& maskKinds() {
  static const std::map<std::string, stereo::MaskKind> kinds = {
      {"nonocc", stereo::MaskKind::kNonOccluded},
      {"all", stereo::MaskKind::kAll},
      {"disc", stereo::MaskKind::kDiscontinuity},
      {"mask0nocc", stereo::MaskKind::kMask0Nocc},
      {"known", stereo::MaskKind::kKnownDisparity},
  };
  return kinds;
}

bool endsWithPfm(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".pfm";
}

std::string sizeText(const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

void requireSameSize(const cv::Mat& m, const cv::Mat& left, const std::string& what, const std::string& path) {
  if (m.size() != left.size())
    throw stereo::InputError(what + " '" + path + "' is " + sizeText(m) + " but the left image is " + sizeText(left));
}

using stereo::Scores;
using stereo::score;
using stereo::toJson;

void printMetricsHeader() {
  std::printf("%-26s %7s %7s %7s %7s %8s %8s %9s\n", "metrics", "bad0.5", "bad1", "bad2", "bad4", "avg_err", "rms",
              "coverage");
}

void printMetricsRow(const std::string& label, const stereo::Metrics& m) {
  std::printf("%-26s %6.2f%% %6.2f%% %6.2f%% %6.2f%% %8.3f %8.3f %8.2f%%\n", label.c_str(), 100.0 * m.bad05,
              100.0 * m.bad1, 100.0 * m.bad2, 100.0 * m.bad4, m.avg_err, m.rms, 100.0 * m.coverage);
}

long long validPixels(const stereo::DisparityMap& map) { return cv::countNonZero(map.valid); }

// report.json's config.{cost, census_window, lr_check, median} (the matching stages' keys; -1 = off), as
// stereo_tb writes them, and config.{aggregation, sgm_paths, sgm_p1, sgm_p2} (the paths as --sgm-paths spells
// them; written always, read only with "sgm") and config.hole_fill.
nlohmann::json matchingConfigJson(const stereo::SadConfig& s) {
  return {{"cost", s.costName()},
          {"census_window", s.census_window},
          {"lr_check", s.lr_check},
          {"median", s.median},
          {"aggregation", s.aggregationName()},
          {"sgm_paths", stereo::sgmPathsName(s.sgm_paths)},
          {"sgm_p1", s.sgm_p1},
          {"sgm_p2", s.sgm_p2},
          {"hole_fill", s.hole_fill}};
}

// The canonical configuration string's matching part (stereo::PipelineConfig::describeMatching()), as stereo_tb
// prints it before the hardware's P and max width.
std::string canonicalMatching(bool bm_mode, const stereo::SadConfig& sad, const stereo::BmConfig& bm) {
  stereo::PipelineConfig c;
  c.sad = bm_mode ? bm.sad : sad;
  c.mode = bm_mode ? stereo::Mode::kOpenCvBm : stereo::Mode::kSad;
  c.bm = bm;
  return c.describeMatching();
}

int run(const Options& given) {
  stereo::checkOutputPaths({{"--out-dir", given.out_dir, stereo::OutputPath::Kind::kFolder}});
  // --scene fills in the images, ground truth, mask and disparity count the command line leaves open.
  stereo::Warnings warnings(kTool);
  const std::optional<stereo::Scene> scene = stereo::openGivenScene(given.scene, given.gt_scale, warnings);
  Options opt = given;
  if (scene) {
    opt.left = scene->left;
    opt.right = scene->right;
    if (opt.gt.empty() && !scene->gt.empty()) {
      opt.gt = scene->gt;
      opt.gt_scale = scene->gt_scale;
      if (opt.mask.empty()) {
        if (const std::optional<stereo::SceneMask> m = stereo::publishedMask(*scene)) {
          opt.mask = m->path;
          opt.mask_kind = stereo::maskKindName(m->kind);
        }
      }
    }
    if (!opt.disparities_given)
      opt.sad.disparities = stereo::sceneDisparities(*scene, opt.matching.openCv() ? 16 : 1, opt.sad.disparities, 256);
  }
  // A --mask's kind from --mask-kind or the file's name, as stereo_tb reads it.
  if (!opt.mask.empty()) opt.mask_kind = stereo::maskKindName(stereo::maskKindFor(opt.mask, opt.mask_kind));
  // Load and check every input before any work, so a bad file costs nothing and writes nothing.
  const cv::Mat1b left = stereo::loadGray(opt.left);
  const cv::Mat1b right = stereo::loadGray(opt.right);
  requireSameSize(right, left, "right image", opt.right);
  const bool bm_mode = opt.matching.openCv();
  opt.matching.checkGiven();
  opt.stages.checkGiven(bm_mode);
  opt.sgbm.checkGiven(opt.with_opencv, "--with-opencv");
  stereo::SadConfig sad = opt.sad;  // with --mode sad, the census, check and median settings too
  if (!bm_mode) opt.stages.applyTo(sad);
  stereo::SadConfig bm_sad = opt.sad;
  if (bm_mode && !opt.window_given) bm_sad.window = stereo::kOpenCvDefaultWindow;
  const stereo::BmConfig bm_config = opt.matching.resolve(bm_sad);
  if (bm_mode)
    bm_config.validateFrame(left.cols, left.rows);
  else
    sad.validateFrame(left.cols, left.rows);
  const stereo::SadConfig& matching = bm_mode ? bm_config.sad : sad;
  const std::string canonical = canonicalMatching(bm_mode, sad, bm_config);

  std::optional<stereo::GroundTruth> truth;
  cv::Mat1b mask;
  if (!opt.gt.empty()) {
    double scale = 1.0;
    if (opt.gt_scale) {
      scale = *opt.gt_scale;
      if (!(scale > 0.0)) throw stereo::InputError("--gt-scale must be > 0, got " + std::to_string(scale));
    } else if (!endsWithPfm(opt.gt)) {
      throw stereo::InputError("ground truth '" + opt.gt +
                               "' is not a PFM file: give its scale with --gt-scale (e.g. 4 for 2003 quarter size)");
    }
    truth = stereo::loadGroundTruth(opt.gt, scale);
    requireSameSize(truth->disparity, left, "ground truth", opt.gt);
    if (!opt.mask.empty()) {
      mask = stereo::loadMask(opt.mask, maskKinds().at(opt.mask_kind));
      requireSameSize(mask, left, "mask", opt.mask);
    }
    stereo::checkScaleForPfm(opt.gt, given.gt_scale, warnings);
    stereo::checkGroundTruthRange(*truth, matching.disparities, left.cols, warnings);
  }
  stereo::checkPairOrder(left, right, matching.disparities, warnings);
  // Beside the BM model, cv::StereoBM runs with exactly its parameters; beside plain SAD, with the nearest legal ones.
  const golden::BmParams bm_params = bm_mode ? golden::toBmParams(bm_config) : golden::BmParams::fromSad(sad);
  const golden::SgbmParams sgbm_params = opt.sgbm.resolve(matching);
  if (opt.with_opencv) golden::checkSgbmParams(sgbm_params, left.size());

  // Checks the folder before the long part; without --out-dir only a --json needs one (the current folder).
  std::optional<stereo::OutputStage> output;
  if (!opt.out_dir.empty() || !opt.json.empty()) output.emplace(opt.out_dir);

  stereo::Progress progress(kTool, stereo::parseProgressMode(opt.progress));
  progress.start("golden model", 1, "frames");
  const auto start = std::chrono::steady_clock::now();
  golden::MatchResult sad_result;
  if (!bm_mode) sad_result = golden::match(left, right, sad);
  const stereo::DisparityMap golden_map = bm_mode ? golden::computeBm(left, right, bm_config) : sad_result.map;
  const double golden_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  progress.finish();
  std::optional<golden::BmResult> bm;
  if (opt.with_opencv) {
    progress.start("cv::StereoBM", 1, "frames");
    bm = golden::runStereoBM(left, right, bm_params);
    progress.finish();
  }
  std::optional<golden::SgbmResult> sgbm;
  if (opt.with_opencv) {
    progress.start("cv::StereoSGBM", 1, "frames");
    sgbm = golden::runStereoSGBM(left, right, sgbm_params);
    progress.finish();
  }
  // In opencv-bm mode the two maps should be equal pixel for pixel (see golden/bm.hpp for OpenCV's bug 1).
  std::optional<long long> bm_mismatches;
  if (bm && bm_mode) bm_mismatches = stereo::DisparityMap::mismatches(golden_map, bm->map);

  std::optional<Scores> golden_scores, bm_scores, sgbm_scores;
  if (truth) {
    golden_scores = score(golden_map, *truth, mask);
    if (bm) bm_scores = score(bm->map, *truth, mask);
    if (sgbm) sgbm_scores = score(sgbm->map, *truth, mask);
    stereo::checkAccuracy(golden_scores->all, "the golden model", warnings);
  }

  // Without --out-dir nothing is written but --json (into the current folder when a bare name), as stereo_tb.
  const bool write_files = !opt.out_dir.empty();
  const std::string pfm_path = write_files ? (std::filesystem::path(output->dir()) / "disparity.pfm").string() : "";
  if (write_files) stereo::writeDisparityPfm(output->stage("disparity.pfm"), golden_map);
  std::string bm_pfm_path;
  if (bm && write_files) {
    bm_pfm_path = (std::filesystem::path(output->dir()) / "disparity_opencv.pfm").string();
    stereo::writeDisparityPfm(output->stage("disparity_opencv.pfm"), bm->map);
  }
  std::string sgbm_pfm_path;
  if (sgbm && write_files) {
    sgbm_pfm_path = (std::filesystem::path(output->dir()) / "disparity_opencv_sgbm.pfm").string();
    stereo::writeDisparityPfm(output->stage("disparity_opencv_sgbm.pfm"), sgbm->map);
  }
  // OutputStage's rule: a bare file name lands in the output folder, a path is taken as given.
  const std::string json_path = opt.json.empty() || std::filesystem::path(opt.json).has_parent_path()
                                    ? opt.json
                                    : (std::filesystem::path(output->dir()) / opt.json).string();
  if (!opt.json.empty()) {
    nlohmann::json j;
    j["left"] = opt.left;
    j["right"] = opt.right;
    j["width"] = left.cols;
    j["height"] = left.rows;
    j["mode"] = opt.matching.mode;
    j["window"] = matching.window;
    j["disparities"] = matching.disparities;
    if (bm_mode) j["bm"] = bm_config.describe();
    j["config"] = matchingConfigJson(matching);
    j["config"]["canonical"] = canonical;
    j["accuracy"] = {{"lr_rejected", sad_result.lrRejectedFraction()},
                     {"lr_rejected_pixels", sad_result.lr_rejected},
                     {"region_pixels", cv::countNonZero(golden::validRegion(left.size(), matching))}};
    if (truth) {
      j["gt"] = opt.gt;
      if (!opt.mask.empty()) j["mask"] = {{"path", opt.mask}, {"kind", opt.mask_kind}};
    }
    j["golden"] = {{"seconds", golden_seconds}, {"valid_pixels", validPixels(golden_map)}, {"output", pfm_path}};
    if (golden_scores) j["golden"]["metrics"] = toJson(*golden_scores);
    if (bm) {
      j["opencv"] = {{"params", bm_params.describe()},
                     {"seconds", bm->seconds},
                     {"valid_pixels", validPixels(bm->map)},
                     {"output", bm_pfm_path}};
      if (bm_mismatches) j["opencv"]["mismatches"] = *bm_mismatches;
      if (bm_scores) j["opencv"]["metrics"] = toJson(*bm_scores);
    }
    if (sgbm) {
      j["opencv_sgbm"] = {{"params", sgbm_params.describe()},
                          {"seconds", sgbm->seconds},
                          {"valid_pixels", validPixels(sgbm->map)},
                          {"output", sgbm_pfm_path}};
      if (sgbm_scores) j["opencv_sgbm"]["metrics"] = toJson(*sgbm_scores);
    }
    if (scene)
      j["scene"] = {{"folder", opt.scene.dir}, {"set", scene->set}, {"name", scene->name},
                    {"gt_scale", scene->gt_scale}, {"frame_id", scene->frame_id}};
    j["warnings"] = warnings.toJson();
    const std::string json_temp = output->stage(opt.json);
    std::ofstream out(json_temp);
    out << j.dump(2) << '\n';
    out.close();
    if (!out) throw stereo::InputError("cannot write '" + json_path + "'");
  }
  golden::GoldenPage page;
  page.command_line = opt.command_line;
  page.summary = std::to_string(left.cols) + " x " + std::to_string(left.rows) + ", " + canonical + ": " + opt.left +
                 " + " + opt.right + (truth ? ", ground truth " + opt.gt : "");
  page.left = &left;
  page.map = &golden_map;
  page.stereobm = bm ? &bm->map : nullptr;
  page.stereosgbm = sgbm ? &sgbm->map : nullptr;
  page.truth = truth ? &*truth : nullptr;
  page.disparities = matching.disparities;
  if (golden_scores) page.golden_metrics = golden_scores->all;
  if (bm_scores) page.stereobm_metrics = bm_scores->all;
  if (sgbm_scores) page.stereosgbm_metrics = sgbm_scores->all;
  if (bm) {
    page.stereobm_params = bm_params.describe();
    page.stereobm_seconds = bm->seconds;
  }
  if (sgbm) {
    page.stereosgbm_params = sgbm_params.describe();
    page.stereosgbm_seconds = sgbm->seconds;
  }
  page.golden_seconds = golden_seconds;
  for (const stereo::Warning& w : warnings.all()) page.warnings.push_back(w.message);
  page.other_files = {"disparity.pfm"};
  if (bm) page.other_files.push_back("disparity_opencv.pfm");
  if (sgbm) page.other_files.push_back("disparity_opencv_sgbm.pfm");
  if (!opt.json.empty() && !std::filesystem::path(opt.json).has_parent_path()) page.other_files.push_back(opt.json);
  std::string written = pfm_path + (bm_pfm_path.empty() ? "" : ", " + bm_pfm_path) +
                        (sgbm_pfm_path.empty() ? "" : ", " + sgbm_pfm_path);
  if (write_files)
    for (const std::string& f : golden::writePicturesAndPage(*output, page))
      written += ", " + (std::filesystem::path(output->dir()) / f).string();
  if (!json_path.empty()) written += (written.empty() ? "" : ", ") + json_path;
  if (output) output->commit();

  const double pixels = static_cast<double>(left.total());
  std::printf("%s: %dx%d, %s\n", kTool, left.cols, left.rows, canonical.c_str());
  if (bm_mode) std::printf("model:    %s\n", bm_config.describe().c_str());
  if (sad.lrCheck())
    std::printf("lr-check: %lld of %lld valid-region pixels rejected (%.2f%%)\n", sad_result.lr_rejected,
                sad_result.region_pixels, 100.0 * sad_result.lrRejectedFraction());
  std::printf("golden:   %lld valid pixels (%.1f%%), compute %.3f s\n", validPixels(golden_map),
              100.0 * validPixels(golden_map) / pixels, golden_seconds);
  if (bm)
    std::printf("opencv:   %lld valid pixels (%.1f%%), compute %.4f s, %s\n", validPixels(bm->map),
                100.0 * validPixels(bm->map) / pixels, bm->seconds, bm_params.describe().c_str());
  if (sgbm)
    std::printf("sgbm:     %lld valid pixels (%.1f%%), compute %.4f s, %s\n", validPixels(sgbm->map),
                100.0 * validPixels(sgbm->map) / pixels, sgbm->seconds, sgbm_params.describe().c_str());
  if (bm_mismatches) {
    std::printf("opencv:   %lld pixels differ from the golden model\n", *bm_mismatches);
    if (bm_config.leftRightCheck() && !bm_config.openCvShortPath())
      std::printf("note:     OpenCV 4.6's left-right check is wrong with prefilter-cap > 31 or window > 21 (bug 1)\n");
  }
  if (golden_scores) {
    printMetricsHeader();
    printMetricsRow("golden, all GT pixels", golden_scores->all);
    if (bm_scores) printMetricsRow("opencv, all GT pixels", bm_scores->all);
    if (sgbm_scores) printMetricsRow("sgbm, all GT pixels", sgbm_scores->all);
    if (golden_scores->masked) {
      printMetricsRow("golden, mask " + opt.mask_kind, *golden_scores->masked);
      if (bm_scores) printMetricsRow("opencv, mask " + opt.mask_kind, *bm_scores->masked);
      if (sgbm_scores) printMetricsRow("sgbm, mask " + opt.mask_kind, *sgbm_scores->masked);
    }
  }
  if (written.empty())
    std::printf("wrote    nothing (--out-dir DIR writes disparity.pfm, the pictures and report.html)\n");
  else
    std::printf("wrote %s\n", written.c_str());
  return stereo::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  CLI::App app{"Golden block matching on a rectified pair (SAD or census cost, window sum or semi-global "
               "aggregation); writes DIR/disparity.pfm (+inf = invalid)."};
  stereo::setUpTool(app, kTool, {{"OpenCV", cv::getVersionString()}, {"SystemC", "(not used by this tool)"}});
  golden::addToolOptions(app, opt);
  opt.command_line = stereo::commandLine(argc, argv);
  return stereo::runTool(kTool, app, argc, argv, [&] { return run(opt); });
}
