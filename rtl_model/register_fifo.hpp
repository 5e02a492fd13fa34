// RegisterFifo: a FIFO of `depth` entries held in registers (on the FPGA: the entries, a head pointer and a count;
// the write goes to the entry at head + count, the read port shows the entry at the head). Every block that buffers
// beats uses it: FrameController's input FIFOs, PrefilterXSobel's output FIFO, DisparityOutput's credit-bounded
// FIFO. kDepth > 0 fixes the depth at compile time (the entries in a std::array); kDepth = 0 takes it at
// construction.
// push() on a full FIFO and front()/pop() on an empty one are the caller's bugs (each block decides what a full
// FIFO means: DisparityOutput flags an overflow, the prefilter holds its input).
#pragma once

#include <array>
#include <cassert>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace rtl {

template <typename T, int kDepth = 0>
class RegisterFifo {
 public:
  RegisterFifo() : depth_(kDepth) { static_assert(kDepth > 0, "a FIFO without a compile-time depth needs one"); }
  explicit RegisterFifo(int depth) : depth_(depth) {
    static_assert(kDepth == 0, "the depth is fixed at compile time");
    entry_.resize(static_cast<std::size_t>(depth));
  }

  int depth() const { return kDepth > 0 ? kDepth : depth_; }
  // A reference, so a waveform can trace the count (sc_trace keeps the address).
  const int& count() const { return count_; }
  bool empty() const { return count_ == 0; }
  bool full() const { return count_ == depth(); }

  const T& front() const {
    assert(!empty());
    return entry_[static_cast<std::size_t>(head_)];
  }
  void push(const T& value) {
    assert(!full());
    int tail = head_ + count_;
    if (tail >= depth()) tail -= depth();
    entry_[static_cast<std::size_t>(tail)] = value;
    ++count_;
  }
  void pop() {
    assert(!empty());
    if (++head_ == depth()) head_ = 0;
    --count_;
  }
  // Reset: empty (the entries keep their stale values, as registers without a reset would).
  void clear() { head_ = count_ = 0; }

 private:
  std::conditional_t<(kDepth > 0), std::array<T, (kDepth > 0 ? kDepth : 1)>, std::vector<T>> entry_{};
  int depth_;
  int head_ = 0;
  int count_ = 0;
};

}  // namespace rtl
