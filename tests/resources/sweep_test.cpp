// The design-space sweep without simulation: elaboration of every valid point, invalid points skipped with a
// reason, the formulas' columns, the Pareto front, the cheapest point meeting the target, the sampled points.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "sweep.hpp"
#include "timing.hpp"

namespace {

dse::Grid smallGrid() {
  dse::Grid g;
  g.windows = {5, 9};
  g.disparities = {32, 64};
  g.parallel_units = {16, 32};
  g.width = 640;
  g.height = 480;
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
    EXPECT_EQ(p.config.max_width, 640);  // defaults to the frame width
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
  EXPECT_NE(sweep.skipped()[0].find("P=32"), std::string::npos);
  EXPECT_NE(sweep.skipped()[0].find("parallel-units"), std::string::npos);
  EXPECT_NE(sweep.skipped()[1].find("window"), std::string::npos);

  g.windows = {9};
  g.width = 20;  // narrower than D + w
  EXPECT_THROW(dse::Sweep(g, rtl::Cyclone2::find("EP2C70")), stereo::ConfigError);
  g.windows.clear();
  EXPECT_THROW(dse::Sweep(g, rtl::Cyclone2::find("EP2C70")), stereo::ConfigError);
}

TEST(Sweep, MarksTheParetoFront) {
  dse::Sweep sweep(smallGrid(), rtl::Cyclone2::find("EP2C70"));
  // Without accuracy: LEs against fps. Among equal fps only the cheapest survives; w = 9 costs more than w = 5
  // at the same D and P, so no w = 9 point is on the front.
  sweep.markParetoFront();
  for (const dse::Point& p : sweep.points()) {
    bool dominated = false;
    for (const dse::Point& q : sweep.points())
      dominated = dominated || (q.resources.logic_elements <= p.resources.logic_elements && q.fps >= p.fps &&
                                (q.resources.logic_elements < p.resources.logic_elements || q.fps > p.fps));
    EXPECT_EQ(p.pareto, !dominated) << p.label();
    if (p.config.sad.window == 9) {
      EXPECT_FALSE(p.pareto) << p.label();
    }
  }
  // With accuracy, a costly point with the best bad1 joins the front.
  for (dse::Point& p : sweep.points()) p.bad1 = p.config.sad.window == 9 && p.config.sad.disparities == 64 ? 0.05 : 0.2;
  sweep.markParetoFront();
  for (const dse::Point& p : sweep.points())
    if (p.label() == "w9_d64_p32") {
      EXPECT_TRUE(p.pareto);
    }
}

TEST(Sweep, FindsTheCheapestPointMeetingTheTargetOnTheDevice) {
  dse::Grid g = smallGrid();
  g.target_fps = 100.0;  // only P = D points (162.8 fps) meet it
  const dse::Sweep sweep(g, rtl::Cyclone2::find("EP2C70"));
  const auto best = sweep.cheapestMeetingTarget();
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(sweep.points()[*best].label(), "w5_d32_p32");
  for (const dse::Point& p : sweep.points())
    if (p.meetsTarget(100.0) && p.fit.fits) {
      EXPECT_LE(sweep.points()[*best].resources.logic_elements, p.resources.logic_elements);
    }
  // Nothing fits the smallest part.
  const dse::Sweep tiny(g, rtl::Cyclone2::find("EP2C5"));
  EXPECT_FALSE(tiny.cheapestMeetingTarget().has_value());
  // An accuracy bound: only D = 64 is accurate enough, so the cheapest is w = 5, D = 64, P = 32 (81.4 fps).
  g.target_fps = 50.0;
  g.max_bad1 = 0.1;
  dse::Sweep bounded(g, rtl::Cyclone2::find("EP2C70"));
  EXPECT_FALSE(bounded.cheapestMeetingTarget().has_value());  // no bad1 measured: nothing qualifies
  for (dse::Point& p : bounded.points()) p.bad1 = p.config.sad.disparities == 64 ? 0.08 : 0.2;
  ASSERT_TRUE(bounded.cheapestMeetingTarget().has_value());
  EXPECT_EQ(bounded.points()[*bounded.cheapestMeetingTarget()].label(), "w5_d64_p32");
  g.max_bad1.reset();
  // An unreachable target.
  g.target_fps = 1000.0;
  EXPECT_FALSE(dse::Sweep(g, rtl::Cyclone2::find("EP2C70")).cheapestMeetingTarget().has_value());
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
