// PixelSource: drives one Avalon-ST pixel input of the DUT with a sequence of frames in raster order, as a
// camera interface would. With gap_probability > 0 it idles (valid low) for a random cycle between beats,
// seeded, so left and right sources gap independently. It never drops valid before a beat has moved, except under
// reset, which it obeys like the camera interface it stands for: valid low, and a frame cut by the reset is
// abandoned (the testbench then restarts every source at a common frame, see restartAt()).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <systemc>

#include "avalon_st.hpp"
#include "clocked_block.hpp"
#include "port_view.hpp"

namespace tb {

struct SourceFrame {
  const std::uint8_t* pixels = nullptr;  // width x height, row-major
  int width = 0;
  int height = 0;
};

// Where a source takes its frames from: frame(i) stays readable until the source has moved past frame i. count()
// is fixed: the source reads it once, when it is built.
class SourceFrames {
 public:
  virtual ~SourceFrames() = default;
  virtual std::size_t count() const = 0;
  virtual SourceFrame frame(std::size_t i) const = 0;
};

class PixelSource final : public rtl::ClockedBlock {
 public:
  // The ports it reads at every edge (its own outputs too) read the signals' values directly (rtl::ViewIn/ViewOut).
  sc_core::sc_in<bool> clk{"clk"};
  rtl::ViewIn<bool> reset{"reset"};
  rtl::AvalonSt<std::uint8_t, rtl::ViewOut, rtl::ViewIn> out{""};  // data, valid, ready, sop, eop
  sc_core::sc_out<std::uint16_t> cfg_width{"cfg_width"};
  sc_core::sc_out<std::uint16_t> cfg_height{"cfg_height"};

  PixelSource(sc_core::sc_module_name name, const SourceFrames& frames, double gap_probability, std::uint64_t seed);
  void tick() override;  // one rising edge of clk (own process, or the testbench's, see rtl::ClockedBlock)

  bool finished() const { return frame_ >= frame_count_; }
  // The frame being streamed and its next pixel.
  std::size_t frame() const { return frame_; }
  long long pixel() const { return index_; }
  // The first frame not yet begun: the current one if none of its beats has moved, else the next.
  std::size_t nextWholeFrame() const { return index_ > 0 ? frame_ + 1 : frame_; }
  // Continue with frame f from its first beat (called between simulation steps, while reset is asserted).
  void restartAt(std::size_t f) {
    frame_ = f;
    index_ = 0;
    current_ = SourceFrame{};
  }

 private:
  void present();

  const SourceFrame& current();

  const SourceFrames& frames_;
  std::size_t frame_count_;  // frames_.count()
  std::size_t frame_ = 0;
  SourceFrame current_;  // frames_.frame(frame_), fetched when the source begins it
  long long index_ = 0;  // next pixel of the current frame
  double gap_probability_;
  std::mt19937_64 rng_;
};

}  // namespace tb
