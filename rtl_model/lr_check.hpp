// LrCheck: the left-right consistency check (PipelineConfig lr check N >= 0), between the WtaTree and the output
// (or the MedianFilter), computing the right image's disparities from the costs the SAD units already produce.
//
// Right disparities, a diagonal running winner: right column xr's disparity is the winner over d of the window
// cost at left column xr + d (lowest cost, ties to the larger d), over left columns inside the valid region. In
// stream order (one position per pixel, stream.hpp's endsPixel) the register file R[0 .. D - 1] holds, for the
// current left pixel s, R[d] = the running winner of right position s - d. The first slot of a pixel shifts it
// (R[d + 1] <- R[d], R[0] empty); each group's P costs C(s, d) then compete with R[d] (the candidate has the
// larger d, so it wins ties); after the last group R[D - 1], right position s - D + 1, has seen every candidate
// (later pixels reach only later positions) and is final. Candidates only come from valid pixels, whose
// right positions s - d lie in the same row (their columns are >= D - 1), so the stream order never mixes rows.
//
// The check: left pixel p is checked when its right disparities are final, D - 1 pixels later: a delay line
// of D - 1 left winners, and the last D final right disparities F[j] = right position p - j. p stays valid when
// F[dL] exists and |F[dL] - dL| <= N, else it is rejected (counted) and leaves invalid. The outputs follow the
// input by D - 1 more pixels: the controller's lag counts them and, with delayed output, flushes a frame's last
// pixels on slots of their own so they pass this block (timing.hpp).
//
// Alignment: the costs reach this block WtaTree::latency cycles before the winner of the same slot; the final
// right disparity of each cost slot waits in a delay line of that many registers (db + 2 bits).
//
// Ports: costs (SadArray's bus, or SgmAggregation's with SGM), winner (WtaTree), checked (the winner beat of
// pixel p: disparity, and slot.pixel_valid cleared when rejected or invalid; the slot's other fields are the
// winner beat's).
// Latency: 1 cycle (the check into the output register), plus D - 1 pixels of lag.
// Cost (costBits: aggregatedCostBits, the path sums with SGM): D running winners of (costBits + disparityBits
// + 1) bits (a 3:1 choice per bit: shift, hold, load) with P comparators and, with D / P > 1, a D / P : 1 select
// of the P compared entries; D final right disparities and D - 1 left winners of (disparityBits + 1) bits; the
// alignment delay line; a D:1 select, a subtractor and a comparator for the check; a 32-bit rejection counter;
// the output register (estimate()).
#pragma once

#include <cstdint>
#include <vector>

#include <systemc>

#include "clocked_block.hpp"
#include "port_view.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"

namespace rtl {

class LrCheck : public ClockedBlock {
 public:
  static constexpr int kLatency = 1;

  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  ViewIn<CostBeat> costs{"costs"};
  ViewIn<WinnerBeat> winner{"winner"};
  ViewOut<WinnerBeat> checked{"checked"};

  // max_difference: N >= 0.
  LrCheck(sc_core::sc_module_name name, const stereo::PipelineConfig& config, int max_difference);
  void tick() override;  // one rising edge of clk (see ClockedBlock)

  // Left pixels valid before the check that it made invalid, since the last reset.
  long long rejected() const { return rejected_; }
  long long registerBits() const;
  Resources estimate() const;
  void trace(sc_core::sc_trace_file* tf) const;

 private:
  struct Running {
    std::uint32_t cost = 0;
    std::uint16_t disparity = 0;
    bool exists = false;
  };
  struct Final {
    std::uint16_t disparity = 0;
    bool exists = false;
  };
  struct Left {
    std::uint16_t disparity = 0;
    bool valid = false;
  };
  void clear();
  Running& running(int d) { return running_[static_cast<std::size_t>((running_head_ + d) % disparities_)]; }

  const stereo::PipelineConfig config_;
  const int disparities_;
  const int parallel_units_;
  const int groups_;
  const int max_difference_;
  const int align_;  // WtaTree::latency(config)
  std::vector<Running> running_;  // R, a ring: R[d] at (running_head_ + d) mod D
  int running_head_ = 0;
  std::vector<Final> align_line_;  // the alignment delay line, a ring
  std::vector<bool> align_event_;
  int align_pos_ = 0;
  std::vector<Final> finals_;  // F, a ring: F[j] at (finals_head_ + j) mod D
  int finals_head_ = 0;
  std::vector<Left> left_;  // the left winners' delay line, a ring of D entries
  int left_head_ = 0;
  long long rejected_ = 0;
  WinnerBeat out_;  // output register (drives checked)
};

}  // namespace rtl
