// StereoTop: the whole SAD pipeline as it would sit on the Cyclone II, wired from its blocks:
//
//   left/right Avalon-ST -> FrameController -slot-> LineBuffer (left)  -column-> SadArray -costs-> WtaTree
//                                                 \-> LineBuffer (right) -column-/                     |
//   disparity Avalon-ST <- DisparityOutput <-winner------------------------------------------------------/
//                              \-credit_return-> FrameController
//
// In the OpenCV mode (stereo::Mode::kOpenCvBm) a PrefilterXSobel sits on each input before the FrameController,
// the SAD datapath runs on the prefiltered pixels, and the winner goes on through the UniquenessChecker (with the
// CostVectorStore beside the tree and the TextureAccumulator beside the SadArray) and the SubpixelUnit before
// DisparityOutput, which then carries cv::StereoBM's CV_16S code (4 fractional bits) on disp_data. With
// disp12MaxDiff >= 0 the BmLrCheck follows the SubpixelUnit:
//   UniquenessChecker -checked-> SubpixelUnit -coded-> BmLrCheck -bm_lr_checked-> DisparityOutput
//
// With census cost a CensusTransform per image sits between the controller and its LineBuffer, and the line buffers
// and the SadArray carry census vectors (Hamming lanes); the left-right check (LrCheck, beside the tree on the
// costs bus and after it on the winner) and the 3 x 3 median (MedianFilter) sit between the WtaTree and
// DisparityOutput:
//   FrameController -slot-> CensusTransform (left, right) -census-> LineBuffer -census columns-> SadArray
//   WtaTree -winner-> LrCheck -checked-> MedianFilter -filtered-> HoleFill -filled-> DisparityOutput
// (HoleFill, the last of them, with the hole fill on, whatever the cost).
// With aggregation sgm an SgmAggregation (one SgmPathUnit per path) sits between the SadArray and the WtaTree; the
// tree and the check read its bus of path sums S instead of the window costs:
//   SadArray -costs-> SgmAggregation -aggregated-> WtaTree (and LrCheck)
// In SAD mode with none of them the design is the one drawn above.
//
// Structural parameters (mode, window, disparities, parallel units, maximum line width) come from one validated
// stereo::PipelineConfig, fixed at elaboration. Timing formulas: timing.hpp; block latencies in each header.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <systemc>

#include "bm_lr_check.hpp"
#include "census_transform.hpp"
#include "cost_vector_store.hpp"
#include "lr_check.hpp"
#include "median_filter.hpp"
#include "prefilter_xsobel.hpp"
#include "register_bus.hpp"
#include "sgm_aggregation.hpp"
#include "subpixel_unit.hpp"
#include "texture_accumulator.hpp"
#include "uniqueness_checker.hpp"

#include "avalon_st.hpp"
#include "clocked_block.hpp"
#include "disparity_output.hpp"
#include "frame_controller.hpp"
#include "hole_fill.hpp"
#include "line_buffer.hpp"
#include "m4k_ram.hpp"
#include "resources.hpp"
#include "sad_array.hpp"
#include "stereo/config.hpp"
#include "stream.hpp"
#include "wta_tree.hpp"

namespace rtl {

// Storage the elaborated design occupies.
struct Footprint {
  MemoryFootprint line_buffers;  // block RAM
  long long register_bits = 0;   // window registers, SAD unit state, tree and FIFO registers
  int sad_units = 0;
  int comparator_nodes = 0;
  ResourceEstimate resources;    // StereoTop::estimate(), carried along so a finished run can report it
};

// A ClockedBlock itself: alone it clocks its blocks from a process of its own; a testbench may instead call its
// tick() from a process (or a clock) that ticks other blocks too (clockedByParent()).
class StereoTop : public ClockedBlock {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_in<bool> reset{"reset"};
  StreamIn<std::uint8_t> left{"left_"};    // left_data, left_valid, left_ready, left_sop, left_eop
  StreamIn<std::uint8_t> right{"right_"};
  sc_core::sc_in<std::uint16_t> cfg_width{"cfg_width"};
  sc_core::sc_in<std::uint16_t> cfg_height{"cfg_height"};
  DisparityOut disp{"disp_"};               // disp_data, disp_invalid, disp_valid, disp_ready, disp_sop, disp_eop
  sc_core::sc_out<bool> status_error{"status_error"};
  sc_core::sc_out<std::uint8_t> status_code{"status_code"};

  // Validates config (stereo::ConfigError) before anything is built.
  StereoTop(sc_core::sc_module_name name, const stereo::PipelineConfig& config);

  const stereo::PipelineConfig& config() const { return config_; }
  Footprint footprint() const;
  // Estimated Cyclone II resources, block by block, each block from its own elaborated parameters
  // (resources.hpp states the formulas' assumptions).
  ResourceEstimate estimate() const;
  // Adds the ports, the internal buses and each block's key registers to a trace file.
  void trace(sc_core::sc_trace_file* tf) const;
  // One rising edge of clk: every block's tick() in reverse pipeline order, then the register buses' commit.
  void tick() override;

