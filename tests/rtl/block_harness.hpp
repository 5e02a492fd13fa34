// Drives one block alone: a Driver writes a scripted value at each rising edge (edge i writes script[i], which
// the block samples at edge i + 1) and a Recorder samples a signal at each edge. A block of latency K then shows
// the answer to script[i] at recorded[i + 1 + K].
#pragma once

#include <vector>

#include <systemc>

namespace harness {

template <typename T>
class Driver : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_out<T> out{"out"};
  Driver(sc_core::sc_module_name name, std::vector<T> script) : sc_module(name), script_(std::move(script)) {
    SC_HAS_PROCESS(Driver);
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }

 private:
  void tick() {
    out.write(edge_ < script_.size() ? script_[edge_] : T{});
    ++edge_;
  }
  std::vector<T> script_;
  std::size_t edge_ = 0;
};

template <typename T>
class Recorder : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_in<T> in{"in"};
  std::vector<T> recorded;
  explicit Recorder(sc_core::sc_module_name name) : sc_module(name) {
    SC_HAS_PROCESS(Recorder);
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }

 private:
  void tick() { recorded.push_back(in.read()); }
};

inline sc_core::sc_time period() { return sc_core::sc_time(10, sc_core::SC_NS); }

}  // namespace harness
