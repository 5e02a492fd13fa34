// HoleFill: the hole fill (PipelineConfig sad.hole_fill, defined at stereo::SadConfig), the last block before
// DisparityOutput (after LrCheck and MedianFilter when they are on).
//
// On the FPGA: one line of output disparities in M4K (max_width words of disparityBits + 1 bits: disparity and
// valid flag), addressed by the stream column as MedianFilter's lines are, so the word read for a pixel is the
// output of the pixel above it (written W stream positions earlier); the previous output pixel's disparity and
// valid flag in a register; a saturating counter of the output pixels outside the valid region V since the last
// one inside it (0 .. m + 1, m = margin()); a flag set by the frame's first pixel in V.
// It acts on the beats that carry an output pixel (slot.emit), in stream order, reading the pixel's validity as
// DisparityOutput does (with delayed output: inside V, from work, and pixel_valid):
//   - a pixel in V that is valid leaves as it is; one the check rejected takes the previous output pixel when
//     that one is valid (its left neighbour: the first pixel of V in a row follows the left margin, never valid);
//   - a pixel outside V at most m pixels after a pixel in V (the right margin of a row of V) likewise;
//   - any other pixel outside V (left margin, top and bottom rows) takes the pixel above when the frame has had a
//     pixel in V and that one is valid: only the bottom rows' columns >= D - 1 + m have one; else it is invalid.
// A filled pixel leaves with out_invalid low, emit_from_work and pixel_valid high, so DisparityOutput keeps it.
// The design runs with delayed output (PipelineConfig::delayedOutput()), so a frame's last pixels reach this block
// on flush slots of their own, each with its stream column; it adds no lag in pixels.
// Ports: in (the beat of each pixel from the MedianFilter, the LrCheck or the WtaTree), out (the same beat, filled).
// Latency: 2 cycles (the beat registered with the registered M4K read of its column; the choice into the output
// register).
// Cost: max_width x (disparityBits + 1) bits of block RAM; the stage-1 register (slot control bits, column,
// disparity, valid); the previous pixel's disparityBits + 1 bits; the counter of bitsFor(m + 1) bits and its
// comparator with m, the frame flag; a 3:1 choice of disparityBits + 1 bits into the output register with the
// slot (estimate()).
#pragma once

#include <cstdint>

#include <systemc>

#include "clocked_block.hpp"
#include "m4k_ram.hpp"
#include "port_view.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"

namespace rtl {

class HoleFill : public ClockedBlock {
 public:
  static constexpr int kLatency = 2;

  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  ViewIn<WinnerBeat> in{"in"};
  ViewOut<WinnerBeat> out{"out"};

  HoleFill(sc_core::sc_module_name name, const stereo::PipelineConfig& config);
  void tick() override;  // one rising edge of clk (see ClockedBlock)

  MemoryFootprint footprint() const;
  Resources estimate() const;
  void trace(sc_core::sc_trace_file* tf) const;
  // Output pixels this block made valid since reset (a test's count; no hardware).
  long long filled() const { return filled_; }

 private:
  using Cell = DisparityCell;
  const stereo::PipelineConfig config_;
  const int margin_;
  M4kRam ram_;  // words: one Cell per column (the row above)
  WinnerBeat stage1_;
  bool stage1_event_ = false;
  Cell previous_;
  int outside_run_ = 0;
  bool frame_has_region_ = false;
  WinnerBeat out_;
  long long filled_ = 0;
};

}  // namespace rtl
