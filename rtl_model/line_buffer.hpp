// LineBuffer: the window - 1 previous lines of one image, held in M4K block RAM.
//
// On the FPGA: one logical RAM of max_width words x (window - 1) pixels. At column x it reads the word holding
// rows y - w + 1 .. y - 1, appends the arriving pixel to form the image column, and writes the word back shifted
// by one row (oldest row dropped) to the same address, which the next row reads W cycles later. Read and write
// ports work on different addresses in any cycle (x and x - 1), so read-during-write never arises.
//
// Ports: slot_in (the controller's slot: pixel, column address), column_out (the w-pixel column with the slot).
// Latency: 2 cycles (address/pixel register, then the registered M4K read feeding the column register). A slot
// without a new pixel passes through with the previous column held.
// Cost: max_width x (w - 1) x 8 bits of block RAM (see footprint()), 8 x w column register bits, a 2-deep slot
// pipeline.
// Census cost (MatchingCost::census): the same block holds census vectors instead of pixels. It then takes its
// slot and the arriving vector from its image's CensusTransform (census_in) and drives census_out; words are
// w - 1 vectors of c^2 - 1 bits (max_width x (w - 1) x (c^2 - 1) bits of block RAM, (c^2 - 1) w column register
// bits); same latency. slot_in and column_out stay bound and idle.
#pragma once

#include <systemc>

#include "clocked_block.hpp"
#include "port_view.hpp"
#include "m4k_ram.hpp"
#include "matching_cost.hpp"
#include "resources.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"

namespace rtl {

enum class Image { kLeft, kRight };

class LineBuffer : public ClockedBlock {
 public:
  static constexpr int kLatency = 2;

  sc_core::sc_in<bool> clk{"clk"};
  ViewIn<bool> reset{"reset"};
  ViewIn<Slot> slot_in{"slot_in"};
  ViewOut<ColumnBeat> column_out{"column_out"};
  // Census cost only.
  OptionalIn<CensusBeat> census_in{"census_in"};
  OptionalOut<CensusColumnBeat> census_out{"census_out"};

  LineBuffer(sc_core::sc_module_name name, const stereo::PipelineConfig& config, Image image);
  LineBuffer(sc_core::sc_module_name name, const stereo::PipelineConfig& config, Image image, MatchingCost cost);
  void tick() override;  // one rising edge of clk (see ClockedBlock)

  MemoryFootprint footprint() const;
  // Estimated cost on a Cyclone II (resources.hpp): the M4K RAM and the registers around it.
  Resources estimate() const;
  void trace(sc_core::sc_trace_file* tf) const;

 private:
  void tickCensus();

  const int window_;
  const Image image_;
  const MatchingCost cost_;
  const int element_bits_;   // 8, or c^2 - 1 with census
  const int element_bytes_;  // bytes of one element in the simulation's RAM words
  const int slot_control_bits_;  // for estimate()
  const int column_bits_;
  M4kRam ram_;
  // Stage-1 registers: the slot and its pixel, waiting for the RAM word.
  Slot stage1_slot_;
  std::uint8_t stage1_px_ = 0;
  ColumnBeat column_;  // stage-2 register (drives column_out)
  CensusVector stage1_vector_;  // census: the arriving vector (stage 1) and the column register (stage 2)
  CensusColumnBeat census_column_;
  int trace_read_address_ = 0;
  int trace_write_address_ = 0;
};

}  // namespace rtl
