#include "median_filter.hpp"

#include <algorithm>

namespace rtl {

namespace {
constexpr int kCellBytes = 3;  // the simulation's RAM word: per row two bytes of disparity and the valid flag
}

MedianFilter::MedianFilter(sc_core::sc_module_name name, const stereo::PipelineConfig& config)
    : ClockedBlock(name, clk), config_(config), groups_(config.sweeps()), ram_(config.max_width, 2 * kCellBytes) {}

MemoryFootprint MedianFilter::footprint() const {
  return packIntoM4k(ram_.depth(), 2 * (config_.disparityBits() + 1));
}

Resources MedianFilter::estimate() const {
  using namespace cost;
  const int db = config_.disparityBits();
  const int control = slotControlBits(config_);
  Resources r = memory(ram_.depth(), 2 * (db + 1));
  // Stage 1: the slot, the write-back address and the arriving cell.
  r += registerBits(control + config_.columnBits() + db + 1);
  // Stage 2: the 3 x 3 window and the slot.
  r += registerBits(9LL * (db + 1) + control);
  // Stage 3: the network (each cell a comparator and a 2:1 mux per output), the all-valid AND, the choice between
  // the median and the centre, registered with the slot.
  r += (comparator(db) + mux(2, db, false) * 2) * kCompareExchanges;
  r += glue(lutTree(9));
  r += mux(2, db + 1, true) + registerBits(control);
  return r;
}

void MedianFilter::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  sc_trace(tf, out_, p + ".out");
  sc_core::sc_trace(tf, out_.slot.pixel_valid, p + ".pixel_valid");
}

std::uint16_t MedianFilter::median9(std::array<std::uint16_t, 9> v) {
  const auto cx = [&v](int a, int b) {
    if (v[static_cast<std::size_t>(a)] > v[static_cast<std::size_t>(b)])
      std::swap(v[static_cast<std::size_t>(a)], v[static_cast<std::size_t>(b)]);
  };
  // The median-of-9 network (19 compare-exchanges): sort triples, then the rows' extremes and the middle.
  cx(1, 2); cx(4, 5); cx(7, 8);
  cx(0, 1); cx(3, 4); cx(6, 7);
  cx(1, 2); cx(4, 5); cx(7, 8);
  cx(0, 3); cx(5, 8); cx(4, 7);
  cx(3, 6); cx(1, 4); cx(2, 5);
  cx(4, 7); cx(4, 2); cx(6, 4);
  cx(4, 2);
  return v[4];
}

void MedianFilter::tick() {
  if (reset.read()) {
    stage1_slot_ = stage2_slot_ = Slot{};
    stage1_event_ = stage2_event_ = false;
    window_.fill(Cell{});
    out_ = WinnerBeat{};
    out.write(out_);
    return;
  }
  // Stage 3: the centre pixel's output from the window loaded at the previous edge.
  out_.slot = stage2_slot_;
  if (stage2_event_) {
    const Cell& centre = window_[4];
    bool all_valid = true;
    std::array<std::uint16_t, 9> values{};
    for (std::size_t i = 0; i < 9; ++i) {
      all_valid = all_valid && window_[i].valid;
      values[i] = window_[i].disparity;
    }
    out_.disparity = all_valid ? median9(values) : centre.disparity;
    out_.cost = 0;
    out_.slot.pixel_valid = centre.valid;
  }
  // Stage 2: the two rows read at the previous edge and the registered cell form the column; it enters the window
  // and goes back shifted by one row.
  if (stage1_event_) {
    const std::uint8_t* q = ram_.q();
    std::copy(window_.begin() + 3, window_.end(), window_.begin());
    for (int j = 0; j < 2; ++j) {
      const std::uint8_t* b = q + j * kCellBytes;
      window_[static_cast<std::size_t>(6 + j)] =
          Cell{static_cast<std::uint16_t>(b[0] | (b[1] << 8)), b[2] != 0};
    }
    window_[8] = stage1_cell_;
    std::array<std::uint8_t, 2 * kCellBytes> back{};
    for (int j = 0; j < 2; ++j) {
      const Cell& c = window_[static_cast<std::size_t>(7 + j)];
      back[static_cast<std::size_t>(j * kCellBytes)] = static_cast<std::uint8_t>(c.disparity & 0xFF);
      back[static_cast<std::size_t>(j * kCellBytes + 1)] = static_cast<std::uint8_t>(c.disparity >> 8);
      back[static_cast<std::size_t>(j * kCellBytes + 2)] = c.valid ? 1 : 0;
    }
    ram_.write(stage1_slot_.column, back.data());
  }
  stage2_slot_ = stage1_slot_;
  stage2_event_ = stage1_event_;
  // Stage 1: register the beat's pixel and issue the read of its column.
  const WinnerBeat& b = in.read();
  const bool event = endsPixel(b.slot, groups_);
  if (event) ram_.read(b.slot.column);
  stage1_slot_ = b.slot;
  stage1_event_ = event;
  stage1_cell_ = Cell{b.disparity, b.slot.pixel_valid};
  out.write(out_);
}

}  // namespace rtl
