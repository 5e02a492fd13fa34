// The one source of truth for the matching definition and the pipeline's structural parameters.
// Golden model, SystemC model and testbench all read these types; every constraint is checked here,
// with a message naming the parameter, and derived widths are computed here, never retyped.
// Plain C++17, no dependencies: rtl_model/ includes it without pulling in OpenCV.
#pragma once

#include <cstdint>
#include <string>

#include "stereo/bm_config.hpp"
#include "stereo/sad_config.hpp"

namespace stereo {

// What the pipeline computes: the reference design's plain SAD on raw grey levels, or cv::StereoBM's
// algorithm (XSOBEL prefilter, texture and uniqueness checks, sub-pixel output), bit-exact with OpenCV.
enum class Mode { kSad, kOpenCvBm };

// Structural parameters of the FPGA pipeline, fixed at elaboration.
struct PipelineConfig {
  SadConfig sad;
  int parallel_units = 64;  // P: physical SAD units; must divide sad.disparities
  int max_width = 1024;     // line-buffer depth: widest line the elaborated design accepts
  Mode mode = Mode::kSad;
  // The OpenCV mode's parameters; bm.sad is not read: window and disparities are always `sad`'s (bmConfig()).
  BmConfig bm;

  BmConfig bmConfig() const {
    BmConfig b = bm;
    b.sad = sad;
    return b;
  }
  bool openCvMode() const { return mode == Mode::kOpenCvBm; }
  // The OpenCV mode's left-right check (disp12MaxDiff >= 0, the BmLrCheck block).
  bool bmLeftRightCheck() const { return openCvMode() && bm.leftRightCheck(); }
  // A left-right check of either mode: its output lags the tree's winners by D - 1 pixels (checkLag()).
  bool leftRightCheck() const { return sad.lrCheck() || bmLeftRightCheck(); }
  int checkLag() const { return leftRightCheck() ? sad.disparities - 1 : 0; }
  // Stages after the tree that delay the output and flush a frame on slots of their own (either check, the median,
  // the hole fill).
  bool delayedOutput() const { return bmLeftRightCheck() || sad.delayedOutput(); }
  // Pixels entering the SAD datapath: 8-bit grey, or prefiltered values in [0, 2 cap].
  std::uint32_t maxPixel() const { return openCvMode() ? bmConfig().maxPrefiltered() : 255u; }

  // The SAD array evaluates P disparities per cycle, so each pixel takes D / P cycles.
  int sweeps() const { return sad.disparities / parallel_units; }
  // Largest per-pixel matching cost: |L - R| <= maxPixel(), or a Hamming distance <= c^2 - 1 with census.
  std::uint32_t maxPixelCost() const { return sad.census() ? sad.maxPixelCost() : maxPixel(); }
  // Bits of one window cost (ceil(log2(maxCost + 1))), one column cost and one disparity index. With census the
  // costs are Hamming sums: w^2 (c^2 - 1) and w (c^2 - 1); with SAD w^2 maxPixel() and w maxPixel().
  int costBits() const { return bitsFor(static_cast<std::uint32_t>(sad.window) * sad.window * maxPixelCost()); }
  int columnCostBits() const { return bitsFor(static_cast<std::uint32_t>(sad.window) * maxPixelCost()); }
  // Census cost: bits of one census vector (c^2 - 1; 0 with SAD), of one per-pixel cost (a lane's output:
  // bitsFor(maxPixelCost())), and of one line-buffer word (a census vector, or a pixel of maxPixel()).
  int censusBits() const { return sad.censusBits(); }
  int pixelCostBits() const { return bitsFor(maxPixelCost()); }
  int bufferedPixelBits() const { return sad.census() ? sad.censusBits() : bitsFor(maxPixel()); }
  // Rows of grey pixels a CensusTransform block buffers: c - 1 (0 with SAD).
  int censusLineRows() const { return sad.census() ? sad.census_window - 1 : 0; }
  // SGM (sad.sgm()): bits of one path cost L_r (<= window cost max + P2) and of the path sum S the winner-take-all
  // tree compares (paths x that); without SGM aggregatedCostBits() is costBits() and sgmPathBits() 0.
  int sgmPathBits() const { return sad.sgm() ? bitsFor(sad.maxPathCost()) : 0; }
  int aggregatedCostBits() const { return sad.sgm() ? bitsFor(sad.maxAggregatedCost()) : costBits(); }
  // SGM with a row path (TL, T or TR): the narrowest frame the pipeline's row memories take, the least W with
  // (W - 1) D / P >= 3 (a column's word is written two edges after its pixel's last slot and read back by the
  // pixel W - 1 places later: docs/architecture.md); 0 otherwise. validateFrame() checks it.
  int sgmMinWidth() const {
    if ((sad.sgm() ? sad.sgm_paths & ~sgm_path::kLeft : 0u) == 0u) return 0;
    return 1 + (3 + sweeps() - 1) / sweeps();
  }
  int disparityBits() const { return bitsFor(static_cast<std::uint32_t>(sad.disparities - 1)); }
  int columnBits() const { return bitsFor(static_cast<std::uint32_t>(max_width - 1)); }
  // Register levels of the winner-take-all comparator tree over P costs: ceil(log2 P) (none for one unit).
  int wtaLevels() const { return parallel_units <= 1 ? 0 : bitsFor(static_cast<std::uint32_t>(parallel_units - 1)); }

  void validate() const;
  void validateFrame(int width, int height) const;

  // The whole configuration in one canonical form, the same in every tool's summary and report (report.json's
  // config.canonical; docs/report.md): the matching (every field that changes the output map) and then the hardware
  // that computes it (P, max width), in a fixed order.
  //   sad w9 D64 cost census c5 lr 1 median 3 P64 mw1024       (cost sad; lr off and median off when not run)
  //   sad w3 D64 cost census c5 sgm L,T p1 72 p2 288 lr 2 median off P32 mw1024   (aggregation sgm)
  //   opencv-bm w21 D64 prefilter xsobel cap 31 texture 10 uniqueness 15 lr off speckle off P16 mw1024
  // (prefilter normalized 9: the normalized response of size 9; lr N: disp12MaxDiff; speckle 100/2: window 100,
  // range 2). describeMatching() is the part before " P": what a software model (stereo_golden) computes.
  std::string describe() const;
  std::string describeMatching() const;

  static int bitsFor(std::uint32_t max_value) { return stereo::bitsFor(max_value); }
};

}  // namespace stereo
