#include "timing.hpp"

#include "bm_lr_check.hpp"
#include "census_transform.hpp"
#include "disparity_output.hpp"
#include "frame_controller.hpp"
#include "hole_fill.hpp"
#include "line_buffer.hpp"
#include "lr_check.hpp"
#include "median_filter.hpp"
#include "prefilter_xsobel.hpp"
#include "sad_array.hpp"
#include "sgm_aggregation.hpp"
#include "subpixel_unit.hpp"
#include "uniqueness_checker.hpp"
#include "wta_tree.hpp"

namespace rtl {

int Timing::pipelineLatency(const stereo::PipelineConfig& config) {
  const int opencv = config.openCvMode()
                         ? PrefilterXSobel::kLatency + UniquenessChecker::kLatency + SubpixelUnit::kLatency +
                               (config.bmLeftRightCheck() ? BmLrCheck::kLatency : 0)
                         : 0;
  const stereo::SadConfig& sad = config.sad;
  const int matching = (sad.census() ? CensusTransform::kLatency : 0) +
                       (sad.sgm() ? SgmAggregation::latency(config) : 0) + (sad.lrCheck() ? LrCheck::kLatency : 0) +
                       (sad.medianFilter() ? MedianFilter::kLatency : 0) + (sad.holeFill() ? HoleFill::kLatency : 0);
  return FrameController::kLatency + LineBuffer::kLatency + SadArray::kLatency + WtaTree::latency(config) +
         DisparityOutput::kLatency + opencv + matching;
}

int Timing::latencyCycles(const stereo::PipelineConfig& config) {
  // With P < D the input queues are full in steady state: a pixel waits D / P - 1 slots for each pixel ahead of
  // it (the controller's input FIFO and its own register, and in the OpenCV mode the prefilter's output FIFO,
  // which its ready rule keeps at most kFifoDepth - 1 full).
  const int queued = FrameController::kInputFifoDepth + 1 +
                     (config.openCvMode() ? PrefilterXSobel::kFifoDepth - 1 : 0);
  return pipelineLatency(config) + queued * (config.sweeps() - 1);
}

int Timing::outputFifoDepth(const stereo::PipelineConfig& config) { return pipelineLatency(config) + kOutputFifoMargin; }

long long Timing::windowLag(const stereo::PipelineConfig& config, int width) {
  // The prefilter's 3 x 3 window adds a row and a column in the OpenCV mode.
  const long long prefilter = config.openCvMode() ? width + 1 : 0;
  // Census: the margin R = r + c / 2; the left-right check D - 1 and the median W + 1 more pixels.
  const stereo::SadConfig& sad = config.sad;
  const long long delayed = config.checkLag() + (sad.medianFilter() ? width + 1LL : 0);
  return static_cast<long long>(sad.margin()) * width + sad.margin() + prefilter + delayed;
}

long long Timing::steadyStateCyclesPerFrame(const stereo::PipelineConfig& config, int width, int height) {
  // With delayed output (a check, the median or the hole fill) the controller's flush has slots of its own: windowLag more cycles per
  // frame, less the OpenCV prefilter's row and column, which the next frame's first pixels fill meanwhile.
  const bool delayed = config.delayedOutput();
  const long long prefilter = config.openCvMode() ? width + 1 : 0;
  return static_cast<long long>(config.sweeps()) * width * height +
         (delayed ? windowLag(config, width) - prefilter : 0);
}

long long Timing::cyclesPerFrame(const stereo::PipelineConfig& config, int width, int height) {
  return static_cast<long long>(config.sweeps()) * width * height + windowLag(config, width) +
         pipelineLatency(config) - 1;
}

}  // namespace rtl
