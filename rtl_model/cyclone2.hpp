// The Altera Cyclone II family, for checking whether an estimated design fits a device.
//
// Figures per device (logic elements, M4K blocks, total RAM bits counting the parity bits = 4,608 per M4K,
// embedded 18 x 18 multipliers) from the family table of Altera's Cyclone II Device Handbook, Volume 1,
// chapter 1 "Introduction" (CII51001), Table 1-1 "Cyclone II FPGA Family Features".
#pragma once

#include <string>
#include <vector>

#include "resources.hpp"

namespace rtl {

struct Cyclone2Device {
  std::string name;  // e.g. "EP2C70"
  long long logic_elements;
  int m4k_blocks;
  long long ram_bits;  // including parity: m4k_blocks x 4,608
  int multipliers;
};

// A design's use of a device. Utilisations are fractions (1.0 = the whole device).
struct DeviceFit {
  double le_utilisation = 0.0;
  double m4k_utilisation = 0.0;
  double memory_utilisation = 0.0;
  double multiplier_utilisation = 0.0;
  // Every resource within the device's capacity. Designs near 100 % of the LEs rarely route in practice:
  // this is the arithmetic bound, not a fitter's verdict.
  bool fits = false;
};

class Cyclone2 {
 public:
  // The reference design's part.
  static constexpr const char* kDefaultDevice = "EP2C70";

  static const std::vector<Cyclone2Device>& devices();
  // Case-insensitive; throws stereo::ConfigError naming the known devices when there is no such device.
  static const Cyclone2Device& find(const std::string& name);
  static DeviceFit fit(const Resources& design, const Cyclone2Device& device);
};

}  // namespace rtl
