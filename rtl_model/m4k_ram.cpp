#include "m4k_ram.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <string>

namespace rtl {

MemoryFootprint packIntoM4k(int depth, int width_bits) {
  static constexpr std::array<M4kConfig, 9> kConfigs{{{4096, 1},
                                                       {2048, 2},
                                                       {1024, 4},
                                                       {512, 8},
                                                       {512, 9},
                                                       {256, 16},
                                                       {256, 18},
                                                       {128, 32},
                                                       {128, 36}}};
  MemoryFootprint best;
  best.bits = static_cast<long long>(depth) * width_bits;
  if (depth <= 0 || width_bits <= 0) return best;
  best.m4k_blocks = std::numeric_limits<int>::max();
  for (const M4kConfig& c : kConfigs) {
    const int blocks = ((depth + c.depth - 1) / c.depth) * ((width_bits + c.width - 1) / c.width);
    if (blocks < best.m4k_blocks) {
      best.m4k_blocks = blocks;
      best.block = c;
    }
  }
  return best;
}

M4kRam::M4kRam(int depth, int word_bytes)
    : depth_(depth),
      word_bytes_(word_bytes),
      mem_(static_cast<std::size_t>(depth) * word_bytes, 0),
      q_(static_cast<std::size_t>(std::max(word_bytes, 1)), 0),
      write_word_(q_.size(), 0),
      now_(&sc_core::sc_time_stamp()) {}

void M4kRam::outOfRange(int address, const char* port) const {
  const std::string text = std::string(port) + " address " + std::to_string(address) + " outside [0, " +
                           std::to_string(depth_) + ")";
  SC_REPORT_ERROR("rtl::M4kRam", text.c_str());
}

void M4kRam::copyWord(std::uint8_t* to, const std::uint8_t* from) const {
  if (word_bytes_ >= kLibraryCopyBytes) {
    std::memcpy(to, from, static_cast<std::size_t>(word_bytes_));
    return;
  }
  int i = 0;
  for (; i + 8 <= word_bytes_; i += 8) std::memcpy(to + i, from + i, 8);
  for (; i < word_bytes_; ++i) to[i] = from[i];
}

void M4kRam::settlePending(const sc_core::sc_time& now) const {
  // The read first: a write of the read's own edge is still pending, so the read sees the memory as it was before
  // that edge (old-data read); writes of earlier edges landed before the read was registered (read() settles).
  if (read_pending_ && read_time_ < now) {
    copyWord(q_.data(), mem_.data() + static_cast<std::size_t>(read_address_) * word_bytes_);
    read_pending_ = false;
  }
  if (write_pending_ && write_time_ < now) {
    copyWord(mem_.data() + static_cast<std::size_t>(write_address_) * word_bytes_, write_word_.data());
    write_pending_ = false;
  }
}

void M4kRam::read(int address) {
  if (!check(address, "read")) return;
  const sc_core::sc_time& now = *now_;
  settle(now);
  if (read_pending_) SC_REPORT_ERROR("rtl::M4kRam", "two reads at one clock edge (one read port)");
  read_address_ = address;
  read_time_ = now;
  read_pending_ = true;  // the word is copied to q when the next edge settles it (settlePending)
}

void M4kRam::write(int address, const std::uint8_t* word) {
  if (!check(address, "write")) return;
  const sc_core::sc_time& now = *now_;
  settle(now);
  if (write_pending_) SC_REPORT_ERROR("rtl::M4kRam", "two writes at one clock edge (one write port)");
  write_address_ = address;
  write_time_ = now;
  write_pending_ = true;
  copyWord(write_word_.data(), word);
}

}  // namespace rtl
