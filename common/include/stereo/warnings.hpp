// Sanity warnings of a run: each printed on stderr the moment it is found ("<tool>: warning: <message>") and kept
// for report.json's warnings[]. A warning never changes the exit status; it says the result is probably not what
// the user meant (ground truth beyond the disparity range, a wrong --gt-scale, left and right swapped, an option
// without effect). Shared by every tool, so each check is written once and reads the same everywhere.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace stereo {

struct Warning {
  std::string id;       // stable short name for scripts, e.g. "gt_beyond_disparities"
  std::string message;  // one line for people
};

class Warnings {
 public:
  // echo: where each warning is printed as it is added (nullptr: nowhere, e.g. in unit tests).
  explicit Warnings(std::string tool, std::ostream* echo);
  explicit Warnings(std::string tool);  // echoes on std::cerr

  // Records and prints one warning; the same id and message a second time (e.g. once per frame) is dropped.
  void add(const std::string& id, const std::string& message);
  const std::vector<Warning>& all() const { return warnings_; }
  bool empty() const { return warnings_.empty(); }
  bool has(const std::string& id) const;
  // report.json's warnings[]: [{"id": ..., "message": ...}, ...] (an empty array when there are none).
  nlohmann::json toJson() const;

 private:
  std::string tool_;
  std::ostream* echo_;
  std::vector<Warning> warnings_;
};

}  // namespace stereo
