// Cyclone II M4K block RAM: 4,096 data bits (4,608 with the parity bits), simple dual port, synchronous.
// Configurations (depth x width): 4K x 1, 2K x 2, 1K x 4, 512 x 8 or 9, 256 x 16 or 18, 128 x 32 or 36.
// A logical memory of depth x width is packed into ceil(depth / d) x ceil(width / w) blocks of one configuration
// (the cheapest one); Quartus may do slightly better by mixing configurations, so this is an upper estimate.
//
// M4kRam models the timing of one simple-dual-port block, clocked by the SystemC process that calls it (each call
// belongs to the clock edge at the current simulation time):
//  - read(a) at edge t registers the address; q() shows that word from edge t + 1 on, until a later read's word
//    replaces it (one-cycle registered read: at edge t itself q() still shows the previous read's word);
//  - write(a, w) at edge t stores w; a read of the same address at the same edge returns the old word, whichever
//    call comes first;
//  - one read and one write per edge (one port each), addresses in [0, depth): anything else is a SystemC error
//    (SC_REPORT_ERROR, which throws), never a silent access outside the memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <systemc>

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

  // Read port at this clock edge: registers the address; its word is q() from the next edge on.
  void read(int address);
  // Write port at this clock edge.
  void write(int address, const std::uint8_t* word);
  // The registered output: the word of the latest read issued at an earlier edge (zeros before any).
  const std::uint8_t* q() const {
    settle(*now_);
    return pool_.data() + q_;
  }
  int lastReadAddress() const { return read_address_; }
  int depth() const { return depth_; }
  int wordBytes() const { return word_bytes_; }

 private:
  // True for an address in [0, depth); else reports the SystemC error (which throws) and returns false.
  bool check(int address, const char* port) const {
    if (address >= 0 && address < depth_) return true;
    outOfRange(address, port);
    return false;
  }
  [[gnu::noinline]] void outOfRange(int address, const char* port) const;
  // Completes the read and the write of earlier edges: the read's word becomes q, the write reaches the memory.
  // (The test for anything pending is inline: the simulation calls this for every access.)
  void settle(const sc_core::sc_time& now) const {
    if (read_pending_ || write_pending_) settlePending(now);
  }
  void settlePending(const sc_core::sc_time& now) const;
  // Copies one word (word_bytes_ bytes): two overlapping 4- or 8-byte pieces (or a loop of 8-byte pieces) for the
  // few bytes most words have, memcpy for words of kLibraryCopyBytes or more (an SGM row path's D + 3 costs),
  // where the library's vector copy wins.
  static constexpr int kLibraryCopyBytes = 64;
  void copyWord(std::uint8_t* to, const std::uint8_t* from) const;

  int depth_;
  int word_bytes_;
  // The words live in pool_ (depth + 2 of them, each at a byte offset): word_[a] is address a's, spare_ the two
  // no address owns. A write copies its word into a spare; when it settles that spare and the address's old word
  // trade places. A read that settles points q_ at its address's word instead of copying it: a write never fills
  // the spare q_ points at, so the output register's word stays as it was until the next read settles. One copy
  // per write, none per read, however wide the word (an SGM row path's 268 bytes). Offsets, not pointers, so a
  // copy of the memory is a memory of its own.
  mutable std::vector<std::uint8_t> pool_;
  mutable std::vector<std::size_t> word_;
  mutable std::size_t spare_[2];
  mutable int write_spare_ = 0;  // the spare holding the pending write's word (the data register)
  mutable std::size_t q_;        // the output register: the word of the latest settled read
  mutable bool read_pending_ = false;
  mutable bool write_pending_ = false;
  sc_core::sc_time read_time_;  // a pending read's word is still in place: nothing can change it before it settles
  sc_core::sc_time write_time_;
  int read_address_ = 0;
  int write_address_ = 0;
  // The kernel's current time, the object sc_time_stamp() returns a reference to (one per process): read in
  // place, it spares a library call per access.
  const sc_core::sc_time* now_;
};

}  // namespace rtl
