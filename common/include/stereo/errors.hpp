// Errors about user input (files, formats, sizes). what() is a single line naming the file and the fault;
// command-line tools print it on stderr and exit with status 2.
#pragma once

#include <stdexcept>

namespace stereo {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace stereo
