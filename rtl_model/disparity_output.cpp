#include "disparity_output.hpp"

namespace rtl {

DisparityOutput::DisparityOutput(sc_core::sc_module_name name, int fifo_depth, bool pixel_valid_gates)
    : ClockedBlock(name, clk), fifo_(fifo_depth), pixel_valid_gates_(pixel_valid_gates) {}

Resources DisparityOutput::estimate(int disparity_bits) const {
  using stereo::PipelineConfig;
  using namespace cost;
  const int depth = fifoDepth();
  const int entry_bits = disparity_bits + 3;  // data, invalid, startofpacket, endofpacket
  const int pointer_bits = PipelineConfig::bitsFor(static_cast<std::uint32_t>(depth - 1));
  const int count_bits = PipelineConfig::bitsFor(static_cast<std::uint32_t>(depth));
  Resources r;
  // The pushed pixel (its disparity forced to 0 when invalid), written into the entry the tail points at: each
  // entry's write enable decodes the tail and the push.
  r += glue(disparity_bits + 1);
  r += registerBits(static_cast<long long>(depth) * entry_bits);
  r += equality(pointer_bits + 1, true) * depth;
  // The port register loads the entry at the next head, or the pushed pixel straight when the FIFO runs empty: a
  // (depth + 1):1 mux.
  r += mux(depth + 1, entry_bits, true);
  // The next head (+ 1, wrapping at depth, when the sink takes a beat), the tail (a wrapping counter), the
  // occupancy (- taken + pushed) and its empty and full flags.
  r += adder(pointer_bits, false) + equality(pointer_bits, true) + mux(2, pointer_bits, true);
  r += counter(pointer_bits) + equality(pointer_bits, true);
  r += adder(count_bits, false) + adder(count_bits, true) + equality(count_bits, true) * 3;
  // valid, credit_return and the sticky overflow.
  r += registerBits(3);
  return r;
}

void DisparityOutput::trace(sc_core::sc_trace_file* tf) const {
  sc_core::sc_trace(tf, fifo_.count(), std::string(name()) + ".fifo_count");
}

void DisparityOutput::drive() {
  // The port registers load only when their value changes (a write costs the simulation kernel even when equal).
  const bool valid = !fifo_.empty();
  loadOnChange(disp.valid, valid);
  if (!valid) return;
  const Pixel& p = fifo_.front();
  disp.data.write(p.data);
  loadOnChange(disp.invalid, p.invalid);
  loadOnChange(disp.sop, p.sop);
  loadOnChange(disp.eop, p.eop);
}

void DisparityOutput::tick() {
  if (reset.read()) {
    fifo_.clear();
    overflow_ = false;
    credit_return.write(false);
    overflow.write(false);
    drive();
    return;
  }
  // The beat on the port moved if the sink was ready at this edge.
  const bool popped = disp.valid.read() && disp.ready.read();
  if (popped) fifo_.pop();
  loadOnChange(credit_return, popped);
  const WinnerBeat& w = winner.read();
  if (w.slot.emit) {
    if (fifo_.full()) {
      overflow_ = true;
    } else {
      Pixel p;
      p.invalid = w.slot.out_invalid || !w.slot.emit_from_work || (pixel_valid_gates_ && !w.slot.pixel_valid);
      p.data = p.invalid ? 0 : w.disparity;
      p.sop = w.slot.out_sop;
      p.eop = w.slot.out_eop;
      fifo_.push(p);
    }
  }
  loadOnChange(overflow, overflow_);
  drive();
}

}  // namespace rtl
