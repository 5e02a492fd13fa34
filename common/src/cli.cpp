#include "stereo/cli.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <system_error>

#include <CLI/CLI.hpp>

#include "stereo/config.hpp"
#include "stereo/errors.hpp"

namespace stereo {

namespace fs = std::filesystem;

int runTool(const std::string& tool, CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::cout << app.help();
      return kExitOk;
    } catch (const CLI::ParseError& e) {
      std::cerr << tool << ": " << e.what() << '\n';
      return kExitUsage;
    }
    return body();
  } catch (const ConfigError& e) {
    std::cerr << tool << ": " << e.what() << '\n';
    return kExitUsage;
  } catch (const InputError& e) {
    std::cerr << tool << ": " << e.what() << '\n';
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << tool << ": internal error: " << e.what() << '\n';
    return kExitInternal;
  }
}

OutputStage::OutputStage(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  if (dir_.empty()) dir_ = ".";
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) throw InputError("cannot create output folder '" + dir_ + "'");
  if (::access(dir_.c_str(), W_OK | X_OK) != 0) throw InputError("output folder '" + dir_ + "' is not writable");
}

OutputStage::~OutputStage() {
  if (committed_) return;
  for (const Entry& e : entries_) {
    std::error_code ec;
    fs::remove(e.temp, ec);
  }
}

std::string OutputStage::stage(const std::string& name) {
  const fs::path final_path = fs::path(name).has_parent_path() ? fs::path(name) : fs::path(dir_) / name;
  const fs::path parent = final_path.has_parent_path() ? final_path.parent_path() : fs::path(".");
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw InputError("cannot write '" + final_path.string() + "': folder not writable or missing");
  // Keep the extension last: OpenCV picks the encoder from it.
  const std::string temp =
      (parent / (".partial-" + std::to_string(::getpid()) + "-" + final_path.filename().string())).string();
  entries_.push_back({temp, final_path.string()});
  return temp;
}

void OutputStage::commit() {
  for (const Entry& e : entries_) {
    std::error_code ec;
    fs::rename(e.temp, e.final_path, ec);
    if (ec) throw InputError("cannot write '" + e.final_path + "': " + ec.message());
  }
  committed_ = true;
}

}  // namespace stereo
