// stereo_golden with the matching stages' options (--cost, --census-window, --lr-check, --median), run as a separate
// process on a small generated pair: its PFM equals golden::match at every pixel for each stage combination (the
// semi-global aggregation's too), its JSON has config.{cost,census_window,lr_check,median}, config.{aggregation,
// sgm_paths,sgm_p1,sgm_p2} and accuracy.lr_rejected, and every bad value or misplaced option
// gives exit status 2, one line on stderr and no output file.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../support/tool_run.hpp"
#include "golden/sad.hpp"
#include "stereo/pfm.hpp"
#include "test_images.hpp"

namespace {

namespace fs = std::filesystem;
using tooltest::ToolRun;

// A 71x33 pair: the right view is the left moved 4 px, with a nearer square pasted at 11 px (occlusion edges, so
// the left-right check has pixels to reject); removed afterwards.
class GoldenMatchingCli : public ::testing::Test {
 protected:
  void SetUp() override {
    binary_ = tooltest::toolPath("stereo_golden");
    ASSERT_FALSE(binary_.empty()) << "STEREO_BIN_DIR is not set (stereo_add_gtest sets it)";
    ASSERT_TRUE(fs::exists(binary_)) << binary_;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("stereo_golden_matching_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    golden_test::Pair p = golden_test::shiftedPair({71, 33}, 4, 5);
    const cv::Mat1b square = golden_test::randomImage({12, 12}, 6);
    square.copyTo(p.left(cv::Rect(40, 10, 12, 12)));
    square.copyTo(p.right(cv::Rect(29, 10, 12, 12)));
    left_img_ = p.left;
    right_img_ = p.right;
    left_ = (dir_ / "left.png").string();
    right_ = (dir_ / "right.png").string();
    ASSERT_TRUE(cv::imwrite(left_, p.left));
    ASSERT_TRUE(cv::imwrite(right_, p.right));
    out_ = dir_ / "out";
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  std::vector<std::string> with(const std::vector<std::string>& extra) const {
    std::vector<std::string> args = {"--left",        left_, "--right",   right_,        "--window", "5",
                                     "--disparities", "16",  "--out-dir", out_.string(), "--json",   "r.json"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
  ToolRun run(const std::vector<std::string>& args) const { return tooltest::runTool(binary_, args, dir_); }

  void expectRejected(const std::vector<std::string>& extra, const std::string& message) const {
    const ToolRun r = run(with(extra));
    EXPECT_EQ(r.status, 2) << message << "\nstderr: " << r.err;
    EXPECT_EQ(tooltest::countLines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << "want '" << message << "', got: " << r.err;
    EXPECT_FALSE(fs::exists(out_ / "disparity.pfm")) << message;
    if (fs::is_directory(out_)) {
      EXPECT_TRUE(fs::is_empty(out_)) << message << ": partial files left";
    }
  }

  fs::path binary_, dir_, out_;
  std::string left_, right_;
  cv::Mat1b left_img_, right_img_;
};

TEST_F(GoldenMatchingCli, EachCombinationEqualsTheLibraryAndReportsItsConfig) {
  struct Combo {
    std::vector<std::string> flags;
    stereo::CostFunction cost;
    int c, lr, median;
  };
  const int off = stereo::SadConfig::kOff;
  const std::vector<Combo> combos = {
      {{}, stereo::CostFunction::kSad, 5, off, off},
      {{"--cost", "census"}, stereo::CostFunction::kCensus, 5, off, off},
      {{"--cost", "census", "--census-window", "3", "--lr-check", "0"}, stereo::CostFunction::kCensus, 3, 0, off},
      {{"--cost", "census", "--census-window", "7", "--lr-check", "1", "--median", "3"},
       stereo::CostFunction::kCensus, 7, 1, 3},
      {{"--cost", "sad", "--lr-check", "2", "--median", "3"}, stereo::CostFunction::kSad, 5, 2, 3},
  };
  bool some_rejected = false;
  for (const Combo& combo : combos) {
    std::string what;
    for (const std::string& f : combo.flags) what += f + " ";
    fs::remove_all(out_);
    const ToolRun r = run(with(combo.flags));
    ASSERT_EQ(r.status, 0) << what << r.err;

    stereo::SadConfig s;
    s.window = 5;
    s.disparities = 16;
    s.cost = combo.cost;
    s.census_window = combo.c;
    s.lr_check = combo.lr;
    s.median = combo.median;
    const golden::MatchResult want = golden::match(left_img_, right_img_, s);
    const cv::Mat1f want_f = want.map.toFloat();
    const cv::Mat1f got = stereo::readPfm((out_ / "disparity.pfm").string());
    ASSERT_EQ(got.size(), want_f.size());
    long long differ = 0;
    for (int y = 0; y < got.rows; ++y)
      for (int x = 0; x < got.cols; ++x)
        differ += std::isinf(want_f(y, x)) ? !(std::isinf(got(y, x)) && got(y, x) > 0) : got(y, x) != want_f(y, x);
    EXPECT_EQ(differ, 0) << what;

    const nlohmann::json j = nlohmann::json::parse(tooltest::readText(out_ / "r.json"));
    EXPECT_EQ(j.at("config").at("cost").get<std::string>(), combo.cost == stereo::CostFunction::kSad ? "sad" : "census")
        << what;
    EXPECT_EQ(j.at("config").at("census_window").get<int>(), combo.c) << what;
    EXPECT_EQ(j.at("config").at("lr_check").get<int>(), combo.lr) << what;
    EXPECT_EQ(j.at("config").at("median").get<int>(), combo.median) << what;
    const auto& acc = j.at("accuracy");
    EXPECT_EQ(acc.at("region_pixels").get<long long>(), want.region_pixels) << what;
    EXPECT_EQ(acc.at("lr_rejected_pixels").get<long long>(), want.lr_rejected) << what;
    EXPECT_DOUBLE_EQ(acc.at("lr_rejected").get<double>(), want.lrRejectedFraction()) << what;
    if (combo.lr == off) {
      EXPECT_EQ(acc.at("lr_rejected").get<double>(), 0.0) << what;
    }
    some_rejected = some_rejected || want.lr_rejected > 0;
    // Valid pixels = region - rejected: the check's count is what the map lost.
    EXPECT_EQ(j.at("golden").at("valid_pixels").get<long long>(), want.region_pixels - want.lr_rejected) << what;
  }
  EXPECT_TRUE(some_rejected) << "the occlusion edges should make the check reject pixels";
}

// --aggregation sgm: the PFM equals golden::match with the same paths and penalties (window 1 and 5, with the check
// and the median), report.json names the aggregation, paths and penalties, and the box default names its own.
TEST_F(GoldenMatchingCli, SgmEqualsTheLibraryAndReportsItsPathsAndPenalties) {
  struct Combo {
    std::vector<std::string> flags;
    int window;
    stereo::Aggregation aggregation;
    unsigned paths;
    int p1, p2, lr, median;
  };
  const int off = stereo::SadConfig::kOff;
  const std::vector<Combo> combos = {
      {{"--aggregation", "sgm"}, 5, stereo::Aggregation::kSgm, stereo::SadConfig::kDefaultSgmPaths,
       stereo::SadConfig::kDefaultSgmP1, stereo::SadConfig::kDefaultSgmP2, off, off},
      {{"--aggregation", "sgm", "--sgm-paths", "all"}, 5, stereo::Aggregation::kSgm, stereo::sgm_path::kAll,
       stereo::SadConfig::kDefaultSgmP1, stereo::SadConfig::kDefaultSgmP2, off, off},
      {{"--aggregation", "sgm", "--sgm-paths", "t,L", "--sgm-p1", "7", "--sgm-p2", "90",
        "--lr-check", "1", "--median", "3"},
       1, stereo::Aggregation::kSgm, stereo::sgm_path::kLeft | stereo::sgm_path::kTop, 7, 90, 1, 3},
      {{}, 5, stereo::Aggregation::kBox, stereo::SadConfig::kDefaultSgmPaths, stereo::SadConfig::kDefaultSgmP1,
       stereo::SadConfig::kDefaultSgmP2, off, off},
  };
  for (const Combo& combo : combos) {
    std::string what;
    for (const std::string& f : combo.flags) what += f + " ";
    fs::remove_all(out_);
    std::vector<std::string> args = with(combo.flags);
    *(std::find(args.begin(), args.end(), "--window") + 1) = std::to_string(combo.window);
    const ToolRun r = run(args);
    ASSERT_EQ(r.status, 0) << what << r.err;
    stereo::SadConfig s;
    s.window = combo.window;
    s.disparities = 16;
    s.aggregation = combo.aggregation;
    s.sgm_paths = combo.paths;
    s.sgm_p1 = combo.p1;
    s.sgm_p2 = combo.p2;
    s.lr_check = combo.lr;
    s.median = combo.median;
    const cv::Mat1f want = golden::match(left_img_, right_img_, s).map.toFloat();
    const cv::Mat1f got = stereo::readPfm((out_ / "disparity.pfm").string());
    ASSERT_EQ(got.size(), want.size());
    long long differ = 0;
    for (int y = 0; y < got.rows; ++y)
      for (int x = 0; x < got.cols; ++x)
        differ += std::isinf(want(y, x)) ? !(std::isinf(got(y, x)) && got(y, x) > 0) : got(y, x) != want(y, x);
    EXPECT_EQ(differ, 0) << what;
    const nlohmann::json j = nlohmann::json::parse(tooltest::readText(out_ / "r.json"));
    const nlohmann::json& config = j.at("config");
    EXPECT_EQ(config.at("aggregation").get<std::string>(), s.aggregationName()) << what;
    EXPECT_EQ(config.at("sgm_paths").get<std::string>(), stereo::sgmPathsName(combo.paths)) << what;
    EXPECT_EQ(config.at("sgm_p1").get<int>(), combo.p1) << what;
    EXPECT_EQ(config.at("sgm_p2").get<int>(), combo.p2) << what;
    const std::string canonical = config.at("canonical").get<std::string>();
    const std::string sgm_part = " sgm " + stereo::sgmPathsName(combo.paths) + " p1 " + std::to_string(combo.p1) +
                                 " p2 " + std::to_string(combo.p2) + " ";
    EXPECT_EQ(canonical.find(sgm_part) != std::string::npos, s.sgm()) << what << canonical;
    // The summary line on stdout carries the same canonical string.
    EXPECT_NE(r.out.find(canonical), std::string::npos) << what << r.out;
  }
  // The box matcher with window 1 is refused with its reason; so is a P2 not above P1.
  fs::remove_all(out_);
  std::vector<std::string> box1 = with({});
  *(std::find(box1.begin(), box1.end(), "--window") + 1) = "1";
  const ToolRun r = run(box1);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("needs --aggregation sgm"), std::string::npos) << r.err;
  expectRejected({"--aggregation", "sgm", "--sgm-p1", "9", "--sgm-p2", "9"}, "sgm-p2 must be in (sgm-p1 = 9, 65535]");
}

// --hole-fill: the PFM equals golden::match with the fill after the check, report.json's config.hole_fill and the
// canonical string's "fill" say so; off, neither does.
TEST_F(GoldenMatchingCli, HoleFillEqualsTheLibraryAndIsNamed) {
  for (const bool fill : {true, false}) {
    fs::remove_all(out_);
    std::vector<std::string> flags = {"--cost", "census", "--lr-check", "1"};
    if (fill) flags.push_back("--hole-fill");
    const ToolRun r = run(with(flags));
    ASSERT_EQ(r.status, 0) << r.err;
    stereo::SadConfig s;
    s.window = 5;
    s.disparities = 16;
    s.cost = stereo::CostFunction::kCensus;
    s.lr_check = 1;
    s.hole_fill = fill;
    const cv::Mat1f want = golden::match(left_img_, right_img_, s).map.toFloat();
    const cv::Mat1f got = stereo::readPfm((out_ / "disparity.pfm").string());
    ASSERT_EQ(got.size(), want.size());
    long long differ = 0, valid = 0;
    for (int y = 0; y < got.rows; ++y)
      for (int x = 0; x < got.cols; ++x) {
        differ += std::isinf(want(y, x)) ? !(std::isinf(got(y, x)) && got(y, x) > 0) : got(y, x) != want(y, x);
        valid += !std::isinf(got(y, x));
      }
    EXPECT_EQ(differ, 0) << fill;
    EXPECT_GT(valid, 0);
    const nlohmann::json j = nlohmann::json::parse(tooltest::readText(out_ / "r.json"));
    EXPECT_EQ(j.at("config").at("hole_fill").get<bool>(), fill);
    const std::string canonical = j.at("config").at("canonical").get<std::string>();
    EXPECT_EQ(canonical.size() > 5 && canonical.compare(canonical.size() - 5, 5, " fill") == 0, fill) << canonical;
  }
  fs::remove_all(out_);
  expectRejected({"--mode", "opencv-bm", "--hole-fill"}, "--hole-fill applies to --mode sad only");
}

TEST_F(GoldenMatchingCli, BadValuesAndMisplacedOptionsExitTwoWithOneLine) {
  expectRejected({"--cost", "ssd"}, "--cost");
  expectRejected({"--cost", "census", "--census-window", "4"}, "census-window must be odd and in [3, 9], got 4");
  expectRejected({"--cost", "census", "--census-window", "11"}, "census-window must be odd and in [3, 9], got 11");
  expectRejected({"--census-window", "5"}, "--census-window has no effect without --cost census");
  expectRejected({"--cost", "sad", "--census-window", "3"}, "--census-window has no effect without --cost census");
  expectRejected({"--lr-check", "-1"}, "lr-check must be >= 0, got -1");
  expectRejected({"--lr-check", "one"}, "--lr-check");
  expectRejected({"--median", "5"}, "median must be 3 (a 3x3 median), got 5");
  expectRejected({"--mode", "opencv-bm", "--cost", "census"}, "--cost applies to --mode sad only");
  expectRejected({"--mode", "opencv-bm", "--lr-check", "1"}, "--lr-check applies to --mode sad only");
  expectRejected({"--mode", "opencv-bm", "--median", "3"}, "--median applies to --mode sad only");
  // 71 columns hold D + w = 65 with SAD, but not D + w + c - 1 = 60 + 5 + 8 with census c 9.
  const ToolRun r = run({"--left", left_, "--right", right_, "--window", "5", "--disparities", "60", "--cost", "census",
                         "--census-window", "9", "--out-dir", out_.string()});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(tooltest::countLines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("narrower than disparities + window + census-window - 1 = 73"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out_ / "disparity.pfm"));
  EXPECT_EQ(run({"--left", left_, "--right", right_, "--window", "5", "--disparities", "60", "--out-dir",
                 out_.string()})
                .status,
            0);
}

}  // namespace
