// PrefilterXSobel: cv::StereoBM's XSOBEL prefilter as a streaming block in front of the FrameController (OpenCV
// mode only), one per image.
//
// On the FPGA: a 3-line buffer in M4K (max_width words of 3 pixels; row y lives in lane y mod 3, the row count
// running on across frames), a 3 x 3 window register and the Sobel-x adder tree with clip:
//   v = (P[y-1][x+1] - P[y-1][x-1]) + 2 (P[y][x+1] - P[y][x-1]) + (P[y+1][x+1] - P[y+1][x-1])
//   out = clamp(v, -cap, cap) + cap, in [0, 2 cap]
// with OpenCV's borders: columns 0 and W-1 are cap; row -1 reads row 1 and row H reads row H-2 (reflect-101);
// when H is odd the last row is all cap (OpenCV produces rows in pairs).
// Output pixel k is computed when input pixel k + W + 1 arrives (the window's lower right corner); after a
// frame's last pixel the remaining W + 1 outputs (the last row, read back from the line buffer) leave while the
// next frame's first row enters: the third line keeps the old frame's last two rows while the new row is written,
// and both use the same read (the flush's column is the input's). Where the next frame cannot share the read (a
// different width) or would need the output first, the input waits and the flush runs alone.
//
// Ports: in_* (Avalon-ST grey pixels with cfg_width/cfg_height sampled at startofpacket), out_* (Avalon-ST
// prefiltered pixels with the frame size held for the frame being output), status_error (a beat outside a frame).
// Latency: 2 cycles from the completing input beat to the output beat (line-buffer read, then the Sobel register
// feeding the output FIFO) plus the W + 1 pixels of lag. Cost: 3 x max_width x 8 bits of block RAM, 9 x 8 window
// register bits, 5 adders of 10-11 bits, the clip comparators, a 4-entry output FIFO.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <systemc>

#include "avalon_st.hpp"
#include "clocked_block.hpp"
#include "port_view.hpp"
#include "m4k_ram.hpp"
#include "register_fifo.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"

namespace rtl {

class PrefilterXSobel : public ClockedBlock {
 public:
  static constexpr int kLatency = 2;
  static constexpr int kFifoDepth = 4;

  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  StreamIn<std::uint8_t> in{"in_"};  // in_data, in_valid, in_ready, in_sop, in_eop
  ViewIn<std::uint16_t> in_cfg_width{"in_cfg_width"};
  ViewIn<std::uint16_t> in_cfg_height{"in_cfg_height"};
  StreamOut<std::uint8_t> out{"out_"};
  ViewOut<std::uint16_t> out_cfg_width{"out_cfg_width"};
  ViewOut<std::uint16_t> out_cfg_height{"out_cfg_height"};
  ViewOut<bool> status_error{"status_error"};

  PrefilterXSobel(sc_core::sc_module_name name, const stereo::PipelineConfig& config);
  void tick() override;  // one rising edge of clk (see ClockedBlock)

  // Three lanes of max_width x 8 bits, one M4K memory each.
  MemoryFootprint footprint() const;
  // Estimated Cyclone II cost (resources.hpp): the lanes, window, Sobel adders, clip, FIFO and counters.
  Resources estimate() const;
  void trace(sc_core::sc_trace_file* tf) const;

 private:
  struct OutPixel {
    std::uint8_t value = 0;
    bool sop = false, eop = false;
    std::uint16_t width = 0, height = 0;
  };
  // What a slot hands to stage 2: the window column to form (from the words read at `column`) and the output.
  struct Step {
    bool shift = false;
    int lane_top = -1, lane_mid = -1;  // lanes of the column's upper two rows (-1: the arriving pixel)
    bool reflect = false;              // virtual row H: rows H-2, H-1, H-2 (lane_top, lane_mid, lane_top)
    std::uint8_t px = 0;               // the arriving pixel (the column's bottom row)
    bool output = false;
    bool out_cap = false;              // the output is cap without arithmetic (border column, odd-height last row)
    OutPixel out;
  };
  struct FrameSize {
    int width = 0, height = 0;
    long long base = 0;  // rows received before its row 0: row y is in lane (base + y) mod 3
  };
  void clear();
  std::uint8_t sobel() const;
  // The output of index out_index_ of the output frame, as a step (advances the output bookkeeping).
  void issueOutput(Step& s, bool cap);
  // tick()'s steps, in order (the beat the consumer took leaves the FIFO first): stage 2 (the words read at the last edge
  // complete the window; the Sobel result enters the FIFO); stage 1 (the arriving pixel, its startofpacket
  // starting a frame; a flush output); the ports for the next edge.
  void completeWindow();
  void startFrame();
  void acceptInput(Step& s, bool flush_reads);
  void flushOutput(Step& s);
  void drivePorts();

  const stereo::PipelineConfig config_;
  const int cap_;
  std::vector<M4kRam> lanes_;
  // Input side: the frame being received and the next pixel's position.
  bool in_frame_ = false;
  FrameSize in_;
  int in_x_ = 0, in_y_ = 0;
  long long row_count_ = 0;
  // Output side: the frame being output, the next output's index, and the frame received behind it.
  bool out_frame_ = false;
  FrameSize out_;
  long long out_index_ = 0;
  bool pending_frame_ = false;
  FrameSize pending_;
  int flush_remaining_ = 0;  // outputs of the output frame left after its last input
  // Stage-1 register and the 3 x 3 window ([column x-1, x, x+1][row y-1, y, y+1]).
  Step stage1_;
  std::array<std::array<int, 3>, 3> window_{};
  // Output FIFO.
  RegisterFifo<OutPixel, kFifoDepth> fifo_;
  bool error_ = false;
};

}  // namespace rtl
