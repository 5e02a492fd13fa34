// The design-space sweep without simulation: elaboration of every valid point, invalid points skipped with a
// reason, the formulas' columns, the Pareto front and the chosen point among the points that meet the target and
// fit, the OpenCV mode as a dimension, the sampled points.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "sweep.hpp"
#include "sweep_report.hpp"
#include "timing.hpp"

namespace {

dse::Grid smallGrid() {
  dse::Grid g;
  g.windows = {5, 9};
  g.disparities = {32, 64};
  g.parallel_units = {16, 32};
  g.width = 640;
  g.height = 480;
  g.rank = dse::Rank::kBad1;  // the tests below set bad1 alone; the dense rank has its own test
  return g;
}

TEST(Sweep, ElaboratesEveryPointWithItsFormulasAndEstimate) {
  const dse::Grid g = smallGrid();
  const dse::Sweep sweep(g, rtl::Cyclone2::find("EP2C70"));
  ASSERT_EQ(sweep.points().size(), 8u);
  EXPECT_TRUE(sweep.skipped().empty());
  // Worked by hand for 640 x 480: (D / P) W H + (r W + r) + L - 1, with L = 2 + 2 + 3 + (log2 P + 1) + 1
  // (13 at P = 16, 14 at P = 32) and r W + r = 1,282 (w = 5) or 2,564 (w = 9).
  const std::map<std::string, long long> hand_cycles{
      {"w5_d32_p16", 614400 + 1282 + 12}, {"w5_d32_p32", 307200 + 1282 + 13}, {"w5_d64_p16", 1228800 + 1282 + 12},
      {"w5_d64_p32", 614400 + 1282 + 13}, {"w9_d32_p16", 614400 + 2564 + 12}, {"w9_d32_p32", 307200 + 2564 + 13},
      {"w9_d64_p16", 1228800 + 2564 + 12}, {"w9_d64_p32", 614400 + 2564 + 13}};
  const std::map<std::string, long long> hand_steady{
      {"w5_d32_p16", 614400}, {"w5_d32_p32", 307200}, {"w5_d64_p16", 1228800}, {"w5_d64_p32", 614400},
      {"w9_d32_p16", 614400}, {"w9_d32_p32", 307200}, {"w9_d64_p16", 1228800}, {"w9_d64_p32", 614400}};
  for (const dse::Point& p : sweep.points()) {
    EXPECT_EQ(p.config.max_width, 1024);  // stereo_tb's default, whatever the frame
    EXPECT_EQ(p.cycles_per_frame, hand_cycles.at(p.label())) << p.label();
    EXPECT_EQ(p.steady_state_cycles, hand_steady.at(p.label())) << p.label();
    EXPECT_DOUBLE_EQ(p.fps, 50e6 / static_cast<double>(p.steady_state_cycles));
    rtl::StereoTop top(sc_core::sc_gen_unique_name("check_top"), p.config);
    EXPECT_EQ(p.resources, top.estimate().total) << p.label();
    EXPECT_EQ(p.fit.fits, p.resources.logic_elements <= 68416 && p.resources.m4k_blocks <= 250);
  }
  EXPECT_EQ(sweep.points().front().label(), "w5_d32_p16");
}

TEST(Sweep, SkipsInvalidPointsWithTheReason) {
  dse::Grid g;
  g.windows = {9, 4};
  g.disparities = {16};
  g.parallel_units = {16, 32};
  g.width = 100;
  g.height = 40;
  const dse::Sweep sweep(g, rtl::Cyclone2::find("EP2C70"));
  ASSERT_EQ(sweep.points().size(), 1u);
  ASSERT_EQ(sweep.skipped().size(), 3u);
  EXPECT_NE(sweep.skipped()[0].find("w9_d16_p32"), std::string::npos);
  EXPECT_NE(sweep.skipped()[0].find("parallel-units"), std::string::npos);
  EXPECT_NE(sweep.skipped()[1].find("window"), std::string::npos);

  g.windows = {9};
  g.width = 20;  // narrower than D + w
  EXPECT_THROW(dse::Sweep(g, rtl::Cyclone2::find("EP2C70")), stereo::ConfigError);
  g.windows.clear();
  EXPECT_THROW(dse::Sweep(g, rtl::Cyclone2::find("EP2C70")), stereo::ConfigError);
}

TEST(Sweep, MarksTheParetoFrontAmongThePointsMeetingTheTargetOnTheDevice) {
  dse::Sweep sweep(smallGrid(), rtl::Cyclone2::find("EP2C70"));
  // Without accuracy: LEs against fps, among the eligible points only (w5_d64_p16 and w9_d64_p16 give 40.7 fps,
  // under the 50 fps target). Among equal fps only the cheapest survives: no w = 9 point is on the front.
  sweep.markParetoFront();
  const auto expectFront = [&](bool by_accuracy) {
    for (const dse::Point& p : sweep.points()) {
      bool dominated = false;
      for (const dse::Point& q : sweep.points()) {
        if (!sweep.eligible(q)) continue;
        const long long lq = q.resources.logic_elements, lp = p.resources.logic_elements;
        dominated = dominated || (by_accuracy ? lq <= lp && *q.bad1 <= *p.bad1 && (lq < lp || *q.bad1 < *p.bad1)
                                              : lq <= lp && q.fps >= p.fps && (lq < lp || q.fps > p.fps));
      }
      EXPECT_EQ(p.pareto, sweep.eligible(p) && !dominated) << p.label();
    }
  };
  EXPECT_FALSE(sweep.byAccuracy());
  expectFront(false);
  for (const dse::Point& p : sweep.points()) {
    if (p.config.sad.window == 9 || !sweep.eligible(p)) {
      EXPECT_FALSE(p.pareto) << p.label();
    }
  }
  // With accuracy: LEs against bad1. fps is no objective: the two P of one (w, D) share a bad1, so only the cheaper
  // can be on the front, and the costly w = 9, D = 64 point with the best bad1 joins it.
  for (dse::Point& p : sweep.points())
    p.bad1 = p.config.sad.window == 9 && p.config.sad.disparities == 64 ? 0.05 : p.config.sad.disparities == 64 ? 0.1 : 0.2;
  EXPECT_TRUE(sweep.byAccuracy());
  sweep.markParetoFront();
  expectFront(true);
  std::vector<std::string> front;
  for (const dse::Point& p : sweep.points())
    if (p.pareto) front.push_back(p.label());
  EXPECT_EQ(front, (std::vector<std::string>{"w5_d32_p16", "w5_d64_p32", "w9_d64_p32"}));
}

TEST(Sweep, ChoosesTheMostAccuratePointMeetingTheTargetOnTheDevice) {
  dse::Grid g = smallGrid();
  g.target_fps = 100.0;  // only P = D points (162.8 fps) meet it
  dse::Sweep sweep(g, rtl::Cyclone2::find("EP2C70"));
  // No accuracy measured: the cheapest eligible point.
  ASSERT_TRUE(sweep.chosen().has_value());
  EXPECT_EQ(sweep.points()[*sweep.chosen()].label(), "w5_d32_p32");
  // With accuracy: the most accurate eligible point, whatever it costs (w = 9 costs more than w = 5).
  for (dse::Point& p : sweep.points()) p.bad1 = p.config.sad.window == 9 ? 0.1 : 0.3;
  ASSERT_TRUE(sweep.chosen().has_value());
  EXPECT_EQ(sweep.points()[*sweep.chosen()].label(), "w9_d32_p32");
  // The most accurate point misses the target (w9_d64_p16: 40.7 fps): it is not chosen.
  for (dse::Point& p : sweep.points())
    if (p.label() == "w9_d64_p16") p.bad1 = 0.01;
  EXPECT_EQ(sweep.points()[*sweep.chosen()].label(), "w9_d32_p32");
  // Ties go to the fewest LEs.
  for (dse::Point& p : sweep.points()) p.bad1 = 0.2;
  EXPECT_EQ(sweep.points()[*sweep.chosen()].label(), "w5_d32_p32");
  // Nothing fits the smallest part.
  const dse::Sweep tiny(g, rtl::Cyclone2::find("EP2C5"));
  EXPECT_FALSE(tiny.chosen().has_value());
  // --max-bad1: the cheapest point at least that accurate (w = 5, D = 64, P = 32 at 81.4 fps).
  g.target_fps = 50.0;
  g.max_bad1 = 0.1;
  dse::Sweep bounded(g, rtl::Cyclone2::find("EP2C70"));
  EXPECT_FALSE(bounded.chosen().has_value());  // no bad1 measured: nothing qualifies
  for (dse::Point& p : bounded.points()) p.bad1 = p.config.sad.disparities == 64 ? (p.config.sad.window == 9 ? 0.05 : 0.08) : 0.2;
  ASSERT_TRUE(bounded.chosen().has_value());
  EXPECT_EQ(bounded.points()[*bounded.chosen()].label(), "w5_d64_p32");
  g.max_bad1.reset();
  // An unreachable target.
  g.target_fps = 1000.0;
  EXPECT_FALSE(dse::Sweep(g, rtl::Cyclone2::find("EP2C70")).chosen().has_value());
}

// The default rank counts a pixel without output as wrong (bad1_dense), so a point that rejects most pixels does
// not win on its bad1; a coverage floor keeps points out of the front and the choice whatever the rank.
TEST(Sweep, RanksByDenseBad1AndHonoursTheCoverageFloor) {
  dse::Grid g = smallGrid();
  g.rank = dse::Rank::kDense;
  g.target_fps = 100.0;  // eligible: w5_d32_p32, w5_d64_p64, w9_d32_p32, w9_d64_p64
  const auto fill = [](dse::Sweep& sweep) {
    for (dse::Point& p : sweep.points()) {
      // w = 9 rejects most pixels: the better bad1, the worse dense bad1.
      const bool thrower = p.config.sad.window == 9;
      p.bad1 = thrower ? 0.02 : 0.10;
      p.coverage = thrower ? 0.40 : 0.90;
      p.bad1_dense = 1.0 - *p.coverage * (1.0 - *p.bad1);
    }
  };
  dse::Sweep sweep(g, rtl::Cyclone2::find("EP2C70"));
  fill(sweep);
  EXPECT_TRUE(sweep.byAccuracy());
  ASSERT_TRUE(sweep.chosen().has_value());
  EXPECT_EQ(sweep.points()[*sweep.chosen()].label(), "w5_d32_p32");
  EXPECT_DOUBLE_EQ(*sweep.accuracy(sweep.points()[*sweep.chosen()]), 1.0 - 0.9 * 0.9);
  sweep.markParetoFront();
  for (const dse::Point& p : sweep.points())
    if (p.config.sad.window == 9) {
      EXPECT_FALSE(p.pareto) << p.label();  // dominated on LEs and dense bad1
    }

  g.rank = dse::Rank::kBad1;  // the old rule picks the thrower
  dse::Sweep by_bad1(g, rtl::Cyclone2::find("EP2C70"));
  fill(by_bad1);
  EXPECT_EQ(by_bad1.points()[*by_bad1.chosen()].label(), "w9_d32_p32");

  g.min_coverage = 0.5;  // ... unless a floor keeps it out
  dse::Sweep floored(g, rtl::Cyclone2::find("EP2C70"));
  fill(floored);
  EXPECT_EQ(floored.points()[*floored.chosen()].label(), "w5_d32_p32");
  floored.markParetoFront();
  for (const dse::Point& p : floored.points()) {
    EXPECT_EQ(floored.belowMinCoverage(p), p.config.sad.window == 9) << p.label();
    EXPECT_EQ(floored.candidate(p), floored.eligible(p) && p.config.sad.window != 9) << p.label();
    if (floored.belowMinCoverage(p)) {
      EXPECT_FALSE(p.pareto) << p.label();
    }
  }
  // --max-bad1 bounds the ranked measure: 0.15 of dense bad1 leaves nothing (the best is 0.19).
  g.rank = dse::Rank::kDense;
  g.min_coverage.reset();
  g.max_bad1 = 0.15;
  dse::Sweep bounded(g, rtl::Cyclone2::find("EP2C70"));
  fill(bounded);
  EXPECT_FALSE(bounded.chosen().has_value());
}

TEST(Sweep, TakesTheOpenCvModeAndItsOptionsAsDimensions) {
  dse::Grid g;
  g.windows = {3, 21};
  g.disparities = {32};
  g.modes = {stereo::Mode::kSad, stereo::Mode::kOpenCvBm};
  stereo::BmConfig a, b;
  b.prefilter_cap = 15;
  g.bm_variants = {a, b};
  g.width = 320;
  g.height = 240;
  const dse::Sweep sweep(g, rtl::Cyclone2::find("EP2C70"));
  // SAD: w 3 and 21; OpenCV: two variants of w 21 (w 3 is below cv::StereoBM's 5, skipped with the reason).
  std::vector<std::string> labels;
  for (const dse::Point& p : sweep.points()) labels.push_back(p.label());
  EXPECT_EQ(labels, (std::vector<std::string>{"w3_d32_p32", "w21_d32_p32", "bm_w21_d32_p32_v0", "bm_w21_d32_p32_v1"}));
  ASSERT_EQ(sweep.skipped().size(), 2u);
  EXPECT_NE(sweep.skipped()[0].find("bm_w3_d32_p32_v0"), std::string::npos);
  const dse::Point& v1 = sweep.points()[3];
  EXPECT_TRUE(v1.config.openCvMode());
  EXPECT_EQ(v1.config.bm.prefilter_cap, 15);
  EXPECT_NE(v1.matching().find("preFilterCap=15"), std::string::npos);
  // Each variant is its own design: a lower preFilterCap narrows the costs (2 cap per pixel), so fewer LEs.
  rtl::StereoTop top(sc_core::sc_gen_unique_name("check_top"), v1.config);
  EXPECT_EQ(v1.resources, top.estimate().total);
  EXPECT_LT(v1.resources.logic_elements, sweep.points()[2].resources.logic_elements);
}

// The chosen point is named in the canonical form (stereo::PipelineConfig::describe()), as stereo_tb names a run.
TEST(Sweep, NamesTheChosenPointInTheCanonicalForm) {
  dse::Grid g = smallGrid();
  const dse::Sweep sweep(g, rtl::Cyclone2::find("EP2C70"));
  ASSERT_TRUE(sweep.chosen().has_value());
  const dse::Point& p = sweep.points()[*sweep.chosen()];
  EXPECT_NE(dse::headline(sweep).find(": " + p.config.describe() + ": "), std::string::npos) << dse::headline(sweep);
  EXPECT_EQ(p.config.describe().rfind("sad w", 0), 0u);
}

TEST(SamplePoints, SpreadsOverTheGridWithBothEnds) {
  EXPECT_EQ(dse::samplePoints(8, 2), (std::vector<std::size_t>{0, 7}));
  EXPECT_EQ(dse::samplePoints(8, 3), (std::vector<std::size_t>{0, 4, 7}));
  EXPECT_EQ(dse::samplePoints(8, 1), (std::vector<std::size_t>{0}));
  EXPECT_EQ(dse::samplePoints(3, 5), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_TRUE(dse::samplePoints(5, 0).empty());
  EXPECT_TRUE(dse::samplePoints(0, 3).empty());
}

}  // namespace
