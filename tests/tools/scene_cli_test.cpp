// --scene on stereo_tb and stereo_golden over generated folders of every layout (Middlebury 2001, 2003, 2005/2006,
// 2014 as make_scene writes it, KITTI 2012 and 2015; no downloaded data), the wrong-input cases each seen to
// warn (stderr and report.json warnings[]), and --require-target / --require-fit turning a miss into exit 1.
// Every image is tiny (at most 450 x 24), every stereo_tb run one frame.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "stereo/pfm.hpp"
#include "../support/scratch_dir.hpp"
#include "../support/tool_run.hpp"

namespace {

namespace fs = std::filesystem;

class SceneCli : public ::testing::Test {
 protected:
  tooltest::ToolRun run(const std::string& tool, const std::vector<std::string>& args) const {
    const fs::path binary = tooltest::toolPath(tool);
    EXPECT_TRUE(fs::exists(binary)) << tool << " not found through STEREO_BIN_DIR";
    return tooltest::runTool(binary, args, dir_);
  }

  // A random-texture pair seen at one disparity d: right(x) = left(x + d). Colour images when asked.
  void writePair(const fs::path& left, const fs::path& right, int width, int height, int d, bool colour = false) {
    cv::theRNG().state = 11;
    cv::Mat1b l(height, width);
    cv::randu(l, 0, 255);
    cv::Mat1b r(height, width, uchar{0});
    l.colRange(d, width).copyTo(r.colRange(0, width - d));
    cv::Mat lo = l, ro = r;
    if (colour) {
      cv::cvtColor(l, lo, cv::COLOR_GRAY2BGR);
      cv::cvtColor(r, ro, cv::COLOR_GRAY2BGR);
    }
    fs::create_directories(left.parent_path());
    fs::create_directories(right.parent_path());
    ASSERT_TRUE(cv::imwrite(left.string(), lo));
    ASSERT_TRUE(cv::imwrite(right.string(), ro));
  }
  // Integer ground truth d * scale (8- or 16-bit), 0 = unknown in the first column.
  template <typename T>
  void writeTruth(const fs::path& file, int width, int height, int d, double scale) {
    fs::create_directories(file.parent_path());
    cv::Mat_<T> gt(height, width, static_cast<T>(d * scale));
    gt.col(0).setTo(0);
    ASSERT_TRUE(cv::imwrite(file.string(), gt));
  }
  fs::path makeScene(int max_disparity) {
    const fs::path scene = dir_ / ("made" + std::to_string(max_disparity));
    EXPECT_EQ(run("make_scene", {"--out-dir", scene.string(), "--width", "64", "--height", "40", "--max-disparity",
                                 std::to_string(max_disparity)})
                  .status,
              0);
    return scene;
  }
  nlohmann::json readJson(const fs::path& file) const { return nlohmann::json::parse(tooltest::readText(file)); }
  static bool hasWarning(const nlohmann::json& report, const std::string& id) {
    for (const nlohmann::json& w : report.at("warnings"))
      if (w.at("id") == id) return true;
    return false;
  }

