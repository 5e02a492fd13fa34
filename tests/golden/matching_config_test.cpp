// The matching stages' parameters (stereo::SadConfig: cost, census_window, lr_check, median): each constraint with a
// one-line message naming the parameter, the census valid region and its frame checks, the derived widths the
// SystemC model sizes its registers from, and the shared command-line options (stereo/matching_options.hpp).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "stereo/config.hpp"
#include "stereo/errors.hpp"
#include "stereo/matching_options.hpp"

namespace {

using stereo::ConfigError;
using stereo::CostFunction;
using stereo::SadConfig;

template <typename F>
std::string reason(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  return "";
}

SadConfig census(int window, int disparities, int c) {
  SadConfig s;
  s.window = window;
  s.disparities = disparities;
  s.cost = CostFunction::kCensus;
  s.census_window = c;
  return s;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(MatchingConfig, DefaultsAreThePlainReferenceDesign) {
  const SadConfig s;
  EXPECT_EQ(s.cost, CostFunction::kSad);
  EXPECT_EQ(s.census_window, 5);
  EXPECT_FALSE(s.lrCheck());
  EXPECT_FALSE(s.medianFilter());
  EXPECT_FALSE(s.extended());
  EXPECT_EQ(s.margin(), 4);
  EXPECT_EQ(s.firstValidColumn(), 63 + 4);
  EXPECT_EQ(s.minWidth(), 73);
  EXPECT_EQ(s.minHeight(), 9);
  EXPECT_EQ(s.maxCost(), 81u * 255u);
  EXPECT_STREQ(s.costName(), "sad");
  EXPECT_EQ(reason([&] { s.validate(); }), "");
}

TEST(MatchingConfig, RejectsEachBadValueWithItsName) {
  for (int c : {1, 2, 4, 10, 11, 0, -3}) {
    const std::string r = reason([&] { census(9, 64, c).validate(); });
    EXPECT_TRUE(contains(r, "census-window must be odd and in [3, 9], got " + std::to_string(c))) << r;
  }
  for (int c : {3, 5, 7, 9}) EXPECT_EQ(reason([&] { census(9, 64, c).validate(); }), "");
  // census_window is not read with SAD, so it is not checked there either.
  SadConfig sad;
  sad.census_window = 4;
  EXPECT_EQ(reason([&] { sad.validate(); }), "");

  SadConfig s;
  s.lr_check = -2;
  EXPECT_TRUE(contains(reason([&] { s.validate(); }), "lr-check must be >= 0, got -2"));
  for (int n : {0, 1, 63, 1000}) {
    s.lr_check = n;
    EXPECT_EQ(reason([&] { s.validate(); }), "");
    EXPECT_TRUE(s.lrCheck());
  }
  s = SadConfig{};
  for (int m : {0, 1, 2, 5, 9}) {
    s.median = m;
    EXPECT_TRUE(contains(reason([&] { s.validate(); }), "median must be 3 (a 3x3 median), got " + std::to_string(m)));
  }
  s.median = 3;
  EXPECT_EQ(reason([&] { s.validate(); }), "");
  EXPECT_TRUE(s.medianFilter());
  s.cost = static_cast<CostFunction>(7);
  EXPECT_TRUE(contains(reason([&] { s.validate(); }), "cost must be sad or census"));
}

TEST(MatchingConfig, CensusShrinksTheValidRegionAndTheFrameChecksFollow) {
  // r = 4, k = 2: rows [6, H - 6), columns [63 + 6, W - 6); smallest frame 64 + 9 + 4 = 77 x 13.
  const SadConfig s = census(9, 64, 5);
  EXPECT_EQ(s.censusRadius(), 2);
  EXPECT_EQ(s.margin(), 6);
  EXPECT_EQ(s.firstValidRow(), 6);
  EXPECT_EQ(s.firstValidColumn(), 69);
  EXPECT_EQ(s.minWidth(), 77);
  EXPECT_EQ(s.minHeight(), 13);
  EXPECT_EQ(reason([&] { s.validateFrame(77, 13); }), "");
  const std::string narrow = reason([&] { s.validateFrame(76, 13); });
  EXPECT_TRUE(contains(narrow, "image width 76 is narrower than disparities + window + census-window - 1 = 77"))
      << narrow;
  const std::string low = reason([&] { s.validateFrame(77, 12); });
  EXPECT_TRUE(contains(low, "image height 12 is smaller than window + census-window - 1 = 13")) << low;
  // The same frame is fine for SAD, whose region is wider.
  SadConfig sad = s;
  sad.cost = CostFunction::kSad;
  EXPECT_EQ(reason([&] { sad.validateFrame(76, 12); }), "");
  // c = 9 shrinks by 4 on every side.
  const SadConfig c9 = census(3, 16, 9);
  EXPECT_EQ(c9.margin(), 5);
  EXPECT_EQ(c9.minWidth(), 16 + 3 + 8);
  EXPECT_EQ(c9.minHeight(), 11);
  EXPECT_THROW(c9.validateFrame(26, 11), ConfigError);
  EXPECT_NO_THROW(c9.validateFrame(27, 11));
  // The bad census window is reported before any frame check.
  EXPECT_TRUE(contains(reason([&] { census(9, 64, 6).validateFrame(10, 10); }), "census-window"));
}

TEST(MatchingConfig, DerivedWidthsForTheHardware) {
  stereo::PipelineConfig p;
  p.sad = census(9, 64, 5);
  p.parallel_units = 16;
  EXPECT_EQ(p.censusBits(), 24);
  EXPECT_EQ(p.maxPixelCost(), 24u);
  EXPECT_EQ(p.pixelCostBits(), 5);       // 24 < 32
  EXPECT_EQ(p.costBits(), 11);           // 81 x 24 = 1,944 < 2^11
  EXPECT_EQ(p.columnCostBits(), 8);      // 9 x 24 = 216 < 2^8
  EXPECT_EQ(p.bufferedPixelBits(), 24);  // the line buffers hold census vectors
  EXPECT_EQ(p.censusLineRows(), 4);
  EXPECT_EQ(p.sad.maxCost(), 1944u);
  // The extremes of w^2 (c^2 - 1): w 3, c 3 -> 9 x 8 = 72; w 31, c 9 -> 961 x 80 = 76,880.
  p.sad = census(3, 64, 3);
  EXPECT_EQ(p.costBits(), 7);
  EXPECT_EQ(p.columnCostBits(), 5);  // 24
  EXPECT_EQ(p.censusBits(), 8);
  p.sad = census(31, 64, 9);
  EXPECT_EQ(p.sad.maxCost(), 76880u);
  EXPECT_EQ(p.costBits(), 17);
  EXPECT_EQ(p.columnCostBits(), 12);  // 31 x 80 = 2,480
  EXPECT_EQ(p.censusBits(), 80);
  EXPECT_EQ(p.pixelCostBits(), 7);
  // SAD's widths are those of the reference design, whatever census_window holds.
  p.sad = SadConfig{};
  p.sad.census_window = 9;
  EXPECT_EQ(p.costBits(), 15);
  EXPECT_EQ(p.columnCostBits(), 12);
  EXPECT_EQ(p.pixelCostBits(), 8);
  EXPECT_EQ(p.bufferedPixelBits(), 8);
  EXPECT_EQ(p.censusBits(), 0);
  EXPECT_EQ(p.censusLineRows(), 0);
  // The OpenCV mode keeps its prefiltered widths.
  p.mode = stereo::Mode::kOpenCvBm;
  p.sad.window = 21;
  EXPECT_EQ(p.costBits(), p.bmConfig().costBits());
  EXPECT_EQ(p.columnCostBits(), p.bmConfig().columnCostBits());
}

TEST(MatchingConfig, TheOpenCvModeRejectsTheNewStages) {
  stereo::PipelineConfig p;
  p.mode = stereo::Mode::kOpenCvBm;
  p.sad.window = 21;
  EXPECT_EQ(reason([&] { p.validate(); }), "");
  p.sad.cost = CostFunction::kCensus;
  EXPECT_EQ(reason([&] { p.validate(); }), "cost census applies to --mode sad only");
  p.sad.cost = CostFunction::kSad;
  p.sad.lr_check = 1;
  EXPECT_TRUE(contains(reason([&] { p.validate(); }), "lr-check applies to --mode sad only"));
  p.sad.lr_check = SadConfig::kOff;
  p.sad.median = 3;
  EXPECT_EQ(reason([&] { p.validate(); }), "median applies to --mode sad only");
  p.sad.median = SadConfig::kOff;
  p.sad.hole_fill = true;
  EXPECT_EQ(reason([&] { p.validate(); }), "hole-fill applies to --mode sad only");
  // And a census pipeline in SAD mode is accepted, with max-width checked against the census minimum width.
  stereo::PipelineConfig q;
  q.sad = census(9, 64, 5);
  q.max_width = 76;
  EXPECT_TRUE(contains(reason([&] { q.validate(); }), "max-width"));
  q.max_width = 77;
  EXPECT_EQ(reason([&] { q.validate(); }), "");
}

// Parses args (without the program name) with the shared options; returns the error text or "".
struct Parsed {
  std::string error;
  SadConfig sad;
};
Parsed parse(std::vector<std::string> args, bool opencv_mode = false) {
  CLI::App app;
  stereo::MatchingOptions o;
  stereo::addMatchingOptions(app, o);
  std::vector<const char*> argv = {"tool"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  Parsed p;
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
    o.checkGiven(opencv_mode);
    o.applyTo(p.sad);
    p.sad.validate();
  } catch (const CLI::Error& e) {
    p.error = std::string("cli: ") + e.what();
  } catch (const std::exception& e) {
    p.error = e.what();
  }
  return p;
}

TEST(MatchingOptions, FillTheConfig) {
  Parsed p = parse({});
  EXPECT_EQ(p.error, "");
  EXPECT_FALSE(p.sad.extended());
  p = parse({"--cost", "census", "--census-window", "7", "--lr-check", "1", "--median", "3"});
  EXPECT_EQ(p.error, "");
  EXPECT_TRUE(p.sad.census());
  EXPECT_EQ(p.sad.census_window, 7);
  EXPECT_EQ(p.sad.lr_check, 1);
  EXPECT_EQ(p.sad.median, 3);
  p = parse({"--cost", "census"});
  EXPECT_EQ(p.sad.census_window, 5);
  p = parse({"--lr-check", "0"});
  EXPECT_EQ(p.error, "");
  EXPECT_TRUE(p.sad.lrCheck());
}

TEST(MatchingOptions, BadValuesGiveOneLineNamingTheOption) {
  EXPECT_TRUE(contains(parse({"--cost", "ssd"}).error, "cli: --cost"));
  EXPECT_TRUE(contains(parse({"--cost", "census", "--census-window", "4"}).error, "census-window must be odd"));
  EXPECT_TRUE(contains(parse({"--cost", "census", "--census-window", "11"}).error, "census-window"));
  EXPECT_TRUE(contains(parse({"--census-window", "x"}).error, "cli: ")) << parse({"--census-window", "x"}).error;
  EXPECT_EQ(parse({"--lr-check", "-1"}).error, "lr-check must be >= 0, got -1");
  EXPECT_EQ(parse({"--median", "5"}).error, "median must be 3 (a 3x3 median), got 5");
  EXPECT_EQ(parse({"--median", "-1"}).error, "median must be 3 (a 3x3 median), got -1");
  // An option that would have no effect is an error.
  EXPECT_EQ(parse({"--census-window", "7"}).error, "--census-window has no effect without --cost census");
  EXPECT_EQ(parse({"--cost", "sad", "--census-window", "5"}).error,
            "--census-window has no effect without --cost census");
  // With --mode opencv-bm none of them applies, not even at its default value.
  EXPECT_EQ(parse({"--cost", "sad"}, true).error, "--cost applies to --mode sad only");
  EXPECT_EQ(parse({"--median", "3"}, true).error, "--median applies to --mode sad only");
  EXPECT_TRUE(contains(parse({"--lr-check", "1"}, true).error, "--disp12-max-diff"));
  EXPECT_EQ(parse({}, true).error, "");
}

}  // namespace

// Semi-global aggregation: the path list's spelling both ways, each constraint's message, the bound that sizes
// every SGM register (L_r <= maxCost + P2) and the options that set them.
TEST(SgmConfig, PathListsParseAndPrintInOneOrder) {
  EXPECT_EQ(stereo::sgmPathsName(stereo::sgm_path::kAll), "L,TL,T,TR");
  EXPECT_EQ(stereo::sgmPathsName(stereo::sgm_path::kTop | stereo::sgm_path::kLeft), "L,T");
  EXPECT_EQ(stereo::parseSgmPaths("tr,L"), stereo::sgm_path::kTopRight | stereo::sgm_path::kLeft);
  EXPECT_EQ(stereo::parseSgmPaths("all"), stereo::sgm_path::kAll);
  EXPECT_EQ(stereo::parseSgmPaths("TL"), stereo::sgm_path::kTopLeft);
  EXPECT_TRUE(contains(reason([] { stereo::parseSgmPaths("L,X"); }), "'X' is not a path"));
  EXPECT_TRUE(contains(reason([] { stereo::parseSgmPaths(""); }), "the list is empty"));
  EXPECT_TRUE(contains(reason([] { stereo::parseSgmPaths("T,t"); }), "T is given twice"));
  EXPECT_TRUE(contains(reason([] { stereo::parseSgmPaths("L,"); }), "'' is not a path"));
}

TEST(SgmConfig, ConstraintsNameTheParameter) {
  SadConfig s = census(3, 16, 5);
  s.aggregation = stereo::Aggregation::kSgm;
  EXPECT_EQ(reason([&] { s.validate(); }), "");
  s.window = 1;  // the pixel's own cost: allowed with SGM only
  EXPECT_EQ(reason([&] { s.validate(); }), "");
  EXPECT_EQ(s.margin(), 2);
  s.aggregation = stereo::Aggregation::kBox;
  EXPECT_TRUE(contains(reason([&] { s.validate(); }), "needs --aggregation sgm"));
  s.aggregation = stereo::Aggregation::kSgm;
  s.sgm_paths = 0;
  EXPECT_TRUE(contains(reason([&] { s.validate(); }), "sgm-paths must be a non-empty subset"));
  s.sgm_paths = 16;
  EXPECT_TRUE(contains(reason([&] { s.validate(); }), "sgm-paths"));
  s.sgm_paths = stereo::sgm_path::kAll;
  s.sgm_p1 = -1;
  EXPECT_EQ(reason([&] { s.validate(); }), "sgm-p1 must be >= 0, got -1");
  s.sgm_p1 = 20;
  s.sgm_p2 = 20;
  EXPECT_EQ(reason([&] { s.validate(); }), "sgm-p2 must be in (sgm-p1 = 20, 65535], got 20");
  s.sgm_p2 = 65536;
  EXPECT_TRUE(contains(reason([&] { s.validate(); }), "sgm-p2 must be in"));
  stereo::PipelineConfig p;
  p.sad.aggregation = stereo::Aggregation::kSgm;
  p.mode = stereo::Mode::kOpenCvBm;
  p.sad.window = 21;
  EXPECT_EQ(reason([&] { p.validate(); }), "aggregation sgm applies to --mode sad only");
}

TEST(SgmConfig, WidthsFollowTheBoundOnLr) {
  stereo::PipelineConfig p;
  p.sad = census(3, 64, 5);  // window cost <= 9 x 24 = 216
  p.parallel_units = 64;
  EXPECT_EQ(p.aggregatedCostBits(), p.costBits());
  EXPECT_EQ(p.sgmPathBits(), 0);
  p.sad.aggregation = stereo::Aggregation::kSgm;
  p.sad.sgm_paths = stereo::sgm_path::kAll;
  p.sad.sgm_p2 = 128;  // L_r <= 344: 9 bits; S over 4 paths <= 1376: 11 bits
  EXPECT_EQ(p.sad.maxPathCost(), 344u);
  EXPECT_EQ(p.sgmPathBits(), 9);
  EXPECT_EQ(p.sad.sgmPathCount(), 4);
  EXPECT_EQ(p.aggregatedCostBits(), 11);
  p.sad.sgm_paths = stereo::sgm_path::kLeft | stereo::sgm_path::kTop;  // S <= 688: 10 bits
  EXPECT_EQ(p.aggregatedCostBits(), 10);
  p.sad.sgm_p2 = 295;  // L_r <= 511: still 9 bits; 296 makes it 10
  EXPECT_EQ(p.sgmPathBits(), 9);
  p.sad.sgm_p2 = 296;
  EXPECT_EQ(p.sgmPathBits(), 10);
  EXPECT_TRUE(p.sad.extended());
  EXPECT_EQ(p.describeMatching(), "sad w3 D64 cost census c5 sgm L,T p1 " + std::to_string(SadConfig::kDefaultSgmP1) +
                                     " p2 296 lr off median off");
}

TEST(SgmConfig, OptionsFillTheConfig) {
  Parsed p = parse({"--aggregation", "sgm", "--sgm-paths", "T,L", "--sgm-p1", "4", "--sgm-p2", "40"});
  EXPECT_EQ(p.error, "");
  EXPECT_TRUE(p.sad.sgm());
  EXPECT_EQ(p.sad.sgm_paths, stereo::sgm_path::kLeft | stereo::sgm_path::kTop);
  EXPECT_EQ(p.sad.sgm_p1, 4);
  EXPECT_EQ(p.sad.sgm_p2, 40);
  p = parse({"--aggregation", "sgm"});
  EXPECT_EQ(p.sad.sgm_paths, SadConfig::kDefaultSgmPaths);
  EXPECT_EQ(p.sad.sgm_p1, SadConfig::kDefaultSgmP1);
  EXPECT_FALSE(parse({}).sad.sgm());
  EXPECT_EQ(parse({"--sgm-p1", "4"}).error, "--sgm-p1 has no effect without --aggregation sgm");
  EXPECT_EQ(parse({"--aggregation", "box", "--sgm-paths", "L"}).error,
            "--sgm-paths has no effect without --aggregation sgm");
  EXPECT_TRUE(contains(parse({"--aggregation", "sgm", "--sgm-paths", "Q"}).error, "'Q' is not a path"));
  EXPECT_TRUE(contains(parse({"--aggregation", "sg"}).error, "cli: --aggregation"));
  EXPECT_TRUE(contains(parse({"--aggregation", "sgm"}, true).error, "--aggregation applies to --mode sad only"));
}

namespace {

TEST(HoleFillConfig, OptionFillsTheConfigAndTheCanonicalStringNamesIt) {
  Parsed p = parse({});
  EXPECT_FALSE(p.sad.holeFill());
  EXPECT_FALSE(p.sad.delayedOutput());
  p = parse({"--hole-fill"});
  EXPECT_EQ(p.error, "");
  EXPECT_TRUE(p.sad.holeFill());
  EXPECT_TRUE(p.sad.extended());
  EXPECT_TRUE(p.sad.delayedOutput());
  EXPECT_EQ(parse({"--hole-fill"}, true).error, "--hole-fill applies to --mode sad only");
  EXPECT_TRUE(contains(parse({"--hole-fill=2"}).error, "cli: ")) << parse({"--hole-fill=2"}).error;
  stereo::PipelineConfig c;
  const std::string off = c.describe();
  EXPECT_EQ(off.find("fill"), std::string::npos) << off;
  c.sad.hole_fill = true;
  EXPECT_EQ(c.describeMatching(), "sad w9 D64 cost sad lr off median off fill");
}

}  // namespace
