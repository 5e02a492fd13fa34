// What stereo_tb tells the user about its files and its progress: with --out-dir every file it lists on the
// summary's last line exists (the pictures on one colour scale, report.html), the golden model's accuracy beside the
// model's, cv::StereoSGBM's beside cv::StereoBM's with the --sgbm-* options reaching it; without it the summary says that nothing was written and nothing appears; --progress always writes the
// steps as lines on a stderr that is not a terminal, auto and never write none.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "golden/opencv_sgbm.hpp"
#include "stereo/ground_truth.hpp"
#include "stereo/metrics.hpp"
#include "stereo/pfm.hpp"
#include "../support/tool_run.hpp"

namespace {

namespace fs = std::filesystem;

class ReportFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() / ("stereo_report_files_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    cv::Mat1b left(40, 72);
    cv::randu(left, 0, 255);
    cv::Mat1b right(40, 72, std::uint8_t{0});
    left.colRange(5, 72).copyTo(right.colRange(0, 67));
    ASSERT_TRUE(cv::imwrite((dir_ / "l.png").string(), left));
    ASSERT_TRUE(cv::imwrite((dir_ / "r.png").string(), right));
    stereo::writePfm((dir_ / "gt.pfm").string(), cv::Mat1f(40, 72, 5.0f));
  }
  void TearDown() override { fs::remove_all(dir_); }

  tooltest::ToolRun run(std::vector<std::string> extra) const {
    std::vector<std::string> args = {"--left", (dir_ / "l.png").string(), "--right", (dir_ / "r.png").string(),
                                     "--gt",   (dir_ / "gt.pfm").string(), "--window", "5", "--disparities", "16",
                                     "--frames", "1"};
    args.insert(args.end(), extra.begin(), extra.end());
    return tooltest::runTool(tooltest::toolPath("stereo_tb"), args, dir_);
  }

  static std::string lastLine(const std::string& text) {
    const std::size_t end = text.find_last_not_of('\n');
    const std::size_t start = text.rfind('\n', end);
    return text.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1) + 1);
  }

  fs::path dir_;
};

