#include "m4k_ram.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>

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
      q_(static_cast<std::size_t>(std::max(word_bytes, 1)), 0) {}

void M4kRam::read(int address) {
  read_address_ = address;
  if (word_bytes_ > 0)
    std::memcpy(q_.data(), &mem_[static_cast<std::size_t>(address) * word_bytes_], word_bytes_);
}

void M4kRam::write(int address, const std::uint8_t* word) {
  write_address_ = address;
  if (word_bytes_ > 0) std::memcpy(&mem_[static_cast<std::size_t>(address) * word_bytes_], word, word_bytes_);
}

}  // namespace rtl
