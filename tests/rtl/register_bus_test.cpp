// RegisterBus (rtl_model/register_bus.hpp) in a simulation: a writer and a reader clocked from one process, in
// either order, see exactly what an sc_signal would show them (the reader at edge t reads what the writer wrote
// at edge t - 1, and the elaboration-time value at the first edge); and each misuse the bus cannot serve is
// refused with a message instead of silently behaving unlike a signal.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "block_harness.hpp"
#include "clocked_block.hpp"
#include "register_bus.hpp"

namespace {

class Counter : public rtl::ClockedBlock {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_out<int> out{"out"};
  explicit Counter(sc_core::sc_module_name name) : ClockedBlock(name, clk) {}
  void tick() override { out.write(++edges_ * 10); }

 private:
  int edges_ = 0;
};

class Reader : public rtl::ClockedBlock {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  sc_core::sc_in<int> in{"in"};
  std::vector<int> seen;
  explicit Reader(sc_core::sc_module_name name) : ClockedBlock(name, clk) {}
  void tick() override { seen.push_back(in.read()); }
};

// Counter -> bus -> Reader, both clocked from this module's one process, then the bus committed (as StereoTop).
class Pair : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk{"clk"};
  Pair(sc_core::sc_module_name name, bool reader_first, bool attach = true)
      : sc_module(name), reader_first_(reader_first) {
    counter.clk(clk);
    reader.clk(clk);
    counter.out(bus);
    reader.in(bus);
    counter.clockedByParent();
    reader.clockedByParent();
    if (attach) bus.committedBy(domain_);
    bus.write(7);  // the initial value, before the simulation starts
    SC_HAS_PROCESS(Pair);
    SC_METHOD(tick);
    sensitive << clk.pos();
    dont_initialize();
  }
  Counter counter{"counter"};
  Reader reader{"reader"};
  rtl::RegisterBus<int> bus{"bus"};

 private:
  void start_of_simulation() override { domain_.start(); }
  void tick() {
    if (reader_first_) {
      reader.tick();
      counter.tick();
    } else {
      counter.tick();
      reader.tick();
    }
    domain_.commit();
  }
  rtl::BusDomain domain_;
  bool reader_first_;
};

void expectSignalTiming(bool reader_first) {
  sc_core::sc_clock clk("clk", harness::period());
  Pair pair("pair", reader_first);
  pair.clk(clk);
  sc_core::sc_start(5 * harness::period());
  // Edge 0 sees the initial value, edge t the counter's write of edge t - 1, whichever ticked first.
  EXPECT_EQ(pair.reader.seen, (std::vector<int>{7, 10, 20, 30, 40}));
  EXPECT_EQ(pair.bus.read(), 50);
}

TEST(RegisterBusTiming, ReaderAfterWriterStillSeesTheValueBeforeTheEdge) { expectSignalTiming(false); }
TEST(RegisterBusTiming, ReaderBeforeWriterSeesTheSame) { expectSignalTiming(true); }

// A process that waits on the bus would never wake: the bus has no events, and asking for one is an error.
class Waiter : public sc_core::sc_module {
 public:
  sc_core::sc_in<int> in{"in"};
  explicit Waiter(sc_core::sc_module_name name) : sc_module(name) {
    SC_HAS_PROCESS(Waiter);
    SC_METHOD(wake);
    sensitive << in;
  }

 private:
  void wake() {}
};

TEST(RegisterBusChecks, AProcessSensitiveToTheBusIsRefused) {
  rtl::RegisterBus<int> bus("bus");
  Waiter waiter("waiter");
  waiter.in(bus);
  try {
    sc_core::sc_start(harness::period());
    FAIL() << "elaboration accepted a process sensitive to a register bus";
  } catch (const sc_core::sc_report& r) {
    EXPECT_NE(std::string(r.what()).find("bus: a register bus has no events"), std::string::npos) << r.what();
  }
}

TEST(RegisterBusChecks, AWriteDuringTheSimulationWithoutADomainIsRefused) {
  sc_core::sc_clock clk("clk", harness::period());
  Pair pair("pair", false, /*attach=*/false);
  pair.clk(clk);
  try {
    sc_core::sc_start(2 * harness::period());
    FAIL() << "a bus with no domain took a write during the simulation";
  } catch (const sc_core::sc_report& r) {
    EXPECT_NE(std::string(r.what()).find("pair.bus: written with no started BusDomain"), std::string::npos)
        << r.what();
  }
}

}  // namespace