TEST_F(ReportFiles, TheSummaryEndsWithEveryFileWritten) {
  const fs::path out = dir_ / "out";
  const tooltest::ToolRun r = run({"--out-dir", out.string()});
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  const std::string last = lastLine(r.out);
  EXPECT_EQ(last.rfind("  files        : ", 0), 0u) << last;
  std::vector<std::string> listed;
  for (const auto& entry : fs::directory_iterator(out)) {
    const std::string file = entry.path().string();
    EXPECT_NE(last.find(file), std::string::npos) << file << " written but not listed: " << last;
    listed.push_back(entry.path().filename().string());
  }
  for (const char* f : {"report.html", "report.json", "disparity.pfm", "disparity.png", "gt.png", "error.png",
                        "stereobm.png", "stereosgbm.png"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
    EXPECT_NE(last.find((out / f).string()), std::string::npos) << f;
  }
  EXPECT_EQ(listed.size(), 8u);
  // Every picture has its colour bar or legend: wider than the 72 x 40 image enlarged to at least 240 rows.
  for (const char* f : {"disparity.png", "gt.png", "error.png", "stereobm.png", "stereosgbm.png"}) {
    const cv::Mat p = cv::imread((out / f).string());
    EXPECT_GE(p.rows, 240) << f;
    EXPECT_GT(p.cols, 72 * 6) << f;
  }
  const nlohmann::json j = nlohmann::json::parse(tooltest::readText(out / "report.json"));
  ASSERT_TRUE(j["accuracy"].contains("golden"));
  EXPECT_EQ(j["accuracy"]["golden"]["bad1"], j["accuracy"]["bad1"]) << "the scoreboard passed: the same map";
  EXPECT_EQ(j["accuracy"]["golden"]["evaluated_pixels"], j["accuracy"]["evaluated_pixels"]);
  const std::string html = tooltest::readText(out / "report.html");
  for (const char* part : {"<img src=\"disparity.png\"", "<img src=\"gt.png\"", "<img src=\"error.png\"",
                           "<img src=\"stereobm.png\"", "cv::StereoBM", "<img src=\"stereosgbm.png\"",
                           "cv::StereoSGBM", "golden model", "--out-dir"})
    EXPECT_NE(html.find(part), std::string::npos) << part;
}

// With ground truth cv::StereoSGBM is scored beside cv::StereoBM: report.json's accuracy.opencv_sgbm holds the
// same figures as scoring golden::runStereoSGBM's map here, with the parameters the --sgbm-* options asked for, the
// per-frame table its bad1; bad --sgbm-* values, or the options without ground truth, exit 2 with one line.
TEST_F(ReportFiles, StereoSgbmScoredBesideStereoBm) {
  const fs::path json = dir_ / "r.json";
  cv::Mat1b mask_image(40, 72, std::uint8_t{0});
  mask_image.colRange(30, 72).setTo(255);
  const fs::path mask = dir_ / "nonocc.png";
  ASSERT_TRUE(cv::imwrite(mask.string(), mask_image));
  const tooltest::ToolRun r = run({"--report", json.string(), "--mask", mask.string(), "--sgbm-mode", "hh4",
                                   "--sgbm-block-size", "3", "--sgbm-p2", "500", "--sgbm-disp12-max-diff", "1"});
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("(cv::StereoSGBM numDisparities=16"), std::string::npos) << r.out;
  golden::SgbmParams want = golden::SgbmParams::fromSad({5, 16});
  want.mode = golden::SgbmMode::kHH4;
  want.block_size = 3;
  want.p1 = golden::SgbmParams::p1For(3);
  want.p2 = 500;
  want.disp12_max_diff = 1;
  const golden::SgbmResult sgbm = golden::runStereoSGBM(cv::imread((dir_ / "l.png").string(), cv::IMREAD_GRAYSCALE),
                                                        cv::imread((dir_ / "r.png").string(), cv::IMREAD_GRAYSCALE), want);
  const stereo::Scores scores =
      stereo::score(sgbm.map, stereo::loadGroundTruth((dir_ / "gt.pfm").string(), 1.0), mask_image);
  const stereo::Metrics& m = scores.all;
  ASSERT_GT(m.evaluated_pixels, 0);
  ASSERT_TRUE(scores.masked);

  const nlohmann::json j = nlohmann::json::parse(tooltest::readText(json));
  const nlohmann::json& a = j.at("accuracy").at("opencv_sgbm");
  EXPECT_EQ(a.at("params").get<std::string>(), want.describe());
  EXPECT_GT(a.at("seconds").get<double>(), 0.0);
  EXPECT_EQ(a.at("bad1").get<double>(), m.bad1);
  EXPECT_EQ(a.at("evaluated_pixels").get<long long>(), m.evaluated_pixels);
  EXPECT_EQ(a.at("coverage").get<double>(), m.coverage);
  EXPECT_EQ(a.at("mask").at("region_pixels").get<long long>(), 42 * 40);
  EXPECT_EQ(a.at("mask").at("evaluated_pixels").get<long long>(), scores.masked->evaluated_pixels);
  EXPECT_EQ(a.at("mask").at("bad1").get<double>(), scores.masked->bad1);
  EXPECT_EQ(j.at("frames").at(0).at("accuracy").at("opencv_sgbm_bad1").get<double>(), m.bad1);

  const auto expectRejected = [&](const std::vector<std::string>& args, const std::string& why) {
    const tooltest::ToolRun bad = tooltest::runTool(tooltest::toolPath("stereo_tb"), args, dir_);
    EXPECT_EQ(bad.status, 2) << why << ": " << bad.err;
    EXPECT_EQ(tooltest::countLines(bad.err), 1) << why << ": " << bad.err;
  };
  const std::vector<std::string> pair = {"--left", (dir_ / "l.png").string(), "--right", (dir_ / "r.png").string(),
                                         "--window", "5", "--disparities", "16", "--frames", "1"};
  std::vector<std::string> with_gt = pair;
  with_gt.insert(with_gt.end(), {"--gt", (dir_ / "gt.pfm").string()});
  const auto plus = [](std::vector<std::string> args, const std::vector<std::string>& extra) {
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  expectRejected(plus(with_gt, {"--sgbm-block-size", "4"}), "even blockSize");
  expectRejected(plus(with_gt, {"--sgbm-prefilter-cap", "10"}), "preFilterCap below 15");
  expectRejected(plus(with_gt, {"--sgbm-mode", "fast"}), "unknown mode");
  expectRejected(plus(pair, {"--sgbm-p1", "5"}), "--sgbm-p1 without ground truth");
}

TEST_F(ReportFiles, WithoutAnOutDirTheSummarySaysNothingWasWritten) {
  const tooltest::ToolRun r = run({});
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_NE(lastLine(r.out).find("nothing written"), std::string::npos) << r.out;
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir_)) files.push_back(entry.path().filename().string());
  for (const std::string& f : files)
    EXPECT_TRUE(f == "l.png" || f == "r.png" || f == "gt.pfm" || f.rfind("tool_std", 0) == 0) << f << " appeared";
}

TEST_F(ReportFiles, ProgressAlwaysWritesLinesOffATerminalAutoAndNeverNone) {
  tooltest::ToolRun r = run({"--progress", "always"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("stereo_tb: golden model (frame 0)   0 % (0 of 1 frames)\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("stereo_tb: simulation   0 % (0 of 2880 output pixels)\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("stereo_tb: simulation done in "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "not a terminal: whole lines";
  for (const char* mode : {"auto", "never"}) {
    r = run({"--progress", mode});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.find("simulation"), std::string::npos) << mode << ": " << r.err;
  }
  r = run({"--progress", "sometimes"});
  EXPECT_EQ(r.status, 2) << r.err;
}

}  // namespace
