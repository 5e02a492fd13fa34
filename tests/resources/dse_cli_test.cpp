// stereo_dse and stereo_tb --device as users run them: the sweep's cycle columns equal stereo_tb's simulated
// cycles, its bad1 equals the simulated model's accuracy on the same scene and its estimate the simulated design's
// (same --max-width default), the frame size comes from the scene, several scenes give the mean bad1, the chosen
// point is the most accurate eligible one (or the cheapest under --max-bad1), the OpenCV mode is a dimension, bad
// input is rejected with exit status 2; stereo_tb's report carries the resource and device keys.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../support/tool_run.hpp"

namespace {

namespace fs = std::filesystem;

using Row = std::map<std::string, std::string>;

std::vector<Row> readCsv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<Row> rows;
  const auto split = [](const std::string& s) {
    std::vector<std::string> cells;
    std::stringstream ss(s);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!s.empty() && s.back() == ',') cells.emplace_back();
    return cells;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    Row row;
    for (std::size_t i = 0; i < header.size(); ++i) row[header[i]] = i < cells.size() ? cells[i] : "";
    rows.push_back(row);
  }
  return rows;
}

class StereoDseCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dse_ = tooltest::toolPath("stereo_dse");
    tb_ = tooltest::toolPath("stereo_tb");
    ASSERT_TRUE(fs::exists(dse_)) << "stereo_dse not found through STEREO_BIN_DIR";
    ASSERT_TRUE(fs::exists(tb_)) << "stereo_tb not found through STEREO_BIN_DIR";
    const char* source = std::getenv("STEREO_SOURCE_DIR");
    ASSERT_NE(source, nullptr);
    scene_ = fs::path(source) / "data" / "scenes" / "default";
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() / ("stereo_dse_cli_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  tooltest::ToolRun dse(const std::vector<std::string>& args) { return tooltest::runTool(dse_, args, dir_); }

  fs::path dse_, tb_, scene_, dir_;
};