  const tooltest::ScratchDir dir_{"scene_cli_"};  // the running test's own folder
};

TEST_F(SceneCli, StereoGoldenReadsEveryLayoutWithSceneAlone) {
  struct Case {
    std::string folder, set;
  };
  const int d = 6;
  // 2001 (Tsukuba's names, x16), 2003 quarter (450 wide, x4), 2005/2006 third (420 wide, x3), KITTI 2012 / 2015.
  writePair(dir_ / "tsu" / "scene1.row3.col3.ppm", dir_ / "tsu" / "scene1.row3.col4.ppm", 96, 24, d, true);
  writeTruth<uchar>(dir_ / "tsu" / "truedisp.row3.col3.pgm", 96, 24, d, 16);
  writePair(dir_ / "ted" / "im2.png", dir_ / "ted" / "im6.png", 450, 24, d);
  writeTruth<uchar>(dir_ / "ted" / "disp2.pgm", 450, 24, d, 4);
  ASSERT_TRUE(cv::imwrite((dir_ / "ted" / "nonocc.png").string(), cv::Mat1b(24, 450, uchar{255})));
  writePair(dir_ / "art" / "view1.png", dir_ / "art" / "view5.png", 420, 24, d);
  writeTruth<uchar>(dir_ / "art" / "disp1.png", 420, 24, d, 3);
  writePair(dir_ / "k12" / "image_0" / "000000_10.png", dir_ / "k12" / "image_1" / "000000_10.png", 96, 24, d);
  writeTruth<ushort>(dir_ / "k12" / "disp_occ" / "000000_10.png", 96, 24, d, 256);
  writeTruth<ushort>(dir_ / "k12" / "disp_noc" / "000000_10.png", 96, 24, d, 256);
  writePair(dir_ / "k15" / "image_2" / "000003_10.png", dir_ / "k15" / "image_3" / "000003_10.png", 96, 24, d, true);
  writeTruth<ushort>(dir_ / "k15" / "disp_occ_0" / "000003_10.png", 96, 24, d, 256);
  const fs::path made = makeScene(10);
  for (const Case& c : std::vector<Case>{{"tsu", "2001"},
                                         {"ted", "2003-Q"},
                                         {"art", "2005/2006-third"},
                                         {"k12", "KITTI 2012"},
                                         {"k15", "KITTI 2015"},
                                         {made.filename().string(), "2014"}}) {
    const fs::path json = dir_ / (c.folder + ".json");
    const tooltest::ToolRun r = run("stereo_golden", {"--scene", (dir_ / c.folder).string(), "--window", "5",
                                                      "--out-dir", (dir_ / "out").string(), "--json", json.string()});
    ASSERT_EQ(r.status, 0) << c.folder << ": " << r.err;
    const nlohmann::json j = readJson(json);
    EXPECT_EQ(j["scene"]["set"], c.set) << c.folder;
    EXPECT_EQ(j["disparities"], 16) << c.folder << ": the scene's range, rounded up";
    const nlohmann::json& all = j["golden"]["metrics"]["all"];
    EXPECT_TRUE(all.contains("d1") && all.contains("bad3")) << all.dump();
    if (c.folder != made.filename().string()) {
      // One constant disparity, read at the layout's scale: the golden model finds it wherever it has a value.
      EXPECT_LT(all["bad1"].get<double>(), 0.05) << c.folder << ": " << all.dump();
      EXPECT_TRUE(j["warnings"].empty()) << c.folder << ": " << j["warnings"].dump();
    }
    EXPECT_EQ(j.contains("mask"), c.folder == "ted" || c.folder == "k12" || c.folder == made.filename().string())
        << c.folder << ": the published mask is used";
  }
}

TEST_F(SceneCli, StereoTbRunsMakeSceneAndKittiFoldersWithTheirMasks) {
  const fs::path made = makeScene(10);
  const tooltest::ToolRun r =
      run("stereo_tb", {"--scene", made.string(), "--window", "5", "--frames", "1", "--out-dir", (dir_ / "o").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = readJson(dir_ / "o" / "report.json");
  EXPECT_EQ(j["input"]["scene"]["set"], "2014");
  EXPECT_EQ(j["config"]["disparities"], 16);
  EXPECT_EQ(j["config"]["parallel_units"], 16);
  EXPECT_EQ(j["accuracy"]["mask"]["kind"], "mask0nocc");
  EXPECT_TRUE(j["accuracy"].contains("d1") && j["accuracy"].contains("bad3"));
  EXPECT_TRUE(j["warnings"].empty()) << j["warnings"].dump();

  for (const char* id : {"000000_10", "000001_10"}) {
    const int d = id[5] == '0' ? 4 : 9;
    writePair(dir_ / "kitti" / "image_0" / (std::string(id) + ".png"),
              dir_ / "kitti" / "image_1" / (std::string(id) + ".png"), 80, 24, d);
    writeTruth<ushort>(dir_ / "kitti" / "disp_occ" / (std::string(id) + ".png"), 80, 24, d, 256);
    writeTruth<ushort>(dir_ / "kitti" / "disp_noc" / (std::string(id) + ".png"), 80, 24, d, 256);
  }
  const tooltest::ToolRun k = run("stereo_tb", {"--scene", (dir_ / "kitti").string(), "--frame-id", "000001_10",
                                                "--window", "5", "--frames", "1", "--report", (dir_ / "k.json").string()});
  ASSERT_EQ(k.status, 0) << k.err;
  const nlohmann::json kj = readJson(dir_ / "k.json");
  EXPECT_EQ(kj["input"]["scene"]["frame_id"], "000001_10");
  EXPECT_EQ(kj["input"]["left"], (dir_ / "kitti" / "image_0" / "000001_10.png").string());
  EXPECT_EQ(kj["accuracy"]["mask"]["kind"], "known");
  EXPECT_LT(kj["accuracy"]["mask"]["d1"].get<double>(), 0.05) << kj["accuracy"].dump();
}

// The wrong inputs: left and right swapped, a scale for a PFM, ground truth beyond D, an 8-bit ground
// truth read at the wrong scale (all bad), an option without effect. Each warns on stderr and in warnings[], and
// the run still ends 0.
TEST_F(SceneCli, WrongInputsWarn) {
  const fs::path made = makeScene(20);  // ground truth up to 20 px
  const std::string im0 = (made / "im0.png").string(), im1 = (made / "im1.png").string();
  const std::string pfm = (made / "disp0GT.pfm").string();
  // The same ground truth as 8-bit PNG x 4 (a 2003 quarter-size file), for the wrong-scale case.
  const cv::Mat1f truth = stereo::readPfm(pfm);
  cv::Mat1b png;
  cv::Mat1f finite = truth.clone();
  cv::patchNaNs(finite, 0.0);
  finite.setTo(0.0f, finite > 1e6f);
  finite.convertTo(png, CV_8U, 4.0);
  const std::string gt_png = (dir_ / "disp_x4.png").string();
  ASSERT_TRUE(cv::imwrite(gt_png, png));

  struct Case {
    std::vector<std::string> args;
    std::string id;
  };
  const std::vector<Case> cases = {
      {{"--left", im1, "--right", im0, "--gt", pfm, "--disparities", "32"}, "left_right_swapped"},
      {{"--scene", made.string(), "--gt-scale", "4", "--disparities", "32"}, "gt_scale_for_pfm"},
      {{"--scene", made.string(), "--disparities", "16"}, "gt_beyond_disparities"},
      {{"--left", im0, "--right", im1, "--gt", gt_png, "--gt-scale", "1", "--disparities", "32"}, "mostly_bad"},
      {{"--scene", made.string(), "--frame-id", "000000_10", "--disparities", "32"}, "no_effect"},
      {{"--scene", made.string(), "--vcd-cycles", "100", "--disparities", "32"}, "no_effect"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = c.args;
    args.insert(args.end(), {"--window", "5", "--frames", "1", "--quiet", "--report", (dir_ / "w.json").string()});
    const tooltest::ToolRun r = run("stereo_tb", args);
    ASSERT_EQ(r.status, 0) << c.id << ": " << r.err;
    EXPECT_NE(r.err.find("stereo_tb: warning: "), std::string::npos) << c.id << ": " << r.err;
    EXPECT_TRUE(hasWarning(readJson(dir_ / "w.json"), c.id)) << c.id << ": " << tooltest::readText(dir_ / "w.json");
  }
  // The right inputs draw no warning at all.
  const tooltest::ToolRun ok = run("stereo_tb", {"--scene", made.string(), "--window", "5", "--frames", "1", "--quiet",
                                                 "--report", (dir_ / "ok.json").string()});
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(ok.err.find("warning"), std::string::npos) << ok.err;
  EXPECT_TRUE(readJson(dir_ / "ok.json")["warnings"].empty());
  // stereo_golden: the same swapped pair.
  const tooltest::ToolRun g = run("stereo_golden", {"--left", im1, "--right", im0, "--disparities", "32", "--out-dir",
                                                    (dir_ / "g").string(), "--json", "g.json"});
  ASSERT_EQ(g.status, 0) << g.err;
  EXPECT_TRUE(hasWarning(readJson(dir_ / "g" / "g.json"), "left_right_swapped")) << g.err;
}

TEST_F(SceneCli, RequireTargetAndRequireFitMakeAMissExitOne) {
  const fs::path made = makeScene(10);
  const std::vector<std::string> base = {"--scene", made.string(), "--window", "5", "--frames", "1", "--quiet"};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return run("stereo_tb", args);
  };
  EXPECT_EQ(with({"--target-fps", "1e9"}).status, 0) << "a missed target alone is not a failure";
  const tooltest::ToolRun target = with({"--target-fps", "1e9", "--require-target"});
  EXPECT_EQ(target.status, 1) << target.err;
  EXPECT_NE(target.err.find("--require-target"), std::string::npos) << target.err;
  EXPECT_EQ(with({"--require-target"}).status, 0);  // 64 x 40 at 50 MHz is far above 50 fps
  EXPECT_EQ(with({"--device", "EP2C5"}).status, 0);
  const tooltest::ToolRun fit = with({"--device", "EP2C5", "--require-fit"});
  EXPECT_EQ(fit.status, 1) << fit.err;
  EXPECT_NE(fit.err.find("--require-fit"), std::string::npos) << fit.err;
}

}  // namespace
