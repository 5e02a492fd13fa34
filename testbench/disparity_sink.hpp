// DisparitySink: the consumer of the disparity stream (a frame writer on the FPGA board). Drives ready as a
// register; with stall_probability > 0 it drops ready for random cycles (seeded back-pressure), else holds it high.
#pragma once

#include <cstdint>
#include <random>

#include <systemc>

#include "clocked_block.hpp"

namespace tb {

class DisparitySink final : public rtl::ClockedBlock {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_out<bool> ready{"ready"};

  DisparitySink(sc_core::sc_module_name name, double stall_probability, std::uint64_t seed);
  // One rising edge of clk: draws this cycle's ready (only with stalls; else ready stays high and no process runs).
  void tick() override;
  bool stalls() const { return stall_probability_ > 0.0; }

 private:
  void start_of_simulation() override;
  double stall_probability_;
  std::mt19937_64 rng_;
};

}  // namespace tb
