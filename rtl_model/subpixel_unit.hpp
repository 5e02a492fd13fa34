// SubpixelUnit (OpenCV mode): cv::StereoBM's sub-pixel interpolation and its CV_16S code, with a pipelined
// restoring divider. For a winner d strictly inside the range, with p, n the costs at d - 1 and d + 1 and m at d:
//   den = p + n - 2 m + |p - n|,  frac = den ? 256 (p - n) / den : 0  (C division: truncates toward zero)
//   code = (256 d + frac + 15) >> 4  (4 fractional bits; OpenCV rounds with + 15)
// and frac = 0 at either end of the range. Since p, n >= m, den >= 2 |p - n|, so |frac| <= 128: an 8-bit
// quotient, one bit per divider stage, on the magnitude 256 |p - n| with the sign applied after.
// Ports: checked in, winner out (slot and code; DisparityOutput puts the code on disp_data; with the left-right check
// also the winning cost, which BmLrCheck's votes compare).
// Latency: 10 cycles (operand stage, 8 divider stages, encoder). Cost: per divider stage a (costBits + 8)-bit
// subtractor and multiplexer and its remainder register; operand adders; the encoder's adder.
#pragma once

#include <array>
#include <cstdint>

#include <systemc>

#include "clocked_block.hpp"
#include "port_view.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"

namespace rtl {

class SubpixelUnit : public ClockedBlock {
 public:
  static constexpr int kQuotientBits = 8;
  static constexpr int kLatency = kQuotientBits + 2;

  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  ViewIn<CheckedBeat> checked{"checked"};
  ViewOut<WinnerBeat> winner{"winner"};

  SubpixelUnit(sc_core::sc_module_name name, const stereo::PipelineConfig& config);
  void tick() override;  // one rising edge of clk (see ClockedBlock)
  Resources estimate() const;

  // The same arithmetic, combinational, for tests.
  static int fraction(std::uint32_t prev, std::uint32_t best, std::uint32_t next);
  static std::uint16_t encode(int disparity, int frac);

 private:
  struct Stage {
    Slot slot;
    std::uint16_t disparity = 0;
    bool negative = false;
    std::uint64_t remainder = 0;  // of 256 |p - n|
    std::uint64_t divisor = 0;    // den (0: frac = 0)
    int quotient = 0;
    std::uint32_t best = 0;  // the winning cost, carried with the left-right check
  };
  const stereo::PipelineConfig config_;
  const int disparities_;
  const bool carry_cost_;  // BmLrCheck follows: the winner beat carries the winning cost
  std::array<Stage, kQuotientBits + 1> stage_{};  // [0] operands, [1..8] after quotient bits 7..0
  WinnerBeat out_;
};

}  // namespace rtl
