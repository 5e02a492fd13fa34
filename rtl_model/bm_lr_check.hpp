// BmLrCheck (OpenCV mode, disp12MaxDiff = N >= 0): cv::StereoBM's left-right check, after the SubpixelUnit, from
// the left pixels' winners alone (no second matching from the right view).
//
// Votes. Each left pixel still valid after the texture and uniqueness checks votes for the right column
// x - ((v + 8) >> 4) (v its CV_16S code) with its winning cost; a right column keeps the vote of the lowest cost,
// strictly (the first vote, the smallest x, stays on ties). Since 0 <= (v + 8) >> 4 <= D - 1, pixel s votes only
// into positions s - D + 1 .. s of the stream (one position per pixel, stream.hpp's endsPixel), so the open votes
// sit in a ring of D registers V[k] = position s - k: each pixel shifts it (V[0] empty) and loads V[k] when it
// wins. After pixel s has voted no later pixel reaches position s - D + 1: its vote is final and goes to the row
// memory.
//
// Row memory: two simple-dual-port M4K RAMs, even and odd stream positions, D words each (positions mod 2D), a
// word = the final vote's code and a `voted` bit. Every position writes its word once, voted or not, so nothing
// needs clearing between rows.
//
// The check, D - 1 pixels later: pixel p (= s - D + 1) is checked when every column it reads is final. With
// j0 = v >> 4 and j1 = (v + 15) >> 4 (the floor and ceiling of the match, equal or adjacent, so one word from
// each bank) it reads positions p - j0 and p - j1; it is rejected when both disagree, a column disagreeing when
// it has a vote whose code differs from v by more than 16 N (1/16 px). A column nobody voted for does not reject.
// Votes and checks never leave a row: valid pixels lie in columns >= D - 1 + r and reach back at most D - 1.
//
// The hardware's votes come from the valid region only (where a window leaves the image the stream gives it the
// neighbouring row's pixels, not OpenCV's clamped columns); cv::StereoBM also takes votes from the r columns
// beside it (docs/opencv_compat.md says what that leaves).
//
// Ports: coded (SubpixelUnit's winner bus: code and winning cost; slot.pixel_valid = in the valid region and
// unique), checked (the winner beat of pixel p: code, slot.pixel_valid cleared when rejected; the slot's other
// fields are the input's).
// Latency: 3 cycles (vote and memory write; memory read; the check into the output register), plus D - 1
// pixels of lag (the controller's delayed output counts them, as for the sad-mode LrCheck).
// Cost: D open votes of (costBits + outputBits + 1) bits, each a registered 3:1 choice (shift, hold, load), a D:1
// select and a comparator for the vote, the (v + 8) >> 4 adder and its decoder; D - 1 left codes of
// (outputBits + 1) bits; the row memory (2 x D x (outputBits + 1) bits in M4K); the position counter and the two
// read addresses; two |code - v| > 16 N comparisons; two pipeline registers, a 32-bit rejection counter and the
// output register (estimate()).
#pragma once

#include <cstdint>
#include <vector>

#include <systemc>

#include "clocked_block.hpp"
#include "m4k_ram.hpp"
#include "port_view.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"

namespace rtl {

class BmLrCheck : public ClockedBlock {
 public:
  static constexpr int kLatency = 3;

  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  ViewIn<WinnerBeat> coded{"coded"};
  ViewOut<WinnerBeat> checked{"checked"};

  // config.bm.disp12_max_diff >= 0 (stereo::ConfigError otherwise).
  BmLrCheck(sc_core::sc_module_name name, const stereo::PipelineConfig& config);
  void tick() override;  // one rising edge of clk (see ClockedBlock)

  // The check's decision, combinational, for tests: code v against the final votes at its two columns.
  static bool rejects(int v, bool voted0, int code0, bool voted1, int code1, int max_diff);
  // The right column offset a code votes for: (v + 8) >> 4.
  static int voteOffset(int v) { return (v + 8) >> 4; }

  // Left pixels valid before the check that it made invalid, since the last reset.
  long long rejected() const { return rejected_; }
  long long registerBits() const;
  MemoryFootprint footprint() const;
  Resources estimate() const;
  void trace(sc_core::sc_trace_file* tf) const;

 private:
  struct Vote {
    std::uint32_t cost = 0;
    std::uint16_t code = 0;
    bool voted = false;
  };
  struct Left {
    std::uint16_t code = 0;
    bool valid = false;
  };
  // A pipeline stage: the slot, and for a stream position the pixel being checked and its position mod 2D.
  struct Stage {
    Slot slot;
    bool position = false;
    Left pixel;
    int at = 0;
  };
  void clear();
  Vote& open(int k) { return open_[static_cast<std::size_t>((open_head_ + k) % disparities_)]; }
  M4kRam& bank(int position) { return position % 2 == 0 ? even_ : odd_; }
  int wrap(int position) const { return position < 0 ? position + 2 * disparities_ : position; }

  const stereo::PipelineConfig config_;
  const int disparities_;
  const int groups_;
  const int max_diff_;
  std::vector<Vote> open_;  // V, a ring: V[k] at (open_head_ + k) mod D
  int open_head_ = 0;
  std::vector<Left> left_;  // the left codes' delay line, a ring of D entries
  int left_head_ = 0;
  int next_position_ = 0;   // the next stream position mod 2D
  M4kRam even_, odd_;       // the row memory's two banks
  Stage voted_, read_;      // after the vote stage, after the memory read
  int read_bank0_ = 0;      // which bank holds the word of p - j0 (the other holds p - j1 when j1 != j0)
  bool same_column_ = false;
  long long rejected_ = 0;
  WinnerBeat out_;  // output register (drives checked)
};

}  // namespace rtl
