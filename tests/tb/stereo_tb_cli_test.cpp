// stereo_tb as users run it: the default scene with every output and report key, its PFM equal to
// stereo_golden's, the timing keys equal to the formulas, and every bad input rejected with exit status 2, one line
// on stderr and no output left behind.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "stereo/pfm.hpp"
#include "../support/tool_run.hpp"

namespace {

namespace fs = std::filesystem;

class StereoTbCli : public ::testing::Test {
 protected:
  void SetUp() override {
    binary_ = tooltest::toolPath("stereo_tb");
    ASSERT_TRUE(fs::exists(binary_)) << "stereo_tb not found through STEREO_BIN_DIR";
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() / ("stereo_tb_cli_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    out_ = dir_ / "out";
    // A small pair: 97 x 41 random texture, right = left moved by 4 pixels.
    cv::Mat1b left(41, 97);
    cv::randu(left, 0, 255);
    cv::Mat1b right(41, 97, std::uint8_t{0});
    left.colRange(4, 97).copyTo(right.colRange(0, 93));
    left_ = (dir_ / "l.png").string();
    right_ = (dir_ / "r.png").string();
    ASSERT_TRUE(cv::imwrite(left_, left));
    ASSERT_TRUE(cv::imwrite(right_, right));
    small_ = (dir_ / "small.png").string();
    ASSERT_TRUE(cv::imwrite(small_, left.colRange(0, 90)));
    gt_ = (dir_ / "gt.pfm").string();
    stereo::writePfm(gt_, cv::Mat1f(41, 97, 4.0f));
    bad_gt_ = (dir_ / "bad_gt.pfm").string();
    stereo::writePfm(bad_gt_, cv::Mat1f(40, 97, 4.0f));
  }
  void TearDown() override { fs::remove_all(dir_); }

  tooltest::ToolRun run(const std::vector<std::string>& args) const { return tooltest::runTool(binary_, args, dir_); }

  std::vector<std::string> pair() const {
    return {"--left", left_, "--right", right_, "--window", "5", "--disparities", "16", "--out-dir", out_.string()};
  }

  void expectRejected(std::vector<std::string> args, const std::string& why) const {
    const tooltest::ToolRun r = run(args);
    EXPECT_EQ(r.status, 2) << why << "\nstderr: " << r.err;
    EXPECT_EQ(tooltest::countLines(r.err), 1) << why << "\nstderr: " << r.err;
    EXPECT_EQ(r.err.rfind("stereo_tb: ", 0), 0u) << why << "\nstderr: " << r.err;
    if (fs::is_directory(out_)) {
      EXPECT_TRUE(fs::is_empty(out_)) << why << ": output left behind";
    }
  }

  fs::path binary_, dir_, out_;
  std::string left_, right_, small_, gt_, bad_gt_;
};

TEST_F(StereoTbCli, DefaultSceneWritesEveryOutputAndReportKey) {
  const tooltest::ToolRun r = run({"--out-dir", out_.string()});
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("PASS"), std::string::npos);
  for (const char* f : {"disparity.pfm", "disparity.png", "report.json"}) EXPECT_TRUE(fs::exists(out_ / f)) << f;
  const nlohmann::json j = nlohmann::json::parse(tooltest::readText(out_ / "report.json"));
  for (const char* k : {"left", "right", "width", "height"}) EXPECT_TRUE(j["input"].contains(k)) << k;
  for (const char* k : {"window", "disparities", "parallel_units", "clock_mhz", "target_fps", "frames"})
    EXPECT_TRUE(j["config"].contains(k)) << k;
  for (const char* k : {"cycles_per_frame", "latency_cycles", "steady_state_cycles_per_frame", "fps", "meets_target",
                        "line_buffer_bits", "m4k_blocks"})
    EXPECT_TRUE(j["hardware"].contains(k)) << k;
  for (const char* k : {"compared_pixels", "golden_mismatches", "validity_mismatches"})
    EXPECT_TRUE(j["verification"].contains(k)) << k;
  for (const char* k : {"bad1", "bad2", "avg_err", "rms", "coverage"}) {
    ASSERT_TRUE(j["accuracy"].contains(k)) << k;
    EXPECT_GE(j["accuracy"][k].get<double>(), 0.0);
    if (std::string(k) != "avg_err" && std::string(k) != "rms") {
      EXPECT_LE(j["accuracy"][k].get<double>(), 1.0);
    }
  }
  for (const char* k : {"simulated_cycles", "wall_seconds", "cycles_per_second"})
    EXPECT_TRUE(j["simulation"].contains(k)) << k;
  const auto& hw = j["hardware"];
  EXPECT_EQ(j["verification"]["golden_mismatches"], 0);
  EXPECT_EQ(j["verification"]["validity_mismatches"], 0);
  EXPECT_EQ(j["verification"]["compared_pixels"], 2 * 320 * 240);  // two frames by default
  EXPECT_EQ(hw["cycles_per_frame"], hw["cycles_per_frame_formula"]);
  EXPECT_EQ(hw["latency_cycles"], hw["latency_formula"]);
  EXPECT_EQ(hw["steady_state_cycles_per_frame"], 320 * 240);
  EXPECT_NEAR(hw["fps"].get<double>(), 50e6 / (320 * 240), 1e-6);
  EXPECT_TRUE(hw["meets_target"].get<bool>());
  EXPECT_GT(hw["m4k_blocks"].get<int>(), 0);
}

TEST_F(StereoTbCli, PfmEqualsStereoGoldensAtEveryPixel) {
  ASSERT_EQ(run(pair()).status, 0);
  const fs::path golden_out = dir_ / "golden";
  const tooltest::ToolRun g = tooltest::runTool(
      tooltest::toolPath("stereo_golden"),
      {"--left", left_, "--right", right_, "--window", "5", "--disparities", "16", "--out-dir", golden_out.string()},
      dir_);
  ASSERT_EQ(g.status, 0) << g.err;
  const cv::Mat1f model = stereo::readPfm((out_ / "disparity.pfm").string());
  const cv::Mat1f golden = stereo::readPfm((golden_out / "disparity.pfm").string());
  ASSERT_EQ(model.size(), golden.size());
  long long valid = 0;
  for (int y = 0; y < model.rows; ++y)
    for (int x = 0; x < model.cols; ++x) {
      ASSERT_EQ(std::isinf(model(y, x)), std::isinf(golden(y, x))) << x << "," << y;
      if (!std::isinf(model(y, x))) {
        ASSERT_EQ(model(y, x), golden(y, x)) << x << "," << y;
        ++valid;
      }
    }
  EXPECT_EQ(valid, (95 - (15 + 2)) * (41 - 4));  // columns [15 + 2, 97 - 2), rows [2, 41 - 2)
}

// Every tool names the whole configuration in one canonical form: stereo_tb's first line, report.json's
// config.canonical and report.html hold the same string; stereo_golden's first line its matching part.
TEST_F(StereoTbCli, TheSummaryReportAndGoldenNameTheWholeConfiguration) {
  std::vector<std::string> args = pair();
  args.insert(args.end(), {"--cost", "census", "--census-window", "3", "--lr-check", "1", "--median", "3",
                           "--parallel-units", "4", "--max-width", "128", "--frames", "1"});
  const tooltest::ToolRun r = run(args);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string canonical = "sad w5 D16 cost census c3 lr 1 median 3 P4 mw128";
  EXPECT_NE(r.out.substr(0, r.out.find('\n')).find(", " + canonical + ", 1 frame(s)"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(tooltest::readText(out_ / "report.json"));
  EXPECT_EQ(j["config"]["canonical"], canonical);
  EXPECT_NE(tooltest::readText(out_ / "report.html").find(canonical), std::string::npos);
  const tooltest::ToolRun g = tooltest::runTool(
      tooltest::toolPath("stereo_golden"),
      {"--left", left_, "--right", right_, "--window", "5", "--disparities", "16", "--cost", "census",
       "--census-window", "3", "--lr-check", "1", "--median", "3", "--out-dir", (dir_ / "golden").string()},
      dir_);
  ASSERT_EQ(g.status, 0) << g.err;
  EXPECT_EQ(g.out.substr(0, g.out.find('\n')), "stereo_golden: 97x41, sad w5 D16 cost census c3 lr 1 median 3");
}

TEST_F(StereoTbCli, ReportFollowsTimeMultiplexingAndGroundTruth) {
  std::vector<std::string> args = pair();
  for (const char* a : {"--parallel-units", "4", "--frames", "3", "--gt", "", "--clock-mhz", "100",
                        "--target-fps", "20000"})
    args.emplace_back(a);
  args[args.size() - 5] = gt_;
  const tooltest::ToolRun r = run(args);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(tooltest::readText(out_ / "report.json"));
  EXPECT_EQ(j["hardware"]["steady_state_cycles_per_frame"], 4 * 97 * 41);
  EXPECT_EQ(j["hardware"]["steady_state_method"], "back_to_back");
  EXPECT_NEAR(j["hardware"]["fps"].get<double>(), 100e6 / (4 * 97 * 41), 1e-6);
  EXPECT_FALSE(j["hardware"]["meets_target"].get<bool>());  // 6,287 fps < 20,000
  EXPECT_EQ(j["verification"]["compared_pixels"], 3 * 97 * 41);
  EXPECT_EQ(j["accuracy"]["bad1"], 0.0);  // the shift is exact inside the valid region
  EXPECT_GT(j["accuracy"]["coverage"].get<double>(), 0.5);
}

// --mode opencv-bm --disp12-max-diff runs the hardware's check: it passes, and every pixel that differs from
// cv::StereoBM is a border-vote pixel; on OpenCV's 32-bit path (cap 40) the run warns that OpenCV's check is corrupt.
TEST_F(StereoTbCli, OpenCvLeftRightCheckCountsTheBorderVotes) {
  for (const char* cap : {"31", "40"}) {
    std::vector<std::string> args = pair();
    for (const char* a : {"--mode", "opencv-bm", "--disp12-max-diff", "0", "--texture-threshold", "0"})
      args.emplace_back(a);
    args.insert(args.end(), {"--prefilter-cap", cap});
    const tooltest::ToolRun r = run(args);
    ASSERT_EQ(r.status, 0) << cap << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(tooltest::readText(out_ / "report.json"));
    const nlohmann::json& v = j["verification"];
    EXPECT_TRUE(v["passed"].get<bool>()) << cap;
    EXPECT_EQ(v["golden_mismatches"], 0) << cap;
    EXPECT_EQ(v["opencv_unexplained"], 0) << cap;
    ASSERT_TRUE(v.contains("opencv_border_vote_pixels")) << cap;
    bool warned = false;
    for (const nlohmann::json& w : j["warnings"]) warned = warned || w["id"] == "opencv_bug";
    EXPECT_EQ(warned, std::string(cap) == "40") << cap;
    if (std::string(cap) == "31") {
      EXPECT_EQ(v["opencv_mismatches"], v["opencv_border_vote_pixels"]);
    }
  }
}

TEST_F(StereoTbCli, BadInputIsRejectedWithOneLineAndNoOutput) {
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = pair();
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  expectRejected({"--left", left_, "--out-dir", out_.string()}, "missing --right");
  expectRejected({"--left", (dir_ / "nope.png").string(), "--right", right_, "--out-dir", out_.string()},
                 "missing file");
  const std::string corrupt = (dir_ / "corrupt.png").string();
  { std::ofstream(corrupt) << "not a png"; }
  expectRejected({"--left", corrupt, "--right", right_, "--out-dir", out_.string()}, "corrupt image");
  expectRejected({"--left", left_, "--right", small_, "--out-dir", out_.string()}, "sizes differ");
  expectRejected(with({"--window", "8"}), "even window");
  expectRejected(with({"--window", "33"}), "window too large");
  expectRejected(with({"--window", "nine"}), "non-numeric window");
  expectRejected(with({"--disparities", "90"}), "image narrower than D + w");
  expectRejected(with({"--disparities", "0"}), "no disparities");
  expectRejected(with({"--parallel-units", "5"}), "P does not divide D");
  expectRejected(with({"--parallel-units", "-4"}), "negative P");
  expectRejected(with({"--max-width", "80"}), "wider than the line buffers");
  expectRejected(with({"--frames", "0"}), "no frames");
  expectRejected(with({"--gt", bad_gt_}), "ground truth of the wrong size");
  expectRejected(with({"--gt", (dir_ / "l.png").string()}), "PNG ground truth without a scale");
  expectRejected(with({"--bogus"}), "unknown flag");
  const fs::path blocker = dir_ / "file";
  { std::ofstream(blocker) << "x"; }
  expectRejected({"--left", left_, "--right", right_, "--out-dir", (blocker / "sub").string()},
                 "unwritable output folder");
}

// A sequence of three pairs, each shifted by a different amount (3, 4, 5 pixels), with its ground truth, as a
// printf pattern and as folders: streamed as one run, verified and scored frame by frame, --frames as a limit.
TEST_F(StereoTbCli, SequenceByPatternAndByFolderWithPerFrameTable) {
  const fs::path lefts = dir_ / "lefts", rights = dir_ / "rights", truths = dir_ / "truths";
  for (const fs::path& d : {lefts, rights, truths}) fs::create_directories(d);
  for (int i = 0; i < 3; ++i) {
    cv::Mat1b left(41, 97);
    cv::randu(left, 0, 255);
    const int shift = 3 + i;
    cv::Mat1b right(41, 97, std::uint8_t{0});
    left.colRange(shift, 97).copyTo(right.colRange(0, 97 - shift));
    char name[32];
    std::snprintf(name, sizeof name, "f_%02d", i);
    ASSERT_TRUE(cv::imwrite((lefts / (std::string(name) + ".png")).string(), left));
    ASSERT_TRUE(cv::imwrite((rights / (std::string(name) + ".png")).string(), right));
    stereo::writePfm((truths / (std::string(name) + ".pfm")).string(), cv::Mat1f(41, 97, static_cast<float>(shift)));
  }
  std::vector<std::string> args{"--left",  (lefts / "f_%02d.png").string(), "--right", (rights / "f_%02d.png").string(),
                                "--gt",    (truths / "f_%02d.pfm").string(), "--window", "5", "--disparities", "16",
                                "--out-dir", out_.string()};
  const tooltest::ToolRun r = run(args);
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  nlohmann::json j = nlohmann::json::parse(tooltest::readText(out_ / "report.json"));
  EXPECT_EQ(j["config"]["frames"], 3);
  EXPECT_EQ(j["verification"]["compared_pixels"], 3 * 97 * 41);
  EXPECT_EQ(j["hardware"]["steady_state_method"], "back_to_back");
  ASSERT_EQ(j["frames"].size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const nlohmann::json& f = j["frames"][static_cast<std::size_t>(i)];
    EXPECT_EQ(f["frame"], i);
    EXPECT_TRUE(f["passed"].get<bool>()) << i;
    EXPECT_EQ(f["compared_pixels"], 97 * 41);
    EXPECT_EQ(f["golden_mismatches"], 0);
    // Each frame has its own shift: scored against another frame's ground truth it would be off by a pixel.
    EXPECT_EQ(f["accuracy"]["bad1"], 0.0) << "frame " << i << ": its own ground truth";
    EXPECT_NE(f["left"].get<std::string>().find("f_0" + std::to_string(i)), std::string::npos);
  }
  // Streamed in order, back to back.
  EXPECT_GT(j["frames"][1]["last_output_cycle"].get<long long>(), j["frames"][0]["last_output_cycle"].get<long long>());

  // The same frames as two folders, at most two of them.
  args[1] = lefts.string();
  args[3] = rights.string();
  args[5] = truths.string();
  args.insert(args.end(), {"--frames", "2"});
  fs::remove_all(out_);
  const tooltest::ToolRun folders = run(args);
  ASSERT_EQ(folders.status, 0) << folders.err;
  j = nlohmann::json::parse(tooltest::readText(out_ / "report.json"));
  ASSERT_EQ(j["frames"].size(), 2u);
  EXPECT_EQ(j["verification"]["compared_pixels"], 2 * 97 * 41);
  EXPECT_EQ(j["frames"][1]["accuracy"]["bad1"], 0.0);

  fs::remove_all(out_);
  expectRejected({"--left", (lefts / "f_%02d.png").string(), "--right", right_, "--out-dir", out_.string()},
                 "a sequence on one side only");
  expectRejected({"--left", (lefts / "g_%02d.png").string(), "--right", (rights / "g_%02d.png").string(), "--out-dir",
                  out_.string()},
                 "a pattern that matches no file");
  fs::remove((rights / "f_02.png"));
  expectRejected({"--left", lefts.string(), "--right", rights.string(), "--out-dir", out_.string()},
                 "folders of different lengths");
}

}  // namespace
