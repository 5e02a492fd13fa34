// The checkers seen failing: the test-only FaultInjector (testbench/fault_injector.hpp) breaks the disparity stream
// once between the DUT and the sink, and each test asserts that the right checker reports it, at the edge the
// fault took effect and with its rule, and that the run fails with that reason. One simulation per test process.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "sim_support.hpp"

namespace {

using Kind = tb::OutputFault::Kind;

constexpr int kWidth = 32, kHeight = 8;

tb::SimOptions options(Kind kind, long long at_cycle) {
  tb::SimOptions o;
  o.config = simtest::pipeline(3, 8, 8, 64);
  o.output_fault = {kind, at_cycle};
  o.seed = 3;
  return o;
}

std::vector<tb::Frame> frames(const tb::SimOptions& o, int count) {
  std::vector<tb::Frame> f;
  for (int i = 0; i < count; ++i)
    f.push_back(simtest::makeFrame(simtest::SceneKind::kSynthetic, kWidth, kHeight, 40 + i, o.config.sad));
  return f;
}

// An edge in the middle of frame 0's output: its first output leaves about a latency after the first input.
long long midFrame() {
  return 2 + rtl::Timing::latencyCycles(options(Kind::kNone, 0).config) + kWidth * kHeight / 2;
}

std::string cycleText(long long c) { return "cycle " + std::to_string(c); }

// Nothing else failed: the fault is the only finding.
void expectOnlyProtocolViolation(const tb::SimResult& r, const std::string& rule) {
  ASSERT_GE(r.fault_cycle, 0) << "the fault never took effect";
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_EQ(r.violations[0].interface_name, "disp_monitor");
  EXPECT_EQ(r.violations[0].rule, rule);
  EXPECT_EQ(r.violations[0].cycle, r.fault_cycle);
  EXPECT_EQ(r.golden_mismatches, 0);
  EXPECT_EQ(r.validity_mismatches, 0);
  EXPECT_EQ(r.missing_pixels, 0);
  EXPECT_FALSE(r.watchdog_fired);
  EXPECT_FALSE(r.passed());
  EXPECT_NE(r.failureReason().find(cycleText(r.fault_cycle) + " disp_monitor: " + rule), std::string::npos)
      << r.failureReason();
}

TEST(CheckerFires, ACleanRunWithTheInjectorInPlacePasses) {
  // The injector armed for a cycle after the run: it passes the stream through unchanged.
  const tb::SimOptions o = options(Kind::kCorruptValue, 1000000);
  const tb::SimResult r = tb::runSimulation(o, frames(o, 2));
  simtest::expectVerified(r);
  simtest::expectTimingFormulas(r, o.config, kWidth, kHeight);
  EXPECT_EQ(r.fault_cycle, -1);
  EXPECT_EQ(r.failureReason(), "");
}

TEST(CheckerFires, ScoreboardReportsAWrongValue) {
  const tb::SimOptions o = options(Kind::kCorruptValue, midFrame());
  const std::vector<tb::Frame> f = frames(o, 1);
  const tb::SimResult r = tb::runSimulation(o, f);
  ASSERT_GE(r.fault_cycle, midFrame());
  EXPECT_EQ(r.golden_mismatches, 1);
  EXPECT_EQ(r.validity_mismatches, 0);
  EXPECT_EQ(r.missing_pixels, 0);
  EXPECT_TRUE(r.violations.empty());
  ASSERT_EQ(r.first_mismatches.size(), 1u);
  const tb::Mismatch& m = r.first_mismatches[0];
  EXPECT_EQ(m.cycle, r.fault_cycle);
  EXPECT_EQ(m.expected, f[0].expected.value(m.y, m.x));
  EXPECT_EQ(m.got, m.expected ^ 1);
  EXPECT_FALSE(r.passed());
  EXPECT_NE(r.failureReason().find("scoreboard: 1 wrong value(s)"), std::string::npos) << r.failureReason();
  EXPECT_NE(r.failureReason().find("at " + cycleText(r.fault_cycle)), std::string::npos) << r.failureReason();
}

TEST(CheckerFires, ScoreboardReportsAWrongValidity) {
  const tb::SimOptions o = options(Kind::kFlipValidity, midFrame());
  const std::vector<tb::Frame> f = frames(o, 1);
  const tb::SimResult r = tb::runSimulation(o, f);
  ASSERT_GE(r.fault_cycle, midFrame());
  EXPECT_EQ(r.validity_mismatches, 1);
  EXPECT_EQ(r.golden_mismatches, 0);
  EXPECT_TRUE(r.violations.empty());
  ASSERT_EQ(r.first_mismatches.size(), 1u);
  const tb::Mismatch& m = r.first_mismatches[0];
  EXPECT_EQ(m.cycle, r.fault_cycle);
  EXPECT_EQ(m.expected < 0, f[0].expected.valid(m.y, m.x) == 0);
  EXPECT_NE(m.expected < 0, m.got < 0);
  EXPECT_FALSE(r.passed());
  EXPECT_NE(r.failureReason().find("scoreboard: 1 wrong validity"), std::string::npos) << r.failureReason();
}

TEST(CheckerFires, ScoreboardReportsAValidityFlipOnAnInvalidBorderPixel) {
  // At cycle 0 the first beat to move is the frame's first pixel, outside the valid region: it turns valid (data 0).
  const tb::SimOptions o = options(Kind::kFlipValidity, 0);
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  EXPECT_EQ(r.validity_mismatches, 1);
  ASSERT_EQ(r.first_mismatches.size(), 1u);
  EXPECT_EQ(r.first_mismatches[0].x, 0);
  EXPECT_EQ(r.first_mismatches[0].y, 0);
  EXPECT_EQ(r.first_mismatches[0].expected, -1);
  EXPECT_EQ(r.first_mismatches[0].got, 0);
  EXPECT_EQ(r.first_mismatches[0].cycle, r.fault_cycle);
  EXPECT_FALSE(r.passed());
}

TEST(CheckerFires, ScoreboardReportsDataOnAnInvalidBeat) {
  const tb::SimOptions o = options(Kind::kDirtyInvalidBeat, midFrame());
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  ASSERT_GE(r.fault_cycle, midFrame());
  EXPECT_EQ(r.dirty_invalid_beats, 1);
  EXPECT_EQ(r.first_dirty_invalid_cycle, r.fault_cycle);
  EXPECT_EQ(r.golden_mismatches, 0);
  EXPECT_EQ(r.validity_mismatches, 0);
  EXPECT_TRUE(r.violations.empty());
  EXPECT_FALSE(r.passed());
  EXPECT_NE(r.failureReason().find("scoreboard: 1 invalid beat(s) with disp_data not 0"), std::string::npos)
      << r.failureReason();
}

TEST(CheckerFires, ADroppedBeatIsMissingAndEndsTheFrameEarly) {
  const tb::SimOptions o = options(Kind::kDropBeat, midFrame());
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  ASSERT_GE(r.fault_cycle, midFrame());
  EXPECT_EQ(r.missing_pixels, 1);
  EXPECT_EQ(r.compared_pixels, kWidth * kHeight - 1);
  // The frame's last beat now arrives one place early, with its endofpacket.
  ASSERT_FALSE(r.violations.empty());
  EXPECT_EQ(r.violations.back().rule, "endofpacket before the frame's last beat");
  EXPECT_GT(r.violations.back().cycle, r.fault_cycle);
  // The scoreboard waits for the pixel that never comes: the watchdog ends the run.
  EXPECT_TRUE(r.watchdog_fired);
  EXPECT_FALSE(r.passed());
  EXPECT_NE(r.failureReason().find("scoreboard: 1 expected pixel(s) never came out"), std::string::npos)
      << r.failureReason();
}

TEST(CheckerFires, ADuplicatedBeatIsAnUnexpectedBeat) {
  const tb::SimOptions o = options(Kind::kDuplicateBeat, midFrame());
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  ASSERT_GE(r.fault_cycle, midFrame());
  EXPECT_EQ(r.missing_pixels, 0);
  EXPECT_EQ(r.compared_pixels, kWidth * kHeight);
  // Every beat after the copy is one place late: the frame's last pixel is one beat too many.
  ASSERT_FALSE(r.violations.empty());
  EXPECT_EQ(r.violations.back().rule, "beat after the last expected frame");
  EXPECT_GT(r.violations.back().cycle, r.fault_cycle);
  EXPECT_FALSE(r.passed());
}

TEST(CheckerFires, MonitorReportsStartOfPacketInsideAFrame) {
  const tb::SimOptions o = options(Kind::kSetSop, midFrame());
  expectOnlyProtocolViolation(tb::runSimulation(o, frames(o, 1)), "startofpacket inside a frame");
}

TEST(CheckerFires, MonitorReportsAMissingStartOfPacket) {
  // After frame 0's output has begun: the next startofpacket is frame 1's first beat.
  const tb::SimOptions o = options(Kind::kClearSop, midFrame());
  const tb::SimResult r = tb::runSimulation(o, frames(o, 2));
  expectOnlyProtocolViolation(r, "missing startofpacket");
  EXPECT_GE(r.fault_cycle, r.timing[1].first_output);
}

TEST(CheckerFires, MonitorReportsAnEarlyEndOfPacket) {
  const tb::SimOptions o = options(Kind::kSetEop, midFrame());
  expectOnlyProtocolViolation(tb::runSimulation(o, frames(o, 1)), "endofpacket before the frame's last beat");
}

TEST(CheckerFires, MonitorReportsAMissingEndOfPacket) {
  const tb::SimOptions o = options(Kind::kClearEop, 0);
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  expectOnlyProtocolViolation(r, "missing endofpacket");
  EXPECT_EQ(r.fault_cycle, r.timing[0].last_output);
}

TEST(CheckerFires, MonitorReportsDataChangedWhileTheBeatWaits) {
  tb::SimOptions o = options(Kind::kChangeWhileStalled, midFrame());
  o.output_stall_probability = 0.5;  // the sink holds ready low now and then: a beat waits
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  ASSERT_GE(r.fault_cycle, midFrame());
  ASSERT_FALSE(r.violations.empty());
  EXPECT_EQ(r.violations[0].interface_name, "disp_monitor");
  EXPECT_EQ(r.violations[0].rule, "valid dropped or data/sop/eop changed before the beat moved");
  EXPECT_EQ(r.violations[0].cycle, r.fault_cycle);
  EXPECT_FALSE(r.passed());
}

TEST(CheckerFires, WatchdogStopsAStalledRunAtItsLimit) {
  const tb::SimOptions o = options(Kind::kStallForever, midFrame());
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  ASSERT_TRUE(r.watchdog_fired);
  EXPECT_GT(r.missing_pixels, 0);
  EXPECT_GE(r.last_activity_cycle, r.fault_cycle - 1);
  // The limit, worked independently: 4 x ((D / P)(r + 2) W + L) + 1000 with D / P = 1, r = 1, W = 32, no gaps or
  // stalls; checked between steps of a quarter of it.
  const long long limit = 4 * (1 * 3 * kWidth + rtl::Timing::pipelineLatency(o.config)) + 1000;
  EXPECT_EQ(tb::watchdogLimit(o, kWidth), limit);
  const long long silence = r.watchdog_cycle - r.last_activity_cycle;
  EXPECT_GT(silence, limit);
  EXPECT_LE(silence, limit + limit / 4);
  EXPECT_FALSE(r.passed());
  EXPECT_NE(r.failureReason().find("watchdog: no beat moved on any interface from " +
                                   cycleText(r.last_activity_cycle) + " to " + cycleText(r.watchdog_cycle)),
            std::string::npos)
      << r.failureReason();
}

// The verdict on hand-made results: a clean result passes silently; each finding alone fails it and is named in
// the reason with its first cycle (tb::verdict exits 1 exactly when the reason is not empty).
TEST(CheckerFires, VerdictFailsOnEachFindingAloneAndNamesIt) {
  tb::SimResult clean;
  clean.compared_pixels = 256;
  clean.timing.resize(1);
  clean.abandoned = {false};
  ASSERT_TRUE(clean.passed());
  ASSERT_EQ(clean.failureReason(), "");
  struct Case {
    const char* finding;
    std::function<void(tb::SimResult&)> set;
    std::string words;
  };
  const std::vector<Case> cases{
      {"value", [](tb::SimResult& r) { r.golden_mismatches = 2; }, "scoreboard: 2 wrong value(s)"},
      {"validity", [](tb::SimResult& r) { r.validity_mismatches = 1; }, "scoreboard: 1 wrong validity"},
      {"dirty invalid beat",
       [](tb::SimResult& r) {
         r.dirty_invalid_beats = 1;
         r.first_dirty_invalid_cycle = 77;
       },
       "scoreboard: 1 invalid beat(s) with disp_data not 0 (first at cycle 77)"},
      {"missing", [](tb::SimResult& r) { r.missing_pixels = 3; }, "scoreboard: 3 expected pixel(s) never came out"},
      {"violation",
       [](tb::SimResult& r) { r.violations = {{91, "right_monitor", "missing endofpacket"}}; },
       "1 protocol violation(s) (first: cycle 91 right_monitor: missing endofpacket)"},
      {"DUT status",
       [](tb::SimResult& r) {
         r.dut_error = true;
         r.dut_error_code = 3;
       },
       "DUT status_error, code 3"},
      {"watchdog",
       [](tb::SimResult& r) {
         r.watchdog_fired = true;
         r.last_activity_cycle = 10;
         r.watchdog_cycle = 2000;
       },
       "watchdog: no beat moved on any interface from cycle 10 to cycle 2000"},
      {"lockstep",
       [](tb::SimResult& r) {
         r.lockstep.divergences = 1;
         r.lockstep.first = tb::Divergence{300, "disp_data", 5, 4};
       },
       "lockstep: the SystemC model and the HDL diverge at "},
      {"nothing compared", [](tb::SimResult& r) { r.compared_pixels = 0; }, "no output pixel compared"},
      {"every frame cut by a reset", [](tb::SimResult& r) { r.abandoned = {true}; }, "no frame came out whole"},
  };
  for (const Case& c : cases) {
    tb::SimResult r = clean;
    c.set(r);
    EXPECT_FALSE(r.passed()) << c.finding;
    EXPECT_NE(r.failureReason().find(c.words), std::string::npos) << c.finding << ": " << r.failureReason();
  }
}

TEST(CheckerFires, WatchdogHonoursAGivenLimit) {
  tb::SimOptions o = options(Kind::kStallForever, midFrame());
  o.watchdog_cycles = 300;
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  ASSERT_TRUE(r.watchdog_fired);
  const long long silence = r.watchdog_cycle - r.last_activity_cycle;
  EXPECT_GT(silence, 300);
  EXPECT_LE(silence, 300 + 75);
}

}  // namespace
