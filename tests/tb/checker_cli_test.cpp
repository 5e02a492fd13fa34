// A failing run's exit status and message: tb_fault_run (a test-only executable linking the testbench library, see
// checker_tool_main.cpp) ends as stereo_tb does, through tb::verdict. Each checker's failure exits 1 with one
// line on stderr naming the checker, the cycle and the rule; a clean run exits 0 and says nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "../support/tool_run.hpp"

namespace {

// The fault on the disparity stream, or with stream "left" / "right" on that pixel input.
tooltest::ToolRun faultRun(const std::string& fault, long long at_cycle, const std::string& stream = "output") {
  const std::filesystem::path bin = tooltest::toolPath("tb_fault_run");
  const std::filesystem::path scratch = std::filesystem::temp_directory_path() /
                                        ("tb_fault_run_" + stream + "_" + fault + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch);
  tooltest::ToolRun r = tooltest::runTool(bin, {fault, std::to_string(at_cycle), stream}, scratch);
  std::filesystem::remove_all(scratch);
  return r;
}

void expectFailure(const tooltest::ToolRun& r, const std::string& words) {
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(tooltest::countLines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("tb_fault_run: verification FAILED: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cycle "), std::string::npos) << r.err;
}

TEST(FailingRunExitsOne, CleanRunExitsZeroSilently) {
  const tooltest::ToolRun r = faultRun("none", 0);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST(FailingRunExitsOne, WrongValue) { expectFailure(faultRun("value", 150), "scoreboard: 1 wrong value(s)"); }

TEST(FailingRunExitsOne, WrongValidity) { expectFailure(faultRun("validity", 150), "scoreboard: 1 wrong validity"); }

TEST(FailingRunExitsOne, MisplacedEndOfPacket) {
  expectFailure(faultRun("set-eop", 150), "disp_monitor: endofpacket before the frame's last beat");
}

TEST(FailingRunExitsOne, DuplicatedBeat) {
  // The copy pushes every later beat one place on: the frame's last place has no endofpacket, and its real last
  // beat comes after the frame.
  expectFailure(faultRun("duplicate", 150), "2 protocol violation(s) (first: cycle ");
  expectFailure(faultRun("duplicate", 150), "disp_monitor: missing endofpacket");
}

TEST(FailingRunExitsOne, DroppedBeat) {
  expectFailure(faultRun("drop", 150), "scoreboard: 1 expected pixel(s) never came out");
}

TEST(FailingRunExitsOne, Watchdog) { expectFailure(faultRun("stall", 150), "watchdog: no beat moved"); }

// Faults on the pixel inputs: the input monitor names the rule (and the DUT its code), or the watchdog fires.
TEST(FailingRunExitsOne, LeftInputStartOfPacketInsideAFrame) {
  const tooltest::ToolRun r = faultRun("set-sop", 150, "left");
  expectFailure(r, "left_monitor: startofpacket inside a frame");
  EXPECT_NE(r.err.find("DUT status_error, code 2"), std::string::npos) << r.err;
}

TEST(FailingRunExitsOne, RightInputDroppedPixel) {
  expectFailure(faultRun("drop", 150, "right"), "right_monitor: endofpacket before the frame's last beat");
}

TEST(FailingRunExitsOne, LeftInputStalled) { expectFailure(faultRun("stall", 150, "left"), "watchdog: no beat moved"); }

TEST(FailingRunExitsOne, UsageErrorExitsTwo) {
  EXPECT_EQ(faultRun("no-such-fault", 0).status, 2);
  EXPECT_EQ(faultRun("drop", 0, "middle").status, 2);
  EXPECT_EQ(faultRun("validity", 0, "left").status, 2);  // a pixel input has no validity flag
}

}  // namespace
