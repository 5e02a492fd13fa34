#include "disparity_sink.hpp"

namespace tb {

DisparitySink::DisparitySink(sc_core::sc_module_name name, double stall_probability, std::uint64_t seed)
    : sc_module(name), stall_probability_(stall_probability), rng_(seed) {
  // Without stalls ready is simply held high: no process needed (one less per simulated cycle).
  if (stall_probability_ <= 0.0) return;
  SC_HAS_PROCESS(DisparitySink);
  SC_METHOD(tick);
  sensitive << clk.pos();
  dont_initialize();
}

void DisparitySink::start_of_simulation() { ready.write(stall_probability_ <= 0.0); }

void DisparitySink::tick() {
  const bool stall = stall_probability_ > 0.0 &&
                     std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < stall_probability_;
  ready.write(!stall);
}

}  // namespace tb
