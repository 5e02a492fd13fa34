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
      pool_((static_cast<std::size_t>(std::max(depth, 0)) + 2) * static_cast<std::size_t>(std::max(word_bytes, 1)), 0),
      word_(static_cast<std::size_t>(std::max(depth, 0))),
      now_(&sc_core::sc_time_stamp()) {
  const std::size_t stride = static_cast<std::size_t>(std::max(word_bytes, 1));
  for (std::size_t a = 0; a < word_.size(); ++a) word_[a] = a * stride;
  spare_[0] = word_.size() * stride;
  spare_[1] = spare_[0] + stride;
  q_ = spare_[1];  // zeros until the first read settles
}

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
  const int n = word_bytes_;
  if (n >= 8) {
    for (int i = 0; i + 8 < n; i += 8) std::memcpy(to + i, from + i, 8);
    std::memcpy(to + n - 8, from + n - 8, 8);
  } else if (n >= 4) {
    std::memcpy(to, from, 4);
    std::memcpy(to + n - 4, from + n - 4, 4);
  } else {
    for (int i = 0; i < n; ++i) to[i] = from[i];
  }
}

void M4kRam::settlePending(const sc_core::sc_time& now) const {
  // The read first: a write of the read's own edge is still pending, so the read sees the memory as it was before
  // that edge (old-data read); writes of earlier edges landed before the read was registered (read() settles).
  if (read_pending_ && read_time_ < now) {
    q_ = word_[static_cast<std::size_t>(read_address_)];
    read_pending_ = false;
  }
  if (write_pending_ && write_time_ < now) {
    std::swap(word_[static_cast<std::size_t>(write_address_)], spare_[write_spare_]);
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
  read_pending_ = true;  // q shows the word when the next edge settles it (settlePending)
}

void M4kRam::write(int address, const std::uint8_t* word) {
  if (!check(address, "write")) return;
  const sc_core::sc_time& now = *now_;
  settle(now);
  if (write_pending_) SC_REPORT_ERROR("rtl::M4kRam", "two writes at one clock edge (one write port)");
  write_address_ = address;
  write_time_ = now;
  write_pending_ = true;
  write_spare_ = spare_[0] == q_ ? 1 : 0;
  copyWord(pool_.data() + spare_[write_spare_], word);
}

}  // namespace rtl
