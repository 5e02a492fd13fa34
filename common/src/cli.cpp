#include "stereo/cli.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <filesystem>
#include <iostream>
#include <system_error>

#include <CLI/CLI.hpp>

#include "stereo/config.hpp"
#include "stereo/errors.hpp"
#include "stereo/version.hpp"

namespace stereo {

namespace fs = std::filesystem;

namespace {

// CLI11's formatter, with the option groups in cli::'s order (CLI11 lists them in declaration order); groups
// outside that list follow in declaration order.
class GroupedFormatter : public CLI::Formatter {
 public:
  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode) const override {
    std::string out = make_description(app) + make_usage(app, std::move(name)) + make_positionals(app);
    std::vector<std::string> groups{cli::kInput,  cli::kMatching, cli::kHardware,  cli::kFaults,
                                    cli::kOutput, cli::kSweep,    cli::kBenchmark};
    for (const std::string& g : app->get_groups())
      if (std::find(groups.begin(), groups.end(), g) == groups.end() && g != cli::kGeneral) groups.push_back(g);
    groups.push_back(cli::kGeneral);
    for (const std::string& group : groups) {
      const std::vector<const CLI::Option*> options = app->get_options(
          [&group](const CLI::Option* o) { return o->get_group() == group && o->nonpositional(); });
      if (!options.empty()) out += make_group(group, false, options);
    }
    return out + make_footer(app);
  }
};

}  // namespace

namespace {

CLI::Validator numberAtLeast(bool allow_zero) {
  const std::string what = allow_zero ? "a number >= 0" : "a positive number";
  return CLI::Validator(
      [allow_zero, what](std::string& text) {
        double value = 0.0;
        std::size_t used = 0;
        try {
          value = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        const bool ok = used == text.size() && std::isfinite(value) && (allow_zero ? value >= 0.0 : value > 0.0);
        return ok ? std::string() : "must be " + what + ", got '" + text + "'";
      },
      allow_zero ? "NUMBER>=0" : "NUMBER>0");
}

}  // namespace

CLI::Validator positiveNumber() { return numberAtLeast(false); }
CLI::Validator nonNegativeNumber() { return numberAtLeast(true); }

std::string versionText(const std::string& tool, const std::vector<LibraryVersion>& libraries) {
  const std::string revision = gitRevision();
  std::string text =
      tool + " " + projectVersion() + (revision.empty() ? " (no git revision)" : " (git " + revision + ")") + "\n";
  for (const LibraryVersion& l : libraries) text += "  " + l.name + " " + l.version + "\n";
  return text;
}

void setUpTool(CLI::App& app, const std::string& tool, const std::vector<LibraryVersion>& libraries) {
  app.name(tool);
  auto formatter = std::make_shared<GroupedFormatter>();
  formatter->column_width(36);
  app.formatter(formatter);
  app.get_help_ptr()->group(cli::kGeneral);
  const std::string text = versionText(tool, libraries);
  app.set_version_flag("--version", text, "Print the version of the tool and of its libraries, and exit")
      ->group(cli::kGeneral);
}

int runTool(const std::string& tool, CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::cout << app.help();
      return kExitOk;
    } catch (const CLI::CallForVersion& e) {
      std::cout << e.what();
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
  created_ = !fs::exists(dir_, ec);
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
  // A folder this stage created and nothing was committed into: gone again (fs::remove leaves a non-empty one).
  std::error_code ec;
  if (created_ && fs::is_empty(dir_, ec) && !ec) fs::remove(dir_, ec);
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
