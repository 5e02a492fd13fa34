#include "timing.hpp"

#include "disparity_output.hpp"
#include "frame_controller.hpp"
#include "line_buffer.hpp"
#include "sad_array.hpp"
#include "wta_tree.hpp"

namespace rtl {

int Timing::pipelineLatency(const stereo::PipelineConfig& config) {
  return FrameController::kLatency + LineBuffer::kLatency + SadArray::kLatency + WtaTree::latency(config) +
         DisparityOutput::kLatency;
}

int Timing::latencyCycles(const stereo::PipelineConfig& config) {
  return pipelineLatency(config) + (FrameController::kInputFifoDepth + 1) * (config.sweeps() - 1);
}

int Timing::outputFifoDepth(const stereo::PipelineConfig& config) { return pipelineLatency(config) + 4; }

long long Timing::windowLag(const stereo::PipelineConfig& config, int width) {
  return static_cast<long long>(config.sad.radius()) * width + config.sad.radius();
}

long long Timing::steadyStateCyclesPerFrame(const stereo::PipelineConfig& config, int width, int height) {
  return static_cast<long long>(config.sweeps()) * width * height;
}

long long Timing::cyclesPerFrame(const stereo::PipelineConfig& config, int width, int height) {
  return steadyStateCyclesPerFrame(config, width, height) + windowLag(config, width) + pipelineLatency(config) - 1;
}

}  // namespace rtl