 private:
  static const stereo::PipelineConfig& validated(const stereo::PipelineConfig& config);
  // Elaboration, in the order the constructor takes it: the FrameController on the inputs (through the prefilters in
  // the OpenCV mode); the line buffers on the slot bus (with the census transforms); the SadArray and WtaTree on the
  // column and cost buses; the OpenCV mode's texture, store, uniqueness and sub-pixel blocks; the left-right check
  // and the median after the tree (returns the bus the last of them drives: the winner bus without them); the
  // DisparityOutput on that bus and the disparity port; the one clocked process.
  void bindController();
  void bindLineBuffers();
  void bindCostsAndWinner();
  void bindOpenCvStages();
  sc_core::sc_signal_inout_if<WinnerBeat>& bindMatchingStages();
  void bindOutput(sc_core::sc_signal_inout_if<WinnerBeat>& winner);
  void clockFromOneProcess();  // the blocks and buses, clocked by tick()
  // The cost bus the tree and the check read: the SadArray's, or with SGM the aggregation's path sums.
  RegisterBus<CostBeat>& matchedCosts();
  // The design's clocked blocks, which this module clocks from its one process, tick().
  std::vector<ClockedBlock*> clockedBlocks();
  // Every register bus of the elaborated design.
  std::vector<RegisterBusBase*> registerBuses();
  void start_of_simulation() override { buses_.start(); }
  void combineUpstreamErrors();
  // Bits of disp_data's value: the disparity, or the CV_16S code in the OpenCV mode.
  int outputDataBits() const;

  stereo::PipelineConfig config_;
  bool delayed_ = false;    // the check, the median or the hole fill is present
  bool census_on_ = false;  // the census transforms are present

 public:
  // The pixel stream between a prefilter and the FrameController.
  struct PixelStream {
    explicit PixelStream(const std::string& prefix);
    StreamWires<std::uint8_t> pixels;  // prefix_data, prefix_valid, ...
    sc_core::sc_signal<std::uint16_t> cfg_width, cfg_height;
    sc_core::sc_signal<bool> error;
  };
  // The OpenCV mode's blocks and buses; absent in SAD mode.
  struct OpenCvBlocks {
    explicit OpenCvBlocks(const stereo::PipelineConfig& config);
    PrefilterXSobel left_prefilter, right_prefilter;
    TextureAccumulator texture;
    CostVectorStore store;
    UniquenessChecker checker;
    SubpixelUnit subpixel;
    PixelStream left, right;
    RegisterBus<TextureBeat> texture_bus{"texture_bus"};
    RegisterBus<PixelCostsBeat> pixel_costs{"pixel_costs"};
    RegisterBus<CheckedBeat> checked{"checked"};
    RegisterBus<WinnerBeat> coded{"coded"};
  };
  std::unique_ptr<OpenCvBlocks> opencv;  // set in the OpenCV mode
  // The OpenCV mode's left-right check (disp12MaxDiff >= 0) and the bus it drives.
  struct BmLrBlocks {
    explicit BmLrBlocks(const stereo::PipelineConfig& config);
    BmLrCheck check;
    RegisterBus<WinnerBeat> checked{"bm_lr_checked"};
  };
  std::unique_ptr<BmLrBlocks> bm_lr;  // set in the OpenCV mode with disp12MaxDiff >= 0

  // Census cost: the two transforms and their buses (to the line buffers, and the line buffers' census columns).
  struct CensusBlocks {
    explicit CensusBlocks(const stereo::PipelineConfig& config);
    CensusTransform left_census, right_census;
    RegisterBus<CensusBeat> left_vectors{"left_vectors"};
    RegisterBus<CensusBeat> right_vectors{"right_vectors"};
    RegisterBus<CensusColumnBeat> left_columns{"left_census_columns"};
    RegisterBus<CensusColumnBeat> right_columns{"right_census_columns"};
  };
  std::unique_ptr<CensusBlocks> census;  // set with census cost
  // The left-right check and the median, each with the bus it drives.
  struct LrBlocks {
    explicit LrBlocks(const stereo::PipelineConfig& config);
    LrCheck check;
    RegisterBus<WinnerBeat> checked{"lr_checked"};
  };
  struct MedianBlocks {
    explicit MedianBlocks(const stereo::PipelineConfig& config);
    MedianFilter filter;
    RegisterBus<WinnerBeat> filtered{"median_filtered"};
  };
  // SGM aggregation: the block and the bus of path sums it drives (to the tree and the check).
  struct SgmBlocks {
    explicit SgmBlocks(const stereo::PipelineConfig& config);
    SgmAggregation aggregation;
    RegisterBus<CostBeat> aggregated{"sgm_aggregated"};
  };
  std::unique_ptr<SgmBlocks> sgm;        // set with aggregation sgm
  std::unique_ptr<LrBlocks> lr;          // set with the left-right check
  std::unique_ptr<MedianBlocks> median;  // set with the median
  // The hole fill, last before the output, and the bus it drives.
  struct FillBlocks {
    explicit FillBlocks(const stereo::PipelineConfig& config);
    HoleFill fill;
    RegisterBus<WinnerBeat> filled{"hole_filled"};
  };
  std::unique_ptr<FillBlocks> fill;      // set with the hole fill

  FrameController controller;
  LineBuffer left_lines;
  LineBuffer right_lines;
  SadArray sad_array;
  WtaTree wta;
  DisparityOutput output;

 private:
  // The internal buses between blocks this module clocks: register buses, loaded by buses_ at the end of tick()
  // (register_bus.hpp). The prefilters' outputs stay signals: an OR gate process watches their error flags.
  BusDomain buses_;
  RegisterBus<Slot> slot_{"slot"};
  RegisterBus<ColumnBeat> left_column_{"left_column"};
  RegisterBus<ColumnBeat> right_column_{"right_column"};
  RegisterBus<CostBeat> costs_{"costs"};
  RegisterBus<WinnerBeat> winner_{"winner"};
  RegisterBus<bool> credit_return_{"credit_return"};
  RegisterBus<bool> output_overflow_{"output_overflow"};
  sc_core::sc_signal<bool> upstream_error_{"upstream_error"};
  sc_core::sc_signal<bool> no_error_{"no_error"};
};

}  // namespace rtl
