// Scoreboard: the expected output of every frame (the golden model's map, computed before the run) against the
// disparity beats the output monitor sees, in order. It fails on a wrong beat (value or validity), and the run
// fails when beats are missing at the end or extra beats arrive (the monitor reports those). It also keeps the
// DUT's output as maps for the report and the cycle of every beat for the timing figures.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "stereo/disparity_map.hpp"

namespace tb {

struct Mismatch {
  int frame;
  int x, y;
  int expected, got;            // disparity, -1 = invalid
  long long cycle;              // the edge at which the beat moved
};

class Scoreboard {
 public:
  explicit Scoreboard(const std::vector<stereo::DisparityMap>& expected);

  void onOutput(long long cycle, int frame, long long index, std::uint16_t data, bool invalid);
  // A reset cut frame f: its beats still to come are no longer expected (those received were checked).
  void abandon(int frame);

  bool complete() const { return received_ == total_; }
  bool abandoned(int frame) const { return abandoned_[static_cast<std::size_t>(frame)]; }
  long long received() const { return received_; }
  long long expectedBeats() const { return total_; }
  long long valueMismatches() const { return value_mismatches_; }
  long long validityMismatches() const { return validity_mismatches_; }
  // Beats flagged invalid whose disp_data is not 0 (stream.hpp, rule 7).
  long long dirtyInvalidBeats() const { return dirty_invalid_; }
  long long firstDirtyInvalidCycle() const { return first_dirty_cycle_; }
  const std::vector<Mismatch>& firstMismatches() const { return first_; }
  // The DUT's output of frame f (frac_bits 0).
  const stereo::DisparityMap& output(int f) const { return outputs_[static_cast<std::size_t>(f)]; }
  // Cycle at which output beat `index` of frame f moved (-1 if it never did).
  const std::vector<long long>& outputCycles(int f) const { return cycles_[static_cast<std::size_t>(f)]; }

 private:
  // Frame f's maps for the per-beat work, by beat index: the expected ones (continuous) and the outputs_ and
  // cycles_ entries.
  struct FrameMaps {
    cv::Mat1s expected_value;
    cv::Mat1b expected_valid;
    int width = 0;
    short* value = nullptr;
    std::uint8_t* valid = nullptr;
    long long* cycles = nullptr;
  };

  const std::vector<stereo::DisparityMap>& expected_;
  std::vector<stereo::DisparityMap> outputs_;
  std::vector<std::vector<long long>> cycles_;
  std::vector<bool> abandoned_;
  std::vector<long long> received_per_frame_;
  long long total_ = 0;
  long long received_ = 0;
  long long value_mismatches_ = 0;
  long long validity_mismatches_ = 0;
  long long dirty_invalid_ = 0;
  long long first_dirty_cycle_ = -1;
  std::vector<Mismatch> first_;
  std::vector<FrameMaps> maps_;
};

}  // namespace tb
