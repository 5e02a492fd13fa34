#include "run_inputs.hpp"

#include <chrono>
#include <filesystem>

#include "frame_files.hpp"
#include "golden/opencv_bm.hpp"
#include "golden/sad.hpp"
#include "stereo/errors.hpp"
#include "stereo/image_io.hpp"

namespace tb {

RunFrames listRunFrames(const std::string& left, const std::string& right, const std::string& gt, int frames,
                        std::size_t limit) {
  RunFrames r;
  r.sequence = isFrameSequence(left) || isFrameSequence(right);
  if (r.sequence && !(isFrameSequence(left) && isFrameSequence(right)))
    throw stereo::InputError("--left and --right must both name sequences (pattern or folder) or both one image");
  if (r.sequence) {
    r.left = frameFiles(left, limit);
    r.right = frameFiles(right, limit);
    if (r.left.size() != r.right.size())
      throw stereo::InputError("--left names " + std::to_string(r.left.size()) + " frames but --right " +
                               std::to_string(r.right.size()));
    if (!gt.empty()) {
      if (!isFrameSequence(gt))
        throw stereo::InputError("--gt must name a sequence (pattern or folder) when the inputs do");
      r.gt = frameFiles(gt, r.left.size());
      if (r.gt.size() != r.left.size())
        throw stereo::InputError("--gt names " + std::to_string(r.gt.size()) + " frames but the inputs " +
                                 std::to_string(r.left.size()));
    }
    return r;
  }
  if (!gt.empty() && std::filesystem::is_directory(gt))
    throw stereo::InputError("--gt '" + gt +
                             "' is a folder: give the ground-truth file (a folder of frames goes with --left and "
                             "--right folders)");
  r.left.assign(static_cast<std::size_t>(frames), left);
  r.right.assign(static_cast<std::size_t>(frames), right);
  if (!gt.empty()) r.gt.assign(static_cast<std::size_t>(frames), gt);
  return r;
}

PairSequence::PairSequence(std::vector<std::string> left, std::vector<std::string> right,
                           const stereo::PipelineConfig& config, stereo::Progress* progress)
    : left_(std::move(left)), right_(std::move(right)), config_(config) {
  hardware_bm_ = config.bmConfig();
  hardware_bm_.speckle_window_size = 0;
  if (progress) progress->start("golden model (frame 0)", 1, "frames");
  cached_ = read(0);
  if (progress) progress->finish();
  size_ = cached_.left.size();
  config_.validateFrame(size_.width, size_.height);
}

Frame PairSequence::load(std::size_t i) {
  if (left_[i] != left_[cached_index_] || right_[i] != right_[cached_index_]) {
    cached_ = read(i);
    if (cached_.left.size() != size_)
      throw stereo::InputError("frame " + std::to_string(i) + " (" + left_[i] + ") is " +
                               std::to_string(cached_.left.cols) + "x" + std::to_string(cached_.left.rows) +
                               ", not the first frame's " + std::to_string(size_.width) + "x" +
                               std::to_string(size_.height));
  }
  cached_index_ = i;
  return cached_;
}

Frame PairSequence::read(std::size_t i) {
  Frame f;
  f.left = stereo::loadGray(left_[i]);
  f.right = stereo::loadGray(right_[i]);
  if (f.left.size() != f.right.size())
    throw stereo::InputError("left " + left_[i] + " is " + std::to_string(f.left.cols) + "x" +
                             std::to_string(f.left.rows) + " but right is " + std::to_string(f.right.cols) + "x" +
                             std::to_string(f.right.rows));
  // The scoreboard's reference is the hardware's own output: in the OpenCV mode that is cv::StereoBM's algorithm
  // before the speckle filter, a software step applied to the hardware's map afterwards, with the left-right
  // check's votes from the valid region (the hardware computes no clamped border window).
  const auto g0 = std::chrono::steady_clock::now();
  f.expected = config_.openCvMode() ? golden::computeBm(f.left, f.right, hardware_bm_, golden::BmVoters::kValidRegion)
                                    : golden::computeSad(f.left, f.right, config_.sad);
  golden_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
  return f;
}

const stereo::GroundTruth& GroundTruthFrames::at(std::size_t i) {
  if (truth_file_ != files_[i]) {
    truth_ = stereo::loadGroundTruth(files_[i], scale_);
    truth_file_ = files_[i];
    if (truth_->disparity.size() != frames_.frameSize(i))
      throw stereo::InputError("ground truth " + files_[i] + " is not the size of the images");
  }
  return *truth_;
}

}  // namespace tb
