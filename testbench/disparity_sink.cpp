#include "disparity_sink.hpp"

namespace tb {

DisparitySink::DisparitySink(sc_core::sc_module_name name, double stall_probability, std::uint64_t seed)
    : ClockedBlock(name, clk), stall_probability_(stall_probability), rng_(seed) {
  // Without stalls ready is simply held high: no clocked process at all (one less per simulated cycle).
  if (!stalls()) clockedByParent();
}

void DisparitySink::start_of_simulation() { ready.write(stall_probability_ <= 0.0); }

void DisparitySink::tick() {
  const bool stall = stall_probability_ > 0.0 &&
                     std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < stall_probability_;
  ready.write(!stall);
}

}  // namespace tb
