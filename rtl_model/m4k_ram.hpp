// Cyclone II M4K block RAM: 4,096 data bits (4,608 with the parity bits), simple dual port, synchronous.
// Configurations (depth x width): 4K x 1, 2K x 2, 1K x 4, 512 x 8 or 9, 256 x 16 or 18, 128 x 32 or 36.
// A logical memory of depth x width is packed into ceil(depth / d) x ceil(width / w) blocks of one configuration
// (the cheapest one); Quartus may do slightly better by mixing configurations, so this is an upper estimate.
//
// M4kRam models the timing: the read address is registered at the clock edge and the word read is usable at
// the next edge (one-cycle registered read, old data on a read of the address being written in the same edge).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rtl {

struct M4kConfig {
  int depth;
  int width;
};

struct MemoryFootprint {
  long long bits = 0;      // bits the design stores
  int m4k_blocks = 0;      // M4K blocks they occupy
  M4kConfig block{0, 0};   // configuration used

  MemoryFootprint& operator+=(const MemoryFootprint& o) {
    bits += o.bits;
    m4k_blocks += o.m4k_blocks;
    return *this;
  }
};

// The cheapest packing of a depth x width memory into M4K blocks.
MemoryFootprint packIntoM4k(int depth, int width_bits);

// A memory of `depth` words of `word_bytes` bytes, with M4K read timing.
class M4kRam {
 public:
  M4kRam(int depth, int word_bytes);

  // Clock edge, read port: registers the address; the word is available through q() until the next read.
  void read(int address);
  // Clock edge, write port.
  void write(int address, const std::uint8_t* word);
  const std::uint8_t* q() const { return q_.data(); }
  int lastReadAddress() const { return read_address_; }
  int lastWriteAddress() const { return write_address_; }
  int depth() const { return depth_; }
  int wordBytes() const { return word_bytes_; }

 private:
  int depth_;
  int word_bytes_;
  std::vector<std::uint8_t> mem_;
  std::vector<std::uint8_t> q_;
  int read_address_ = 0;
  int write_address_ = 0;
};

}  // namespace rtl
