// The input checkers seen failing: the test-only FaultInjector (testbench/fault_injector.hpp) sits between one
// PixelSource and the DUT's input and breaks that stream once; the input monitor watches the DUT's side. Each test
// asserts which checker reports the fault (the input monitor with its rule at the fault's edge, the DUT's own
// input check with its status code, the watchdog) and that the run fails with that reason. One simulation per test
// process.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "frame_controller.hpp"
#include "golden/bm.hpp"
#include "sim_support.hpp"

namespace {

using Kind = tb::StreamFault::Kind;
using Side = tb::InputFault::Side;

constexpr int kWidth = 32, kHeight = 8;

// w 3, D 8; P = D takes a pixel pair every cycle with ready always high, P = 2 every fourth cycle, so beats wait.
tb::SimOptions options(Side side, Kind kind, long long at_cycle, int units = 8) {
  tb::SimOptions o;
  o.config = simtest::pipeline(3, 8, units, 64);
  o.input_fault = {side, kind, at_cycle};
  o.seed = 3;
  return o;
}

std::vector<tb::Frame> frames(const tb::SimOptions& o, int count) {
  std::vector<tb::Frame> f;
  for (int i = 0; i < count; ++i)
    f.push_back(simtest::makeFrame(simtest::SceneKind::kSynthetic, kWidth, kHeight, 40 + i, o.config.sad));
  return f;
}

// An edge in the middle of frame 0's input at P = D: the first pair moves right after the 2 reset cycles.
constexpr long long kMidInput = 2 + kWidth * kHeight / 2;

std::string cycleText(long long c) { return "cycle " + std::to_string(c); }
int code(rtl::ProtocolError e) { return static_cast<int>(e); }
const char* monitorOf(Side side) { return side == Side::kLeft ? "left_monitor" : "right_monitor"; }

// The fault is seen by the input monitor alone, at its edge, and by the DUT's own check; the output is untouched.
void expectInputViolationAndDutCode(const tb::SimResult& r, Side side, const std::string& rule, int dut_code) {
  ASSERT_GE(r.fault_cycle, 0) << "the fault never took effect";
  ASSERT_EQ(r.violations.size(), 1u) << r.failureReason();
  EXPECT_EQ(r.violations[0].interface_name, monitorOf(side));
  EXPECT_EQ(r.violations[0].rule, rule);
  EXPECT_EQ(r.violations[0].cycle, r.fault_cycle);
  EXPECT_TRUE(r.dut_error);
  EXPECT_EQ(r.dut_error_code, dut_code);
  EXPECT_EQ(r.golden_mismatches, 0);
  EXPECT_EQ(r.validity_mismatches, 0);
  EXPECT_EQ(r.missing_pixels, 0);
  EXPECT_FALSE(r.watchdog_fired);
  EXPECT_FALSE(r.passed());
  const std::string reason = r.failureReason();
  EXPECT_NE(reason.find("1 protocol violation(s) (first: " + cycleText(r.fault_cycle) + " " + monitorOf(side) +
                        ": " + rule + ")"),
            std::string::npos)
      << reason;
  EXPECT_NE(reason.find("DUT status_error, code " + std::to_string(dut_code)), std::string::npos) << reason;
}

TEST(InputFaultFires, InjectorArmedTooLateChangesNothing) {
  // The injector on the left input, armed for a cycle after the run: the stream passes through unchanged, timing
  // included.
  const tb::SimOptions o = options(Side::kLeft, Kind::kDropBeat, 1000000);
  const tb::SimResult r = tb::runSimulation(o, frames(o, 2));
  simtest::expectVerified(r);
  simtest::expectTimingFormulas(r, o.config, kWidth, kHeight);
  EXPECT_EQ(r.fault_cycle, -1);
}

TEST(InputFaultFires, LeftMonitorAndDutReportStartOfPacketInsideAFrame) {
  const tb::SimOptions o = options(Side::kLeft, Kind::kSetSop, kMidInput);
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  EXPECT_GE(r.fault_cycle, kMidInput);
  expectInputViolationAndDutCode(r, Side::kLeft, "startofpacket inside a frame",
                                 code(rtl::ProtocolError::kUnexpectedStartOfPacket));
}

TEST(InputFaultFires, RightMonitorAndDutReportAnEarlyEndOfPacket) {
  const tb::SimOptions o = options(Side::kRight, Kind::kSetEop, kMidInput);
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  EXPECT_GE(r.fault_cycle, kMidInput);
  expectInputViolationAndDutCode(r, Side::kRight, "endofpacket before the frame's last beat",
                                 code(rtl::ProtocolError::kEndOfPacketMismatch));
}

TEST(InputFaultFires, LeftMonitorAndDutReportAMissingEndOfPacket) {
  // From cycle 0 the first left beat with endofpacket is frame 0's last.
  const tb::SimOptions o = options(Side::kLeft, Kind::kClearEop, 0);
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  expectInputViolationAndDutCode(r, Side::kLeft, "missing endofpacket", code(rtl::ProtocolError::kEndOfPacketMismatch));
  EXPECT_EQ(r.fault_cycle, r.timing[0].last_input);
}

TEST(InputFaultFires, MissingStartOfPacketLosesTheFrame) {
  // After frame 0's input has begun the next left startofpacket is frame 1's first beat: the DUT, between frames,
  // drops every pair of a frame that never started (code 1), so frame 1's output never comes and the watchdog ends
  // the wait.
  const tb::SimOptions o = options(Side::kLeft, Kind::kClearSop, kMidInput);
  const tb::SimResult r = tb::runSimulation(o, frames(o, 2));
  ASSERT_GE(r.fault_cycle, kMidInput + kWidth * kHeight / 2);
  ASSERT_EQ(r.violations.size(), 1u) << r.failureReason();
  EXPECT_EQ(r.violations[0].interface_name, "left_monitor");
  EXPECT_EQ(r.violations[0].rule, "missing startofpacket");
  EXPECT_EQ(r.violations[0].cycle, r.fault_cycle);
  EXPECT_EQ(r.dut_error_code, code(rtl::ProtocolError::kMissingStartOfPacket));
  EXPECT_EQ(r.compared_pixels, kWidth * kHeight);  // frame 0 only, and that one right
  EXPECT_EQ(r.golden_mismatches, 0);
  EXPECT_EQ(r.missing_pixels, kWidth * kHeight);
  EXPECT_TRUE(r.watchdog_fired);
  EXPECT_FALSE(r.passed());
}

TEST(InputFaultFires, DroppedLeftPixelEndsTheInputFrameEarly) {
  // The source sees the pixel move, the DUT never does: the left frame is one beat short, so its endofpacket
  // comes one place early (the monitor and the DUT's pairing see it), and the frame's last outputs never come.
  const tb::SimOptions o = options(Side::kLeft, Kind::kDropBeat, kMidInput);
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  ASSERT_GE(r.fault_cycle, kMidInput);
  ASSERT_FALSE(r.violations.empty());
  EXPECT_EQ(r.violations[0].interface_name, "left_monitor");
  EXPECT_EQ(r.violations[0].rule, "endofpacket before the frame's last beat");
  // The source's last beat moves W x H - 1 - (the dropped pixel's index) cycles after the drop, one place early.
  EXPECT_GT(r.violations[0].cycle, r.fault_cycle);
  EXPECT_EQ(r.dut_error_code, code(rtl::ProtocolError::kEndOfPacketMismatch));
  EXPECT_GT(r.missing_pixels, 0);
  EXPECT_TRUE(r.watchdog_fired);
  EXPECT_FALSE(r.passed());
  EXPECT_NE(r.failureReason().find(" left_monitor: endofpacket before the frame's last beat"), std::string::npos)
      << r.failureReason();
}

TEST(InputFaultFires, DuplicatedRightPixelIsOneBeatTooMany) {
  // The DUT gets the pixel twice: every later right beat is one place late, so the frame's last place has no
  // endofpacket and its real last beat comes after the frame.
  const tb::SimOptions o = options(Side::kRight, Kind::kDuplicateBeat, kMidInput);
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  ASSERT_GE(r.fault_cycle, kMidInput);
  ASSERT_EQ(r.violations.size(), 2u) << r.failureReason();
  EXPECT_EQ(r.violations[0].interface_name, "right_monitor");
  EXPECT_EQ(r.violations[0].rule, "missing endofpacket");
  EXPECT_GT(r.violations[0].cycle, r.fault_cycle);
  EXPECT_EQ(r.violations[1].interface_name, "right_monitor");
  EXPECT_EQ(r.violations[1].rule, "beat after the last expected frame");
  EXPECT_GT(r.violations[1].cycle, r.violations[0].cycle);
  EXPECT_EQ(r.dut_error_code, code(rtl::ProtocolError::kEndOfPacketMismatch));
  EXPECT_FALSE(r.passed());
}

TEST(InputFaultFires, LeftMonitorReportsDataChangedWhileTheBeatWaits) {
  // P = 2: the DUT takes a pair every fourth cycle, so a beat waits with ready low.
  const tb::SimOptions o = options(Side::kLeft, Kind::kChangeWhileStalled, kMidInput, 2);
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  ASSERT_GE(r.fault_cycle, kMidInput);
  ASSERT_FALSE(r.violations.empty());
  EXPECT_EQ(r.violations[0].interface_name, "left_monitor");
  EXPECT_EQ(r.violations[0].rule, "valid dropped or data/sop/eop changed before the beat moved");
  EXPECT_EQ(r.violations[0].cycle, r.fault_cycle);
  EXPECT_FALSE(r.passed());
}

TEST(InputFaultFires, RightMonitorAloneSeesValidWithdrawnWhileTheBeatWaits) {
  // The beat is withdrawn for a cycle and offered again: the DUT loses nothing (the output stays bit-exact), the
  // right monitor's hold rule alone fails the run.
  const tb::SimOptions o = options(Side::kRight, Kind::kWithdrawWhileStalled, kMidInput, 2);
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  ASSERT_GE(r.fault_cycle, kMidInput);
  ASSERT_EQ(r.violations.size(), 1u) << r.failureReason();
  EXPECT_EQ(r.violations[0].interface_name, "right_monitor");
  EXPECT_EQ(r.violations[0].rule, "valid dropped or data/sop/eop changed before the beat moved");
  EXPECT_EQ(r.violations[0].cycle, r.fault_cycle);
  EXPECT_FALSE(r.dut_error);
  EXPECT_EQ(r.golden_mismatches, 0);
  EXPECT_EQ(r.validity_mismatches, 0);
  EXPECT_EQ(r.missing_pixels, 0);
  EXPECT_EQ(r.compared_pixels, kWidth * kHeight);
  EXPECT_FALSE(r.passed());
}

TEST(InputFaultFires, OutputMonitorSeesValidWithdrawnWhileTheBeatWaits) {
  // The same fault on the disparity stream, under back-pressure.
  tb::SimOptions o = options(Side::kLeft, Kind::kNone, 0);
  o.output_fault = {Kind::kWithdrawWhileStalled,
                    2 + rtl::Timing::latencyCycles(o.config) + kWidth * kHeight / 2};
  o.output_stall_probability = 0.5;
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  ASSERT_GE(r.fault_cycle, 0);
  ASSERT_EQ(r.violations.size(), 1u) << r.failureReason();
  EXPECT_EQ(r.violations[0].interface_name, "disp_monitor");
  EXPECT_EQ(r.violations[0].rule, "valid dropped or data/sop/eop changed before the beat moved");
  EXPECT_EQ(r.violations[0].cycle, r.fault_cycle);
  EXPECT_EQ(r.golden_mismatches + r.validity_mismatches + r.missing_pixels, 0);
  EXPECT_FALSE(r.passed());
}

TEST(InputFaultFires, WatchdogStopsARunWhoseLeftInputStalls) {
  const tb::SimOptions o = options(Side::kLeft, Kind::kStallForever, kMidInput);
  const tb::SimResult r = tb::runSimulation(o, frames(o, 1));
  ASSERT_TRUE(r.watchdog_fired);
  EXPECT_EQ(r.fault_cycle, kMidInput);
  // Nothing broke a rule: the DUT waits for the left pixel, the outputs of the pixels it has stop.
  EXPECT_TRUE(r.violations.empty());
  EXPECT_FALSE(r.dut_error);
  EXPECT_GT(r.missing_pixels, 0);
  EXPECT_GE(r.last_activity_cycle, r.fault_cycle - 1);
  const long long limit = tb::watchdogLimit(o, kWidth);
  const long long silence = r.watchdog_cycle - r.last_activity_cycle;
  EXPECT_GT(silence, limit);
  EXPECT_LE(silence, limit + limit / 4);
  EXPECT_FALSE(r.passed());
  EXPECT_NE(r.failureReason().find("watchdog: no beat moved on any interface from " +
                                   cycleText(r.last_activity_cycle) + " to " + cycleText(r.watchdog_cycle)),
            std::string::npos)
      << r.failureReason();
}

TEST(InputFaultFires, APixelInputHasNoValidityToFlip) {
  const tb::SimOptions o = options(Side::kRight, Kind::kFlipValidity, 0);
  EXPECT_THROW(tb::runSimulation(o, frames(o, 1)), std::logic_error);
}

// The OpenCV mode: the prefilters check the input streams before the controller; their finding is code 6.
tb::SimOptions openCvOptions(Side side, Kind kind, long long at_cycle) {
  tb::SimOptions o;
  o.config = simtest::pipeline(5, 16, 16, 64);
  o.config.mode = stereo::Mode::kOpenCvBm;
  o.input_fault = {side, kind, at_cycle};
  return o;
}

constexpr int kBmWidth = 48, kBmHeight = 12;

std::vector<tb::Frame> openCvFrames(const tb::SimOptions& o) {
  auto [l, r] = simtest::makePair(simtest::SceneKind::kSynthetic, kBmWidth, kBmHeight, 7, 16);
  return {tb::Frame{l, r, golden::computeBm(l, r, o.config.bmConfig())}};
}

TEST(InputFaultFires, OpenCvModeMissingEndOfPacketIsAnUpstreamError) {
  const tb::SimOptions o = openCvOptions(Side::kLeft, Kind::kClearEop, 0);
  const tb::SimResult r = tb::runSimulation(o, openCvFrames(o));
  expectInputViolationAndDutCode(r, Side::kLeft, "missing endofpacket", code(rtl::ProtocolError::kUpstreamError));
}

TEST(InputFaultFires, OpenCvModeStartOfPacketInsideAFrameIsAnUpstreamError) {
  // The prefilter starts the frame afresh at the misplaced startofpacket: the rest of the frame is too short, and
  // the frame's last outputs never come.
  const tb::SimOptions o = openCvOptions(Side::kRight, Kind::kSetSop, 2 + kBmWidth * kBmHeight / 2);
  const tb::SimResult r = tb::runSimulation(o, openCvFrames(o));
  ASSERT_GE(r.fault_cycle, 0);
  ASSERT_FALSE(r.violations.empty());
  EXPECT_EQ(r.violations[0].interface_name, "right_monitor");
  EXPECT_EQ(r.violations[0].rule, "startofpacket inside a frame");
  EXPECT_EQ(r.violations[0].cycle, r.fault_cycle);
  EXPECT_EQ(r.dut_error_code, code(rtl::ProtocolError::kUpstreamError));
  EXPECT_FALSE(r.passed());
}

}  // namespace
