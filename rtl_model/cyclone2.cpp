// The Cyclone II device table and the fit check.
#include "cyclone2.hpp"

#include <cctype>

namespace rtl {

const std::vector<Cyclone2Device>& Cyclone2::devices() {
  // Cyclone II Device Handbook, Volume 1, Table 1-1 (LEs / M4K blocks / total RAM bits / 18 x 18 multipliers).
  static const std::vector<Cyclone2Device> kDevices{
      {"EP2C5", 4608, 26, 119808, 13},     {"EP2C8", 8256, 36, 165888, 18},
      {"EP2C15", 14448, 52, 239616, 26},   {"EP2C20", 18752, 52, 239616, 26},
      {"EP2C35", 33216, 105, 483840, 35},  {"EP2C50", 50528, 129, 594432, 86},
      {"EP2C70", 68416, 250, 1152000, 150}};
  return kDevices;
}

const Cyclone2Device& Cyclone2::find(const std::string& name) {
  std::string upper;
  for (char c : name) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  std::string known;
  for (const Cyclone2Device& d : devices()) {
    if (d.name == upper) return d;
    known += (known.empty() ? "" : ", ") + d.name;
  }
  throw stereo::ConfigError("unknown Cyclone II device '" + name + "' (known: " + known + ")");
}

DeviceFit Cyclone2::fit(const Resources& design, const Cyclone2Device& device) {
  DeviceFit f;
  f.le_utilisation = static_cast<double>(design.logic_elements) / static_cast<double>(device.logic_elements);
  f.m4k_utilisation = static_cast<double>(design.m4k_blocks) / device.m4k_blocks;
  f.memory_utilisation = static_cast<double>(design.memory_bits) / static_cast<double>(device.ram_bits);
  f.multiplier_utilisation = static_cast<double>(design.multipliers) / device.multipliers;
  f.fits = design.logic_elements <= device.logic_elements && design.m4k_blocks <= device.m4k_blocks &&
           design.memory_bits <= device.ram_bits && design.multipliers <= device.multipliers;
  return f;
}

}  // namespace rtl
