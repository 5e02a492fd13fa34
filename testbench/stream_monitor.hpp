// StreamMonitor: watches one Avalon-ST interface at every rising edge and checks the transfer rules of
// rtl_model/stream.hpp against the frame sizes the testbench expects:
//  - once valid is high it stays high, with data, startofpacket and endofpacket unchanged, until the beat moves;
//  - startofpacket exactly on each frame's first beat, endofpacket exactly on its last, W x H beats a frame;
//  - no beat after the last expected frame.
// Each moved beat is handed to a callback with its cycle; violations are recorded with cycle and rule.
// `flag` is a payload bit beside data (disp_invalid on the disparity stream; tied low on the pixel inputs).
// Under reset the rules are suspended; resyncTo() makes the monitor expect a given frame's first beat next.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <systemc>

#include "avalon_st.hpp"
#include "clocked_block.hpp"
#include "port_view.hpp"

namespace tb {

struct Violation {
  long long cycle;
  std::string interface_name;
  std::string rule;
};

template <typename Data>
class StreamMonitor final : public rtl::ClockedBlock {
 public:
  using BeatCallback =
      std::function<void(long long cycle, int frame, long long index, const Data& data, bool flag)>;

  // The ports it reads at every edge read the bound signals' values directly (rtl::ViewIn).
  sc_core::sc_in<bool> clk{"clk"};
  rtl::ViewIn<bool> reset{"reset"};
  rtl::AvalonSt<Data, rtl::ViewIn, rtl::ViewIn> stream{""};  // data, valid, ready, sop, eop
  rtl::ViewIn<bool> flag{"flag"};  // the payload's flag beside data (disp_invalid; a constant 0 for pixels)

  StreamMonitor(sc_core::sc_module_name name, std::vector<long long> frame_beats, sc_core::sc_time period,
                BeatCallback on_beat, std::vector<Violation>& violations)
      : ClockedBlock(name, clk),
        frame_beats_(std::move(frame_beats)),
        period_(period),
        now_(sc_core::sc_time_stamp()),
        on_beat_(std::move(on_beat)),
        violations_(violations) {}

  bool complete() const { return frame_ >= frame_beats_.size(); }
  std::size_t frame() const { return frame_; }
  void resyncTo(std::size_t f) {
    frame_ = f;
    index_ = 0;
    pending_ = false;
  }

  // One rising edge of clk: its own process, or the testbench's (rtl::ClockedBlock).
  void tick() override {
    if (reset.read()) {
      pending_ = false;
      return;
    }
    const bool v = stream.valid.read();
    const bool r = stream.ready.read();
    const Data d = stream.data.read();
    const bool f = flag.read();
    const bool s = stream.sop.read();
    const bool e = stream.eop.read();
    if (pending_ && !(v && d == held_data_ && f == held_flag_ && s == held_sop_ && e == held_eop_))
      violate("valid dropped or data/sop/eop changed before the beat moved");
    pending_ = v && !r;
    held_data_ = d;
    held_flag_ = f;
    held_sop_ = s;
    held_eop_ = e;
    if (!(v && r)) return;
    if (complete()) {
      violate("beat after the last expected frame");
      return;
    }
    const long long last = frame_beats_[frame_] - 1;
    if (s != (index_ == 0)) violate(s ? "startofpacket inside a frame" : "missing startofpacket");
    if (e != (index_ == last)) violate(e ? "endofpacket before the frame's last beat" : "missing endofpacket");
    on_beat_(cycle(), static_cast<int>(frame_), index_, d, f);
    if (++index_ > last) {
      index_ = 0;
      ++frame_;
    }
  }

 private:
  // The edge's cycle, taken only when a beat moves or a rule breaks. now_ is the kernel's current time, the object
  // sc_time_stamp() returns a reference to: read in place, it spares a library call per edge.
  long long cycle() const { return static_cast<long long>(now_ / period_); }
  void violate(const std::string& rule) { violations_.push_back({cycle(), name(), rule}); }

  std::vector<long long> frame_beats_;
  sc_core::sc_time period_;
  const sc_core::sc_time& now_;
  BeatCallback on_beat_;
  std::vector<Violation>& violations_;
  std::size_t frame_ = 0;
  long long index_ = 0;
  bool pending_ = false;
  Data held_data_{};
  bool held_flag_ = false;
  bool held_sop_ = false;
  bool held_eop_ = false;
};

}  // namespace tb
