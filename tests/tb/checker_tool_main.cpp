// tb_fault_run (test-only, not installed): one small simulation with one FaultInjector fault, ending the way
// stereo_tb ends (tb::verdict: exit 1 with the failure reason on stderr).
// Usage: tb_fault_run <fault> <at-cycle> [output|left|right]: the fault on the disparity stream (the default) or on
// one pixel input. The fault names are those of `kinds` below; "none" runs clean.
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>

#include <systemc>

#include "golden/sad.hpp"
#include "report.hpp"
#include "testbench.hpp"

int sc_main(int argc, char* argv[]) {
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  using Kind = tb::OutputFault::Kind;
  const std::map<std::string, Kind> kinds{
      {"none", Kind::kNone},          {"value", Kind::kCorruptValue},   {"validity", Kind::kFlipValidity},
      {"drop", Kind::kDropBeat},      {"duplicate", Kind::kDuplicateBeat}, {"set-sop", Kind::kSetSop},
      {"clear-sop", Kind::kClearSop}, {"set-eop", Kind::kSetEop},       {"clear-eop", Kind::kClearEop},
      {"change-while-stalled", Kind::kChangeWhileStalled}, {"withdraw-while-stalled", Kind::kWithdrawWhileStalled},
      {"stall", Kind::kStallForever}};
  const std::string stream = argc == 4 ? argv[3] : "output";
  if ((argc != 3 && argc != 4) || kinds.count(argv[1]) == 0 ||
      (stream != "output" && stream != "left" && stream != "right")) {
    std::fprintf(stderr, "tb_fault_run: usage: tb_fault_run <fault> <at-cycle> [output|left|right]\n");
    return 2;
  }
  tb::SimOptions o;
  o.config.sad.window = 3;
  o.config.sad.disparities = 8;
  o.config.parallel_units = 8;
  o.config.max_width = 64;
  const Kind kind = kinds.at(argv[1]);
  const long long at_cycle = std::atoll(argv[2]);
  if (stream == "output") {
    o.output_fault = {kind, at_cycle};
    if (kind == Kind::kChangeWhileStalled || kind == Kind::kWithdrawWhileStalled) o.output_stall_probability = 0.5;
  } else {
    o.input_fault = {stream == "left" ? tb::InputFault::Side::kLeft : tb::InputFault::Side::kRight, kind, at_cycle};
  }
  // A ramp shifted by 2: every pixel has one best disparity.
  cv::Mat1b left(8, 32), right(8, 32);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 32; ++x) {
      left(y, x) = static_cast<std::uint8_t>((x * 37 + y * 11) % 251);
      right(y, x) = static_cast<std::uint8_t>(((x + 2) * 37 + y * 11) % 251);
    }
  const std::vector<tb::Frame> frames{tb::Frame{left, right, golden::computeSad(left, right, o.config.sad)}};
  try {
    const tb::SimResult r = tb::runSimulation(o, frames);
    return tb::verdict("tb_fault_run", r.failureReason());
  } catch (const std::logic_error& e) {  // a fault the stream cannot take (a validity flip on a pixel input)
    std::fprintf(stderr, "tb_fault_run: %s\n", e.what());
    return 2;
  }
}
