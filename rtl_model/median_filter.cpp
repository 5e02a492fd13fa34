#include "median_filter.hpp"

#include <algorithm>

namespace rtl {

namespace {
constexpr int kCellBytes = DisparityCell::kBytes;  // the simulation's RAM word: a cell per row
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
  const Resources cell = comparator(db) + mux(2, db, false) * 2;  // a compare-exchange cell
  Resources r = memory(ram_.depth(), 2 * (db + 1));
  // Stage 1: the slot and its event flag, the write-back address and the arriving cell.
  r += registerBits(control + 1 + config_.columnBits() + db + 1);
  // Stage 2: the 3 x 3 window, the slot, its event and pixel-valid flags.
  r += registerBits(9LL * (db + 1) + control + 2);
  // Stage 3: the network's first 15 cells, the four kept values registered behind their muxes (registers, no LE),
  // the all-valid AND with its register in its last LUT; the centre cell, the slot and its flags in LEs of their
  // own.
  r += cell * kFrontExchanges;
  Resources kept_and_all_valid = glue(lutTree(9));
  kept_and_all_valid.registers += static_cast<long long>(kKept.size()) * db + 1;
  r += kept_and_all_valid;
  r += registerBits(db + 1 + control + 2);
  // Stage 4: the last four cells, the choice between the median and the centre, registered with the slot.
  r += cell * (kCompareExchanges - kFrontExchanges);
  r += mux(2, db + 1, true) + registerBits(control);
  return r;
}

void MedianFilter::trace(sc_core::sc_trace_file* tf) const {
  const std::string p = name();
  sc_trace(tf, out_, p + ".out");
  sc_core::sc_trace(tf, out_.slot.pixel_valid, p + ".pixel_valid");
}

namespace {

// The compare-exchange: afterwards v[a] <= v[b].
template <std::size_t N>
void compareExchange(std::array<std::uint16_t, N>& v, int a, int b) {
  const auto i = static_cast<std::size_t>(a), j = static_cast<std::size_t>(b);
  if (v[i] > v[j]) std::swap(v[i], v[j]);
}

}  // namespace

std::array<std::uint16_t, 4> MedianFilter::medianFront(std::array<std::uint16_t, 9> v) {
  const auto cx = [&v](int a, int b) { compareExchange(v, a, b); };
  // Each column (positions 3 i .. 3 i + 2) sorted; then the largest minimum (6), the smallest maximum (2) and the
  // middle of the column medians begun (4, 7).
  cx(1, 2); cx(4, 5); cx(7, 8);
  cx(0, 1); cx(3, 4); cx(6, 7);
  cx(1, 2); cx(4, 5); cx(7, 8);
  cx(0, 3); cx(5, 8); cx(4, 7);
  cx(3, 6); cx(1, 4); cx(2, 5);
  std::array<std::uint16_t, 4> kept{};
  for (std::size_t i = 0; i < kKept.size(); ++i) kept[i] = v[static_cast<std::size_t>(kKept[i])];
  return kept;
}

std::uint16_t MedianFilter::medianBack(const std::array<std::uint16_t, 4>& kept) {
  std::array<std::uint16_t, 9> v{};
  for (std::size_t i = 0; i < kKept.size(); ++i) v[static_cast<std::size_t>(kKept[i])] = kept[i];
  const auto cx = [&v](int a, int b) { compareExchange(v, a, b); };
  // The column medians' median at 4, then the median of it, the largest minimum and the smallest maximum.
  cx(4, 7); cx(4, 2); cx(6, 4);
  cx(4, 2);
  return v[4];
}

std::uint16_t MedianFilter::median9(const std::array<std::uint16_t, 9>& v) { return medianBack(medianFront(v)); }

void MedianFilter::tick() {
  if (reset.read()) {
    stage1_slot_ = stage2_slot_ = stage3_slot_ = Slot{};
    stage1_event_ = stage2_event_ = stage3_event_ = false;
    window_.fill(Cell{});
    stage3_kept_.fill(0);
    stage3_all_valid_ = false;
    stage3_centre_ = Cell{};
    out_ = WinnerBeat{};
    out.write(out_);
    return;
  }
  // Stage 4: the centre pixel's output from the kept values registered at the previous edge.
  out_.slot = stage3_slot_;
  if (stage3_event_) {
    out_.disparity = stage3_all_valid_ ? medianBack(stage3_kept_) : stage3_centre_.disparity;
    out_.cost = 0;
    out_.slot.pixel_valid = stage3_centre_.valid;
  }
  // Stage 3: the first 15 cells on the window loaded at the previous edge, the all-valid flag and the centre.
  stage3_slot_ = stage2_slot_;
  stage3_event_ = stage2_event_;
  if (stage2_event_) {
    bool all_valid = true;
    std::array<std::uint16_t, 9> values{};
    for (std::size_t i = 0; i < 9; ++i) {
      all_valid = all_valid && window_[i].valid;
      values[i] = window_[i].disparity;
    }
    stage3_kept_ = medianFront(values);
    stage3_all_valid_ = all_valid;
    stage3_centre_ = window_[4];
  }
  // Stage 2: the two rows read at the previous edge and the registered cell form the column; it enters the window
  // and goes back shifted by one row.
  if (stage1_event_) {
    const std::uint8_t* q = ram_.q();
    std::copy(window_.begin() + 3, window_.end(), window_.begin());
    for (int j = 0; j < 2; ++j) window_[static_cast<std::size_t>(6 + j)] = Cell::load(q + j * kCellBytes);
    window_[8] = stage1_cell_;
    std::array<std::uint8_t, 2 * kCellBytes> back{};
    for (int j = 0; j < 2; ++j) window_[static_cast<std::size_t>(7 + j)].store(back.data() + j * kCellBytes);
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
