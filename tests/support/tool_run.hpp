// Running the project's command-line tools from tests: the binary from $STEREO_BIN_DIR (set by
// stereo_add_gtest), arguments quoted for the shell, exit status and both output streams captured.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tooltest {

struct ToolRun {
  int status = -1;  // exit status; -1 when the tool did not exit normally (a crash)
  std::string out, err;
};

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline long long countLines(const std::string& text) {
  long long lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

// $STEREO_BIN_DIR/<tool>, or "" when the variable is not set.
inline std::filesystem::path toolPath(const std::string& tool) {
  const char* dir = std::getenv("STEREO_BIN_DIR");
  return dir == nullptr ? std::filesystem::path() : std::filesystem::path(dir) / tool;
}

// Runs binary with args; scratch holds the captured streams.
inline ToolRun runTool(const std::filesystem::path& binary, const std::vector<std::string>& args,
                       const std::filesystem::path& scratch) {
  std::string command = shellQuote(binary.string());
  for (const std::string& a : args) command += " " + shellQuote(a);
  const std::filesystem::path out = scratch / "tool_stdout.txt", err = scratch / "tool_stderr.txt";
  command += " >" + shellQuote(out.string()) + " 2>" + shellQuote(err.string()) + " </dev/null";
  ToolRun r;
  const int raw = std::system(command.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = readText(out);
  r.err = readText(err);
  return r;
}

}  // namespace tooltest
