#include "timing.hpp"

#include "disparity_output.hpp"
#include "frame_controller.hpp"
#include "line_buffer.hpp"
#include "prefilter_xsobel.hpp"
#include "sad_array.hpp"
#include "subpixel_unit.hpp"
#include "uniqueness_checker.hpp"
#include "wta_tree.hpp"

namespace rtl {

int Timing::pipelineLatency(const stereo::PipelineConfig& config) {
  const int opencv = config.openCvMode()
                         ? PrefilterXSobel::kLatency + UniquenessChecker::kLatency + SubpixelUnit::kLatency
                         : 0;
  return FrameController::kLatency + LineBuffer::kLatency + SadArray::kLatency + WtaTree::latency(config) +
         DisparityOutput::kLatency + opencv;
}

int Timing::latencyCycles(const stereo::PipelineConfig& config) {
  // With P < D the input queues are full in steady state: a pixel waits D / P - 1 slots for each pixel ahead of
  // it (the controller's input FIFO and its own register, and in the OpenCV mode the prefilter's output FIFO,
  // which its ready rule keeps at most kFifoDepth - 1 full).
  const int queued = FrameController::kInputFifoDepth + 1 +
                     (config.openCvMode() ? PrefilterXSobel::kFifoDepth - 1 : 0);
  return pipelineLatency(config) + queued * (config.sweeps() - 1);
}

int Timing::outputFifoDepth(const stereo::PipelineConfig& config) { return pipelineLatency(config) + 4; }

long long Timing::windowLag(const stereo::PipelineConfig& config, int width) {
  // The prefilter's 3 x 3 window adds a row and a column in the OpenCV mode.
  const long long prefilter = config.openCvMode() ? width + 1 : 0;
  return static_cast<long long>(config.sad.radius()) * width + config.sad.radius() + prefilter;
}

long long Timing::steadyStateCyclesPerFrame(const stereo::PipelineConfig& config, int width, int height) {
  return static_cast<long long>(config.sweeps()) * width * height;
}

long long Timing::cyclesPerFrame(const stereo::PipelineConfig& config, int width, int height) {
  return steadyStateCyclesPerFrame(config, width, height) + windowLag(config, width) + pipelineLatency(config) - 1;
}

}  // namespace rtl
