// DisparityOutput: the output stage. Slots that carry an output pixel push it into a small FIFO (registers on
// the FPGA); the FIFO's head drives the Avalon-ST disparity port, and each beat the sink takes returns one credit
// to the FrameController, which never has more output pixels in flight than the FIFO holds — so the datapath
// never stalls and the sink's back-pressure reaches the inputs through the controller.
//
// Ports: winner (from WtaTree), disp_{data,invalid,valid,ready,sop,eop}, credit_return (to FrameController),
// overflow (to FrameController's status).
// Latency: 1 cycle (a pushed pixel is on the port at the next edge when the FIFO was empty).
// Cost: fifoDepth() x (disparityBits + 3) register bits, the FIFO pointers.
#pragma once

#include <cstdint>
#include <vector>

#include <systemc>

#include "avalon_st.hpp"
#include "clocked_block.hpp"
#include "port_view.hpp"
#include "register_fifo.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"

namespace rtl {

class DisparityOutput : public ClockedBlock {
 public:
  static constexpr int kLatency = 1;

  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  ViewIn<WinnerBeat> winner{"winner"};
  DisparityOut disp{"disp_"};  // the Avalon-ST disparity port: disp_data, disp_invalid, disp_valid, ...
  ViewOut<bool> credit_return{"credit_return"};
  ViewOut<bool> overflow{"overflow"};  // sticky: a push found the FIFO full (never expected)

  // pixel_valid_gates: with delayed output (left-right check, median) a pixel also leaves invalid when its beat's
  // slot.pixel_valid is low (rejected by the check).
  DisparityOutput(sc_core::sc_module_name name, int fifo_depth, bool pixel_valid_gates = false);
  void tick() override;  // one rising edge of clk (see ClockedBlock)

  int fifoDepth() const { return fifo_.depth(); }
  int occupancy() const { return fifo_.count(); }
  // Estimated cost on a Cyclone II for disparities of disparity_bits (the port carries them in 16 bits; the
  // upper bits are tied to 0 and cost nothing). Formula in disparity_output.cpp.
  Resources estimate(int disparity_bits) const;
  void trace(sc_core::sc_trace_file* tf) const;

 private:
  struct Pixel {
    std::uint16_t data = 0;
    bool invalid = true;
    bool sop = false;
    bool eop = false;
  };
  void drive();

  RegisterFifo<Pixel> fifo_;
  bool overflow_ = false;  // a credit bug: reported by the top as a protocol error
  bool pixel_valid_gates_ = false;
};

}  // namespace rtl
