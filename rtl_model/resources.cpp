// The resource helpers of resources.hpp: each returns the LEs, LUTs and registers one element costs.
#include "resources.hpp"

#include <algorithm>
#include <cstdint>

namespace rtl {

Resources& Resources::operator+=(const Resources& o) {
  logic_elements += o.logic_elements;
  luts += o.luts;
  registers += o.registers;
  memory_bits += o.memory_bits;
  m4k_blocks += o.m4k_blocks;
  multipliers += o.multipliers;
  return *this;
}

Resources operator*(Resources a, long long n) {
  a.logic_elements *= n;
  a.luts *= n;
  a.registers *= n;
  a.memory_bits *= n;
  a.m4k_blocks = static_cast<int>(a.m4k_blocks * n);
  a.multipliers = static_cast<int>(a.multipliers * n);
  return a;
}

bool Resources::operator==(const Resources& o) const {
  return logic_elements == o.logic_elements && luts == o.luts && registers == o.registers &&
         memory_bits == o.memory_bits && m4k_blocks == o.m4k_blocks && multipliers == o.multipliers;
}

namespace cost {

namespace {

// LUTs computing `luts` functions whose results are registered (`registers` <= luts share their LEs) or not.
Resources lutsWithRegisters(long long luts, long long registers) {
  Resources r;
  r.luts = luts;
  r.registers = registers;
  r.logic_elements = std::max(luts, registers);
  return r;
}

long long ceilDiv(long long a, long long b) { return (a + b - 1) / b; }

}  // namespace

Resources registerBits(long long n) { return lutsWithRegisters(0, n); }

Resources glue(long long luts) { return lutsWithRegisters(luts, 0); }

Resources adder(int n, bool registered) { return lutsWithRegisters(n, registered ? n : 0); }

Resources counter(int n) { return lutsWithRegisters(n, n); }

Resources comparator(int n, bool registered) { return lutsWithRegisters(n + 1LL, registered ? 1 : 0); }

long long lutTree(long long k) { return k <= 1 ? 0 : ceilDiv(k - 1, 3); }

Resources equality(int n, bool against_constant) {
  const long long first = ceilDiv(n, against_constant ? 4 : 2);
  return glue(first + lutTree(first));
}

Resources mux(int inputs, int n, bool registered) {
  const long long per_bit = inputs <= 1 ? 0 : ceilDiv(2LL * (inputs - 1), 3);
  return lutsWithRegisters(per_bit * n, registered ? n : 0);
}

Resources absoluteDifference(int n) { return glue(2LL * n + 1); }

Resources adderTree(int inputs, int n, bool registered) {
  // Each value in flight: how many inputs it sums, hence its width (the largest sum it can hold).
  const std::uint32_t input_max = (1u << n) - 1u;
  std::vector<std::uint32_t> sums(static_cast<std::size_t>(std::max(inputs, 1)), 1u);
  long long luts = 0;
  int root_bits = n;
  while (sums.size() > 1) {
    std::vector<std::uint32_t> next;
    for (std::size_t i = 0; i + 1 < sums.size(); i += 2) {
      next.push_back(sums[i] + sums[i + 1]);
      root_bits = stereo::PipelineConfig::bitsFor(next.back() * input_max);
      luts += adder(root_bits, false).luts;
    }
    if (sums.size() % 2 != 0) next.push_back(sums.back());
    sums.swap(next);
  }
  // The root adder's root_bits LEs hold the result register (a single input is just the register).
  return lutsWithRegisters(luts, registered ? root_bits : 0);
}

Resources hammingDistance(int n) { return glue(n) + adderTree(n, 1, false); }

Resources memory(int depth, int width_bits) {
  const MemoryFootprint f = packIntoM4k(depth, width_bits);
  Resources r;
  r.memory_bits = f.bits;
  r.m4k_blocks = f.m4k_blocks;
  return r;
}

Resources multiplier() {
  Resources r;
  r.multipliers = 1;
  return r;
}

int slotControlBits(const stereo::PipelineConfig& config) {
  constexpr int kFlags = 7;
  const int groups = config.sweeps();
  return kFlags + (groups > 1 ? stereo::PipelineConfig::bitsFor(static_cast<std::uint32_t>(groups - 1)) : 0);
}

}  // namespace cost

}  // namespace rtl
