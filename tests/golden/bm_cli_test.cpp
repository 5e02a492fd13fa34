// stereo_golden --mode opencv-bm, run as a separate process on a small synthetic scene: its PFM carries the
// model's CV_16S codes / 16 exactly, --with-opencv finds no differing pixel, the window default follows the mode,
// and bad StereoBM parameters give exit status 2, one line on stderr and no output file.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../support/tool_run.hpp"
#include "generator/scene_generator.hpp"
#include "golden/bm.hpp"
#include "stereo/pfm.hpp"

namespace {

namespace fs = std::filesystem;

class BmCli : public ::testing::Test {
 protected:
  void SetUp() override {
    binary_ = tooltest::toolPath("stereo_golden");
    ASSERT_FALSE(binary_.empty()) << "STEREO_BIN_DIR is not set (stereo_add_gtest sets it)";
    ASSERT_TRUE(fs::exists(binary_)) << binary_;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("stereo_golden_bm_cli_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);

    scenegen::Params params;
    params.width = 120;
    params.height = 57;
    params.max_disparity = 28;
    params.seed = 3;
    const scenegen::Scene scene = scenegen::generate(params);
    left_image_ = scene.left;
    right_image_ = scene.right;
    left_ = (dir_ / "left.png").string();
    right_ = (dir_ / "right.png").string();
    ASSERT_TRUE(cv::imwrite(left_, left_image_));
    ASSERT_TRUE(cv::imwrite(right_, right_image_));
    out_ = dir_ / "out";
  }

  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  tooltest::ToolRun run(std::vector<std::string> extra) const {
    std::vector<std::string> args = {"--left", left_, "--right", right_, "--disparities", "32", "--out-dir",
                                     out_.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return tooltest::runTool(binary_, args, dir_);
  }

  void expectRejected(const std::vector<std::string>& extra, const std::string& why) const {
    const tooltest::ToolRun r = run(extra);
    EXPECT_EQ(r.status, 2) << why << "\nstderr: " << r.err;
    EXPECT_EQ(tooltest::countLines(r.err), 1) << why << "\nstderr: " << r.err;
    EXPECT_FALSE(fs::exists(out_ / "disparity.pfm")) << why;
  }

  fs::path binary_, dir_, out_;
  std::string left_, right_;
  cv::Mat1b left_image_, right_image_;
};

TEST_F(BmCli, PfmCarriesTheCodesOverSixteenExactly) {
  const tooltest::ToolRun r = run({"--mode", "opencv-bm", "--window", "9", "--prefilter-cap", "25",
                                   "--texture-threshold", "5", "--uniqueness-ratio", "10", "--disp12-max-diff", "1",
                                   "--speckle-window-size", "8", "--speckle-range", "16"});
  ASSERT_EQ(r.status, 0) << r.err;
  stereo::BmConfig c;
  c.sad = {9, 32};
  c.prefilter_cap = 25;
  c.texture_threshold = 5;
  c.uniqueness_ratio = 10;
  c.disp12_max_diff = 1;
  c.speckle_window_size = 8;
  c.speckle_range = 16;
  const stereo::DisparityMap want = golden::computeBm(left_image_, right_image_, c);
  const cv::Mat1f got = stereo::readPfm((out_ / "disparity.pfm").string());
  ASSERT_EQ(got.size(), want.value.size());
  long long finite = 0;
  for (int y = 0; y < got.rows; ++y)
    for (int x = 0; x < got.cols; ++x) {
      if (!want.valid(y, x)) {
        ASSERT_TRUE(std::isinf(got(y, x)) && got(y, x) > 0) << "x=" << x << " y=" << y;
        continue;
      }
      ASSERT_EQ(got(y, x) * 16.0f, static_cast<float>(want.value(y, x))) << "x=" << x << " y=" << y;
      ++finite;
    }
  EXPECT_EQ(finite, cv::countNonZero(want.valid));
  EXPECT_GT(finite, 0);
}

TEST_F(BmCli, WithOpenCvFindsNoDifferenceAndTheWindowDefaultFollowsTheMode) {
  tooltest::ToolRun r = run({"--mode", "opencv-bm", "--with-opencv", "--prefilter", "normalized", "--json", "r.json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("0 pixels differ"), std::string::npos) << r.out;
  nlohmann::json j = nlohmann::json::parse(tooltest::readText(out_ / "r.json"));
  EXPECT_EQ(j.at("mode").get<std::string>(), "opencv-bm");
  EXPECT_EQ(j.at("window").get<int>(), 21);  // StereoBM's blockSize default
  EXPECT_EQ(j.at("opencv").at("mismatches").get<long long>(), 0);
  EXPECT_NE(j.at("bm").get<std::string>().find("preFilterType=NORMALIZED_RESPONSE"), std::string::npos);
  EXPECT_GT(j.at("golden").at("valid_pixels").get<long long>(), 0);

  fs::remove_all(out_);
  r = run({"--json", "r.json"});
  ASSERT_EQ(r.status, 0) << r.err;
  j = nlohmann::json::parse(tooltest::readText(out_ / "r.json"));
  EXPECT_EQ(j.at("mode").get<std::string>(), "sad");
  EXPECT_EQ(j.at("window").get<int>(), 9);
  EXPECT_FALSE(j.contains("bm"));
}

TEST_F(BmCli, BadParametersExitTwoWithOneLine) {
  expectRejected({"--mode", "bm"}, "unknown mode");
  expectRejected({"--mode", "opencv-bm", "--prefilter", "sobel"}, "unknown prefilter");
  expectRejected({"--mode", "opencv-bm", "--prefilter-cap", "0"}, "cap 0");
  expectRejected({"--mode", "opencv-bm", "--prefilter-cap", "64"}, "cap 64");
  expectRejected({"--mode", "opencv-bm", "--prefilter-size", "4"}, "even prefilter size");
  expectRejected({"--mode", "opencv-bm", "--texture-threshold", "-1"}, "negative texture threshold");
  expectRejected({"--mode", "opencv-bm", "--uniqueness-ratio", "x"}, "non-numeric uniqueness ratio");
  expectRejected({"--mode", "opencv-bm", "--window", "3"}, "window below StereoBM's 5");
  expectRejected({"--mode", "opencv-bm", "--disparities", "40"}, "disparities not a multiple of 16");
  expectRejected({"--mode", "opencv-bm", "--window", "33"}, "window above the design's 31");
  expectRejected({"--prefilter-cap", "20"}, "a StereoBM option in sad mode");
  const tooltest::ToolRun r = run({"--speckle-range", "4"});
  EXPECT_NE(r.err.find("--speckle-range"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("opencv-bm"), std::string::npos) << r.err;
}

}  // namespace