TEST_F(StereoDseCli, CycleColumnsEqualTheSimulatedCycles) {
  const fs::path out = dir_ / "out";
  const tooltest::ToolRun r = dse({"--windows", "3,5", "--disparities", "16", "--parallel-units", "4,16", "--width",
                                   "53", "--height", "19", "--clock-mhz", "25", "--sim-points", "4", "--out-dir",
                                   out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<Row> rows = readCsv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (const Row& row : rows) {
    SCOPED_TRACE(row.at("window") + "/" + row.at("parallel_units"));
    ASSERT_FALSE(row.at("simulated_cycles_per_frame").empty());
    EXPECT_EQ(row.at("simulated_cycles_per_frame"), row.at("cycles_per_frame"));
    EXPECT_EQ(row.at("simulated_steady_state_cycles"), row.at("steady_state_cycles"));
    const long long steady = std::stoll(row.at("steady_state_cycles"));
    EXPECT_EQ(steady, 53LL * 19 * 16 / std::stoi(row.at("parallel_units")));
    EXPECT_NEAR(std::stod(row.at("fps")), 25e6 / static_cast<double>(steady), 1e-3);
    EXPECT_TRUE(row.at("bad1").empty());  // no scene given
  }
  const std::string md = tooltest::readText(out / "sweep.md");
  std::size_t agreeing = 0;
  for (std::size_t at = md.find("= formula"); at != std::string::npos; at = md.find("= formula", at + 1)) ++agreeing;
  EXPECT_EQ(agreeing, 4u + 1u);  // four rows and the legend line
  EXPECT_NE(md.find("Cheapest point meeting"), std::string::npos);
  const cv::Mat plot = cv::imread((out / "sweep.png").string());
  EXPECT_FALSE(plot.empty());
}

TEST_F(StereoDseCli, Bad1EqualsTheSimulatedModelsAccuracy) {
  const fs::path out = dir_ / "out";
  const tooltest::ToolRun r = dse({"--windows", "7", "--disparities", "48", "--parallel-units", "48", "--scene",
                                   scene_.string(), "--sim-points", "0", "--out-dir", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<Row> rows = readCsv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("width"), "320");  // the scene's size, not 640 x 480
  EXPECT_EQ(rows[0].at("height"), "240");
  ASSERT_FALSE(rows[0].at("bad1").empty());
  EXPECT_TRUE(rows[0].at("simulated_cycles_per_frame").empty());

  const fs::path report = dir_ / "report.json";
  const tooltest::ToolRun tb = tooltest::runTool(
      tb_, {"--quiet", "--window", "7", "--disparities", "48", "--frames", "1", "--report", report.string()},
      dir_);
  ASSERT_EQ(tb.status, 0) << tb.err;
  const nlohmann::json j = nlohmann::json::parse(tooltest::readText(report));
  EXPECT_NEAR(std::stod(rows[0].at("bad1")), j["accuracy"]["bad1"].get<double>(), 1e-5);
  // The sweep's estimate is the simulated design's.
  EXPECT_EQ(std::stoll(rows[0].at("logic_elements")), j["hardware"]["resources"]["logic_elements"].get<long long>());
  EXPECT_EQ(std::stoi(rows[0].at("m4k_blocks")), j["hardware"]["resources"]["m4k_blocks"].get<int>());
}

// Two small generated scenes (96 x 64, disparities up to 12).
class StereoDseScenes : public StereoDseCli {
 protected:
  void SetUp() override {
    StereoDseCli::SetUp();
    for (int k = 0; k < 2; ++k) {
      scenes_.push_back(dir_ / ("scene" + std::to_string(k)));
      const tooltest::ToolRun made = tooltest::runTool(
          tooltest::toolPath("make_scene"),
          {"--out-dir", scenes_.back().string(), "--width", "96", "--height", "64", "--seed", std::to_string(k + 1),
           "--max-disparity", "12"},
          dir_);
      ASSERT_EQ(made.status, 0) << made.err;
    }
  }
  std::vector<fs::path> scenes_;
};

TEST_F(StereoDseScenes, SeveralScenesGiveTheMeanAndTheMostAccurateEligiblePointIsChosen) {
  // Four points: w 3 and 7 at D 16 with P 4 and 16; at 96 x 64 P 4 gives 2,035 fps, under the 3,000 fps target.
  const auto sweep = [&](const std::vector<std::string>& scenes, const std::string& name,
                         const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{"--window", "3,7", "--disparities", "16", "--parallel-units", "4,16",
                                  "--target-fps", "3000", "--sim-points", "0", "--jobs", "2", "--out-dir",
                                  (dir_ / name).string(), "--scene"};
    args.insert(args.end(), scenes.begin(), scenes.end());
    args.insert(args.end(), extra.begin(), extra.end());
    const tooltest::ToolRun r = dse(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return readCsv(dir_ / name / "sweep.csv");
  };
  const std::vector<Row> a = sweep({scenes_[0].string()}, "a");
  const std::vector<Row> b = sweep({scenes_[1].string()}, "b");
  const std::vector<Row> both = sweep({scenes_[0].string(), scenes_[1].string()}, "both");
  ASSERT_EQ(both.size(), 4u);
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  int chosen = 0;
  double best = 2.0;
  for (std::size_t i = 0; i < both.size(); ++i) {
    const Row& row = both[i];
    SCOPED_TRACE(row.at("window") + "/" + row.at("parallel_units"));
    EXPECT_EQ(row.at("width"), "96");
    EXPECT_EQ(row.at("height"), "64");
    EXPECT_NEAR(std::stod(row.at("bad1")), (std::stod(a[i].at("bad1")) + std::stod(b[i].at("bad1"))) / 2, 2e-5);
    const bool eligible = row.at("meets_target") == "1" && row.at("fits") == "1";
    EXPECT_EQ(row.at("meets_target"), row.at("parallel_units") == "16" ? "1" : "0");
    EXPECT_NEAR(std::stod(row.at("coverage")),
                (std::stod(a[i].at("coverage")) + std::stod(b[i].at("coverage"))) / 2, 2e-5);
    EXPECT_NEAR(std::stod(row.at("bad1_dense")),
                (std::stod(a[i].at("bad1_dense")) + std::stod(b[i].at("bad1_dense"))) / 2, 2e-5);
    if (eligible) {
      best = std::min(best, std::stod(row.at("bad1_dense")));
    } else {
      EXPECT_EQ(row.at("pareto"), "0");
    }
    chosen += row.at("chosen") == "1";
  }
  EXPECT_EQ(chosen, 1);
  for (const Row& row : both)
    if (row.at("chosen") == "1") {
      EXPECT_EQ(std::stod(row.at("bad1_dense")), best);
      EXPECT_EQ(row.at("pareto"), "1");
    }
  // --max-bad1 above every point's bad1: the cheapest eligible point (w 3, P 16) instead.
  const std::vector<Row> bounded = sweep({scenes_[0].string(), scenes_[1].string()}, "bounded", {"--max-bad1", "1"});
  for (const Row& row : bounded)
    EXPECT_EQ(row.at("chosen"), row.at("window") == "3" && row.at("parallel_units") == "16" ? "1" : "0");
  const std::string md = tooltest::readText(dir_ / "bounded" / "sweep.md");
  EXPECT_NE(md.find("Cheapest point meeting 3000.0 fps"), std::string::npos);
  EXPECT_NE(tooltest::readText(dir_ / "both" / "sweep.md").find("Most accurate point (dense bad1) meeting"),
            std::string::npos);
}

// With the left-right check in the sweep, bad1 alone rewards the point that rejects the most pixels: here census
// with --lr-check 0 (the lowest bad1 and the lowest coverage). The default rank counts a pixel without output as
// wrong (dense bad1), so that point is not the pick; --rank bad1 keeps the old rule, and --min-coverage keeps
// such points out of it.
TEST_F(StereoDseScenes, TheLeftRightCheckDoesNotWinByThrowingPixelsAway) {
  const auto sweep = [&](const std::string& name, const std::vector<std::string>& extra) {
    std::vector<std::string> args{"--window", "5", "--disparities", "16", "--cost", "sad,census", "--lr-check",
                                  "-1,0,1", "--target-fps", "3000", "--sim-points", "0", "--jobs", "2", "--out-dir",
                                  (dir_ / name).string(), "--scene", scenes_[0].string(), scenes_[1].string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const tooltest::ToolRun r = dse(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return std::make_pair(readCsv(dir_ / name / "sweep.csv"), r.out);
  };
  const auto [rows, out] = sweep("dense", {});
  ASSERT_EQ(rows.size(), 6u);
  std::size_t least_coverage = 0, least_bad1 = 0, least_dense = 0, chosen = rows.size();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(rows[i].at("matching"));
    const double bad1 = std::stod(rows[i].at("bad1")), coverage = std::stod(rows[i].at("coverage"));
    const double dense = std::stod(rows[i].at("bad1_dense"));
    EXPECT_GT(coverage, 0.0);
    EXPECT_LE(coverage, 1.0);
    // The mean of 1 - coverage x (1 - bad1) over the scenes is at least the bad1 of the pixels with an output
    // times their share, and never below the share without one.
    EXPECT_GE(dense + 1e-9, 1.0 - coverage);
    EXPECT_GE(dense + 1e-9, bad1 * coverage);
    if (coverage < std::stod(rows[least_coverage].at("coverage"))) least_coverage = i;
    if (bad1 < std::stod(rows[least_bad1].at("bad1"))) least_bad1 = i;
    if (dense < std::stod(rows[least_dense].at("bad1_dense"))) least_dense = i;
    if (rows[i].at("chosen") == "1") chosen = i;
  }
  // The trap this guards against: the lowest bad1 is the point that keeps the fewest pixels.
  ASSERT_EQ(least_bad1, least_coverage) << "the scenes no longer show the trap";
  EXPECT_EQ(rows[least_bad1].at("matching"), "cost=census c=5 lr=0");
  ASSERT_LT(chosen, rows.size());
  EXPECT_EQ(chosen, least_dense);
  EXPECT_NE(chosen, least_coverage);
  // The summary line names coverage beside bad1.
  EXPECT_NE(out.find("coverage " ), std::string::npos) << out;
  EXPECT_NE(out.find("dense bad1"), std::string::npos) << out;
  const std::string md = tooltest::readText(dir_ / "dense" / "sweep.md");
  EXPECT_NE(md.find("| bad1 | coverage | dense bad1 |"), std::string::npos);

  // --rank bad1: the old rule, and its pick is the pixel thrower.
  const auto [by_bad1, out_bad1] = sweep("bad1", {"--rank", "bad1"});
  ASSERT_EQ(by_bad1.size(), rows.size());
  EXPECT_EQ(by_bad1[least_coverage].at("chosen"), "1");
  EXPECT_NE(out_bad1.find("Most accurate point (bad1)"), std::string::npos) << out_bad1;

  // A coverage floor above the thrower's: it is marked, neither chosen nor on the front.
  const double floor = std::stod(rows[least_coverage].at("coverage")) + 0.005;
  const auto [floored, out_floor] = sweep("floor", {"--rank", "bad1", "--min-coverage", std::to_string(floor)});
  ASSERT_EQ(floored.size(), rows.size());
  for (const Row& row : floored) {
    SCOPED_TRACE(row.at("matching"));
    const bool below = std::stod(row.at("coverage")) < floor;
    EXPECT_EQ(row.at("below_min_coverage"), below ? "1" : "0");
    if (below) {
      EXPECT_EQ(row.at("chosen"), "0");
      EXPECT_EQ(row.at("pareto"), "0");
    }
  }
  EXPECT_EQ(floored[least_coverage].at("chosen"), "0");
  EXPECT_NE(tooltest::readText(dir_ / "floor" / "sweep.md").find("(below floor)"), std::string::npos);
  EXPECT_NE(out_floor.find("with coverage >= "), std::string::npos) << out_floor;
  // A floor no point reaches: nothing is chosen, and the line says why.
  const auto [none, out_none] = sweep("none", {"--min-coverage", "1"});
  for (const Row& row : none) EXPECT_EQ(row.at("chosen"), "0");
  EXPECT_NE(out_none.find("No point meets"), std::string::npos) << out_none;
}

// --scene without --disparities sweeps the scene's range as stereo_tb does (16 for these scenes, whose truth
// reaches 12 px; not the default 64); a D the truth goes beyond is warned about, naming the scene.
TEST_F(StereoDseScenes, TheScenesDisparityRangeIsSweptAndTruthBeyondADWarns) {
  const tooltest::ToolRun r = dse({"--window", "5", "--target-fps", "3000", "--sim-points", "0", "--scene",
                                   scenes_[0].string(), "--out-dir", (dir_ / "own").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<Row> rows = readCsv(dir_ / "own" / "sweep.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("disparities"), "16");
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;

  const tooltest::ToolRun narrow = dse({"--window", "5", "--disparities", "8,16", "--target-fps", "3000",
                                        "--sim-points", "0", "--scene", scenes_[0].string(), "--out-dir",
                                        (dir_ / "narrow").string()});
  ASSERT_EQ(narrow.status, 0) << narrow.err;
  EXPECT_NE(narrow.err.find("stereo_dse: warning: scene '" + scenes_[0].string() + "'"), std::string::npos)
      << narrow.err;
  EXPECT_NE(narrow.err.find("beyond 8 disparities"), std::string::npos) << narrow.err;
  EXPECT_EQ(narrow.err.find("beyond 16 disparities"), std::string::npos) << narrow.err;
}

TEST_F(StereoDseScenes, TheOpenCvModeIsADimensionCheckedBySimulation) {
  const fs::path out = dir_ / "out";
  const tooltest::ToolRun r = dse({"--mode", "sad,opencv-bm", "--window", "5", "--disparities", "16",
                                   "--uniqueness-ratio", "5,15", "--scene", scenes_[0].string(), "--sim-points", "3",
                                   "--out-dir", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<Row> rows = readCsv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 3u);  // sad; opencv-bm with two uniqueness ratios
  EXPECT_EQ(rows[0].at("mode"), "sad");
  EXPECT_EQ(rows[1].at("mode"), "opencv-bm");
  EXPECT_NE(rows[1].at("matching").find("uniquenessRatio=5"), std::string::npos);
  EXPECT_NE(rows[2].at("matching").find("uniquenessRatio=15"), std::string::npos);
  for (const Row& row : rows) {
    SCOPED_TRACE(row.at("mode") + " " + row.at("matching"));
    ASSERT_FALSE(row.at("simulated_cycles_per_frame").empty());
    EXPECT_EQ(row.at("simulated_cycles_per_frame"), row.at("cycles_per_frame"));
    EXPECT_FALSE(row.at("bad1").empty());
  }
  // A stricter uniqueness test rejects more pixels, and bad1 counts only pixels with an estimate: they differ.
  EXPECT_NE(rows[1].at("bad1"), rows[2].at("bad1"));
}

TEST_F(StereoDseScenes, TheMatchingStagesAreDimensionsCheckedBySimulation) {
  const fs::path out = dir_ / "out";
  const tooltest::ToolRun r = dse({"--window", "5", "--disparities", "16", "--cost", "sad,census", "--lr-check",
                                   "-1,1", "--scene", scenes_[0].string(), "--sim-points", "4", "--out-dir",
                                   out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<Row> rows = readCsv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  const std::vector<std::string> matching{"", "lr=1", "cost=census c=5", "cost=census c=5 lr=1"};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(matching[i]);
    EXPECT_EQ(rows[i].at("matching"), matching[i]);
    // stereo_tb ran each with the same stages (and passed its own verification): the cycles agree.
    ASSERT_FALSE(rows[i].at("simulated_cycles_per_frame").empty());
    EXPECT_EQ(rows[i].at("simulated_cycles_per_frame"), rows[i].at("cycles_per_frame"));
    EXPECT_EQ(rows[i].at("simulated_steady_state_cycles"), rows[i].at("steady_state_cycles"));
  }
  // Each stage is its own design: census costs logic and memory, the check costs logic.
  EXPECT_GT(std::stoll(rows[2].at("logic_elements")), std::stoll(rows[0].at("logic_elements")));
  EXPECT_GT(std::stoll(rows[1].at("logic_elements")), std::stoll(rows[0].at("logic_elements")));
  EXPECT_NE(rows[0].at("bad1"), rows[2].at("bad1"));
  // A stage list with no point to apply it to is refused.
  const tooltest::ToolRun bad = dse({"--census-window", "7", "--out-dir", (dir_ / "bad").string()});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--census-window"), std::string::npos);
}

TEST_F(StereoDseScenes, TheHoleFillIsADimensionCheckedBySimulation) {
  const fs::path out = dir_ / "out";
  const tooltest::ToolRun r = dse({"--window", "5", "--disparities", "16", "--lr-check", "1", "--hole-fill", "0,1",
                                   "--scene", scenes_[0].string(), "--sim-points", "2", "--out-dir", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<Row> rows = readCsv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("matching"), "lr=1");
  EXPECT_EQ(rows[1].at("matching"), "lr=1 fill");
  for (const Row& row : rows) {
    ASSERT_FALSE(row.at("simulated_cycles_per_frame").empty());
    EXPECT_EQ(row.at("simulated_cycles_per_frame"), row.at("cycles_per_frame"));
  }
  // The fill costs logic and a row of memory, and gives back the pixels the check rejected.
  EXPECT_GT(std::stoll(rows[1].at("logic_elements")), std::stoll(rows[0].at("logic_elements")));
  EXPECT_GT(std::stod(rows[1].at("coverage")), std::stod(rows[0].at("coverage")));
}

TEST_F(StereoDseCli, StereoTbReportsResourcesAndTheDeviceFit) {
  const fs::path report = dir_ / "report.json";
  for (const std::string device : {"EP2C70", "ep2c5"}) {
    const tooltest::ToolRun tb = tooltest::runTool(
        tb_, {"--quiet", "--window", "9", "--disparities", "64", "--frames", "1", "--max-width", "320", "--device",
              device, "--report", report.string()},
        dir_);
    ASSERT_EQ(tb.status, 0) << tb.err;
    const nlohmann::json hw = nlohmann::json::parse(tooltest::readText(report))["hardware"];
    const nlohmann::json& res = hw["resources"];
    for (const char* key : {"logic_elements", "registers", "m4k_blocks", "memory_bits", "multipliers"})
      EXPECT_TRUE(res.contains(key)) << key;
    const long long les = res["logic_elements"].get<long long>();
    EXPECT_GT(les, 4608);  // 64 SAD units: far beyond the EP2C5
    EXPECT_EQ(res["memory_bits"].get<long long>(), hw["line_buffer_bits"].get<long long>());
    const nlohmann::json& dev = hw["device"];
    const bool big = device == "EP2C70";
    EXPECT_EQ(dev["name"].get<std::string>(), big ? "EP2C70" : "EP2C5");
    EXPECT_NEAR(dev["le_utilisation"].get<double>(), static_cast<double>(les) / (big ? 68416.0 : 4608.0), 1e-12);
    EXPECT_NEAR(dev["m4k_utilisation"].get<double>(), res["m4k_blocks"].get<double>() / (big ? 250.0 : 26.0), 1e-12);
    EXPECT_EQ(dev["fits"].get<bool>(), big);
  }
  const tooltest::ToolRun bad = tooltest::runTool(tb_, {"--device", "EP4CE22", "--report", report.string()}, dir_);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("EP4CE22"), std::string::npos);
}

// A sweep spread over machines: --shard K/N for K = 1..3 writes disjoint slices that cover every point once;
// --merge of the three folders writes sweep.csv and sweep.png byte for byte as one run does, and sweep.md too
// but for its Command line (the merge names its own command and the shards'). Shards of another sweep, of other
// scenes, a missing or doubled shard, sweep options beside --merge and a malformed K/N are refused with one line.
TEST_F(StereoDseScenes, ThreeShardsMergedEqualOneRun) {
  const std::vector<std::string> sweep{"--window", "5,7", "--parallel-units", "8,16", "--cost", "sad,census",
                                       "--lr-check", "-1,1", "--target-fps", "3000", "--sim-points", "3", "--jobs",
                                       "2", "--scene", scenes_[0].string(), scenes_[1].string(), "--out-dir"};
  const auto with = [&](std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  const tooltest::ToolRun whole = dse(with(sweep, {(dir_ / "whole").string()}));
  ASSERT_EQ(whole.status, 0) << whole.err;
  std::vector<std::string> merge{"--merge"};
  std::set<std::size_t> covered;
  std::size_t rows_seen = 0;
  for (int k = 1; k <= 3; ++k) {
    const fs::path out = dir_ / ("shard" + std::to_string(k));
    const tooltest::ToolRun r = dse(with(sweep, {out.string(), "--shard", std::to_string(k) + "/3"}));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_FALSE(fs::exists(out / "sweep.csv"));  // a shard writes its rows only
    const nlohmann::json j = nlohmann::json::parse(std::ifstream(out / ("shard_" + std::to_string(k) + "_of_3.json")));
    EXPECT_EQ(j.at("points").get<std::size_t>(), 16u);
    EXPECT_EQ(j.at("shard").at("index").get<int>(), k);
    EXPECT_EQ(j.at("sweep").at("windows"), nlohmann::json({5, 7}));
    EXPECT_EQ(j.at("scenes").size(), 2u);
    for (const nlohmann::json& row : j.at("rows")) {
      covered.insert(row.at("index").get<std::size_t>());
      ++rows_seen;
      EXPECT_FALSE(row.at("bad1").is_null());
    }
    merge.push_back(out.string());
  }
  EXPECT_EQ(rows_seen, 16u);  // disjoint ...
  EXPECT_EQ(covered.size(), 16u);  // ... and every point
  merge.insert(merge.end(), {"--out-dir", (dir_ / "merged").string()});
  const tooltest::ToolRun merged = dse(merge);
  ASSERT_EQ(merged.status, 0) << merged.err;
  const auto bytes = [](const fs::path& f) { return tooltest::readText(f); };
  EXPECT_EQ(bytes(dir_ / "merged" / "sweep.csv"), bytes(dir_ / "whole" / "sweep.csv"));
  EXPECT_EQ(bytes(dir_ / "merged" / "sweep.png"), bytes(dir_ / "whole" / "sweep.png"));
  const auto withoutCommand = [](const std::string& md) {
    std::istringstream in(md);
    std::string line, kept;
    while (std::getline(in, line))
      if (line.rfind("Command: ", 0) != 0) kept += line + "\n";
    return kept;
  };
  const std::string merged_md = bytes(dir_ / "merged" / "sweep.md");
  EXPECT_EQ(withoutCommand(merged_md), withoutCommand(bytes(dir_ / "whole" / "sweep.md")));
  EXPECT_NE(merged_md.find("joining the shards of `stereo_dse --window 5,7"), std::string::npos);
  // The simulated points came through the shards.
  std::size_t simulated = 0;
  for (const Row& row : readCsv(dir_ / "merged" / "sweep.csv")) simulated += !row.at("simulated_cycles_per_frame").empty();
  EXPECT_EQ(simulated, 3u);
  // The same summary as the single run.
  EXPECT_EQ(merged.out.substr(merged.out.find('\n')), whole.out.substr(whole.out.find('\n')));

  // Refusals, each one line with exit status 2 and nothing written.
  const fs::path other = dir_ / "other", swapped = dir_ / "swapped", bad = dir_ / "bad";
  ASSERT_EQ(dse(with({"--window", "5,9", "--parallel-units", "8,16", "--cost", "sad,census", "--lr-check", "-1,1",
                      "--target-fps", "3000", "--sim-points", "3", "--scene", scenes_[0].string(),
                      scenes_[1].string(), "--out-dir"},
                     {other.string(), "--shard", "2/3"}))
                .status,
            0);
  ASSERT_EQ(dse(with({"--window", "5,7", "--parallel-units", "8,16", "--cost", "sad,census", "--lr-check", "-1,1",
                      "--target-fps", "3000", "--sim-points", "3", "--scene", scenes_[1].string(),
                      scenes_[1].string(), "--out-dir"},
                     {swapped.string(), "--shard", "2/3"}))
                .status,
            0);
  const std::string s1 = (dir_ / "shard1").string(), s2 = (dir_ / "shard2").string(), s3 = (dir_ / "shard3").string();
  const fs::path garbage = dir_ / "garbage";
  fs::create_directories(garbage);
  std::ofstream(garbage / "shard_2_of_3.json") << "{\"rows\": [";
  const std::vector<std::pair<std::vector<std::string>, std::string>> refusals{
      {{"--merge", s1, other.string(), s3}, "its windows differ"},
      {{"--merge", s1, swapped.string(), s3}, "its scenes or their files differ"},
      {{"--merge", s1, s3}, "2/3 missing"},
      {{"--merge", s1, garbage.string(), s3}, "not a stereo_dse shard"},
      {{"--merge", s1, s2, s2, s3}, "given twice"},
      {{"--merge", s1, s2, s3, "--window", "5"}, "--window has no effect with --merge"},
      {{"--merge", scenes_[0].string()}, "no shard_K_of_N.json"},
      {with(sweep, {bad.string(), "--shard", "4/3"}), "--shard '4/3'"},
      {with(sweep, {bad.string(), "--shard", "0/3"}), "--shard '0/3'"},
      {with(sweep, {bad.string(), "--shard", "3"}), "--shard '3'"},
  };
  for (auto [args, message] : refusals) {
    if (args.front() == "--merge" && std::find(args.begin(), args.end(), "--out-dir") == args.end())
      args.insert(args.end(), {"--out-dir", bad.string()});
    SCOPED_TRACE(message);
    const tooltest::ToolRun r = dse(args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(tooltest::countLines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(bad / "sweep.csv"));
    EXPECT_FALSE(fs::exists(bad / "shard_4_of_3.json"));
  }
}

TEST_F(StereoDseCli, RejectsBadInputWithOneLine) {
  const fs::path out = dir_ / "out";
  const std::vector<std::vector<std::string>> cases{
      {"--device", "XC7A35T", "--out-dir", out.string()},
      {"--windows", "4", "--out-dir", out.string()},
      {"--parallel-units", "48", "--out-dir", out.string()},
      {"--scene", (dir_ / "missing").string(), "--sim-points", "0", "--out-dir", out.string()},
      {"--sim-points", "1", "--stereo-tb", (dir_ / "no_such_tb").string(), "--out-dir", out.string()},
      {"--max-bad1", "0.1", "--out-dir", out.string()},  // needs --scene
      {"--min-coverage", "0.5", "--out-dir", out.string()},  // needs --scene
      {"--rank", "coverage", "--out-dir", out.string()},
      {"--windows", "9"},
      {"--sgm-p1", "4", "--out-dir", out.string()},  // needs sgm in --aggregation
      {"--aggregation", "sgm", "--sgm-paths", "L+X", "--out-dir", out.string()},
      {"--aggregation", "sgm", "--sgm-paths", "L+L", "--out-dir", out.string()},
      {"--aggregation", "median", "--out-dir", out.string()},
      {"--hole-fill", "2", "--out-dir", out.string()},
  };
  for (const std::vector<std::string>& args : cases) {
    const tooltest::ToolRun r = dse(args);
    SCOPED_TRACE(args.front() + " " + args[1]);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(tooltest::countLines(r.err), 1) << r.err;
    EXPECT_FALSE(fs::exists(out / "sweep.csv"));
  }
}

}  // namespace

namespace {
// More shards than points: the empty shard still writes its file (so --merge finds them all) and says why it is
// empty, rather than passing in silence.
TEST_F(StereoDseCli, AnEmptyShardWarns) {
  const fs::path out = dir_ / "shards";
  const tooltest::ToolRun r = dse({"--window", "9", "--disparities", "16", "--sim-points", "0", "--shard", "1/3",
                                   "--out-dir", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: shard 1/3 holds no point"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out / "shard_1_of_3.json"));
  const tooltest::ToolRun full = dse({"--window", "9", "--disparities", "16", "--sim-points", "0", "--shard", "3/3",
                                      "--out-dir", out.string()});
  ASSERT_EQ(full.status, 0) << full.err;
  EXPECT_EQ(full.err.find("holds no point"), std::string::npos) << full.err;
}
}  // namespace
