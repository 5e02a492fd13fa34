#include "stereo/warnings.hpp"

#include <algorithm>
#include <iostream>

#include <nlohmann/json.hpp>

namespace stereo {

Warnings::Warnings(std::string tool, std::ostream* echo) : tool_(std::move(tool)), echo_(echo) {}

Warnings::Warnings(std::string tool) : Warnings(std::move(tool), &std::cerr) {}

void Warnings::add(const std::string& id, const std::string& message) {
  const bool seen = std::any_of(warnings_.begin(), warnings_.end(),
                                [&](const Warning& w) { return w.id == id && w.message == message; });
  if (seen) return;
  warnings_.push_back({id, message});
  if (echo_) *echo_ << tool_ << ": warning: " << message << std::endl;
}

bool Warnings::has(const std::string& id) const {
  return std::any_of(warnings_.begin(), warnings_.end(), [&](const Warning& w) { return w.id == id; });
}

nlohmann::json Warnings::toJson() const {
  nlohmann::json list = nlohmann::json::array();
  for (const Warning& w : warnings_) list.push_back({{"id", w.id}, {"message", w.message}});
  return list;
}

}  // namespace stereo
