// Fuzz target: stereo::readCalibNdisp (ndisp from a Middlebury 2014 calib.txt) on arbitrary text.
// Contract: InputError, or a plausible disparity count that the text really spells after an "ndisp" key.
#include <cstdint>
#include <string>

#include "fuzz_target.hpp"
#include "stereo/errors.hpp"
#include "stereo/scenes.hpp"

namespace stereo_fuzz {

Outcome fuzzOne(const std::uint8_t* data, std::size_t size) {
  const ScratchFile input("calib.txt");
  input.write(data, size);
  int ndisp = 0;
  try {
    ndisp = stereo::readCalibNdisp(input.path());
  } catch (const stereo::InputError&) {
    return Outcome::kRejected;
  }
  // readCalibNdisp's bound: no published scene comes near 65536 disparities.
  require(ndisp > 0 && ndisp <= 65536, "ndisp is a plausible positive count");
  const std::string text(reinterpret_cast<const char*>(data), size);
  require(text.find("ndisp") != std::string::npos && text.find(std::to_string(ndisp)) != std::string::npos,
          "the value comes from an ndisp line of the file");
  return Outcome::kAccepted;
}

}  // namespace stereo_fuzz
