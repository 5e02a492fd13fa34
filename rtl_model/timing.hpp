// Cycle formulas of the elaborated pipeline, built from each block's latency. The tests measure every one.
//
// Definitions (cycles are rising clock edges; "accepted" = the edge at which a beat moves, rule 1 of stream.hpp):
// - latency: from the edge at which the input pixel completing an output's window is accepted to the edge at which
//   that output beat is accepted by the sink, with no input gaps and no output stalls. With P < D a pixel also
//   waits behind the pixels ahead of it in the input FIFO (full in steady state) and its own D / P - 1 later slots.
// - cycles per frame: from the frame's first input pixel accepted to its last output pixel accepted, for one frame
//   on an idle pipeline with no input gaps and no output stalls: the controller issues D / P slots per pixel without
//   a break, then r W + r flush slots; the last of them reaches the sink a datapath latency later, less the input
//   FIFO's cycle it never passed through.
// - steady-state cycles per frame: the distance between consecutive frames' last output pixels when frames of the
//   same size follow back to back with no gaps: D / P slots per pixel, one slot per cycle.
#pragma once

#include "stereo/config.hpp"

namespace rtl {

struct Timing {
  // Sum of the block latencies along the datapath: FrameController + LineBuffer + SadArray + WtaTree +
  // DisparityOutput (the last one ends at the sink's acceptance edge), and in the OpenCV mode PrefilterXSobel +
  // UniquenessChecker + SubpixelUnit; + CensusTransform, SgmAggregation, LrCheck, MedianFilter, HoleFill when on. The
  // latency when P = D.
  static int pipelineLatency(const stereo::PipelineConfig& config);
  // pipelineLatency + (input FIFO depth + 1 [+ prefilter FIFO depth - 1]) (D / P - 1).
  static int latencyCycles(const stereo::PipelineConfig& config);
  // Output FIFO depth: enough credits for a full pipeline at one pixel per cycle (pipelineLatency), plus
  // kOutputFifoMargin entries.
  static int outputFifoDepth(const stereo::PipelineConfig& config);
  // The output FIFO's entries beyond the pipeline latency: a margin chosen with the design, not derived.
  static constexpr int kOutputFifoMargin = 4;
  // Per pixel: D / P slots; per frame: W x H pixels; with delayed output (either mode's left-right check, the median
  // or the hole fill, whose flush runs on slots of its own) + windowLag, less the OpenCV prefilter's W + 1 (the
  // next frame fills its lines meanwhile).
  static long long steadyStateCyclesPerFrame(const stereo::PipelineConfig& config, int width, int height);
  static long long cyclesPerFrame(const stereo::PipelineConfig& config, int width, int height);
  // Input pixels between a frame's start and its first output: R W + R, R = r (+ c / 2 with census), + W + 1 for the
  // OpenCV mode's prefilter, + D - 1 with the left-right check, + W + 1 with the median.
  static long long windowLag(const stereo::PipelineConfig& config, int width);
};

}  // namespace rtl
