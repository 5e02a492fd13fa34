#include "hdl_model.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "synth/hdl_file_list.hpp"

namespace fs = std::filesystem;

namespace tb::hdl {

namespace {

// Flags of the Verilator run and the C++ compile; part of the cache key.
// OPT_FAST: the generated evaluation code at -O2 (Verilator's makefile default is -Os: 1.65x slower on the reference configuration here).
// --assert -DSTEREO_ASSERTIONS: the RTL's immediate assertions (hdl/stereo_assert.vh) run in every HDL and lockstep
// run; VL_USER_STOP/VL_USER_FATAL: the plugin's own vl_stop/vl_fatal end a run whose assertion failed with exit
// status 1 (hdl_plugin.cpp) instead of Verilator's abort.
const char* const kVerilatorFlags = "--sc --pins-uint8 -O3 -Wno-fatal --assert -DSTEREO_ASSERTIONS -MAKEFLAGS OPT_FAST=-O2";
const char* const kCompileFlags = "-std=c++17 -fPIC -DVL_USER_STOP -DVL_USER_FATAL";

std::string envOr(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::string(v) : fallback;
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string commandOutput(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 256> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), pipe) != nullptr) out += buf.data();
  ::pclose(pipe);
  return out;
}

std::string findVerilator(const std::string& configured) {
  const std::string given = envOr("STEREO_VERILATOR", configured);
  if (given.empty()) return "";
  if (given.find('/') != std::string::npos) return ::access(given.c_str(), X_OK) == 0 ? given : "";
  const std::string path = envOr("PATH", "/usr/bin:/bin");
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (fs::path(dir.empty() ? "." : dir) / given).string();
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

// The design files in hdl/files.f's order, and the headers they include (every .vh in hdl/): the cache key reads
// both, the Verilator run takes the design files.
std::vector<fs::path> verilogSources(const std::string& hdl_dir) {
  std::vector<fs::path> files;
  for (const std::string& f : synth::hdlDesignFiles(hdl_dir)) files.emplace_back(f);
  return files;
}

std::vector<fs::path> verilogHeaders(const std::string& hdl_dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(hdl_dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".vh") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::uint64_t fnv1a(const std::string& data, std::uint64_t h = 1469598103934665603ULL) {
  for (unsigned char c : data) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::string configName(const stereo::PipelineConfig& c) {
  std::string name = "w" + std::to_string(c.sad.window) + "_d" + std::to_string(c.sad.disparities) + "_p" +
                     std::to_string(c.parallel_units) + "_mw" + std::to_string(c.max_width);
  if (c.sad.census()) name += "_census" + std::to_string(c.sad.census_window);
  if (c.sad.lrCheck()) name += "_lr" + std::to_string(c.sad.lr_check);
  if (c.sad.medianFilter()) name += "_median" + std::to_string(c.sad.median);
  if (c.sad.sgm())
    name += "_sgm" + std::to_string(c.sad.sgm_paths) + "_p" + std::to_string(c.sad.sgm_p1) + "_" +
            std::to_string(c.sad.sgm_p2);
  return name;
}

std::string tail(const fs::path& log, std::size_t lines) {
  std::ifstream in(log);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::string out;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) out += all[i] + "\n";
  return out;
}

// Runs Verilator on hdl/ with the configuration's parameters and links the plugin; returns false on failure.
bool build(const stereo::PipelineConfig& c, const Toolchain& t, const fs::path& dir) {
  std::ostringstream cmd;
  cmd << "cd " << quote(dir.string()) << " && SYSTEMC_INCLUDE=" << quote(t.systemc_include)
      << " SYSTEMC_LIBDIR=" << quote(t.systemc_libdir);
  if (!findVerilator("ccache").empty()) cmd << " OBJCACHE=ccache";
  cmd << " " << quote(t.verilator) << " " << kVerilatorFlags << " -CFLAGS " << quote(std::string(kCompileFlags) +
                                                                                      " -I" + t.plugin_dir)
      << " -LDFLAGS -shared --top-module stereo_top -GWINDOW=" << c.sad.window
      << " -GDISPARITIES=" << c.sad.disparities << " -GPARALLEL_UNITS=" << c.parallel_units
      << " -GMAX_WIDTH=" << c.max_width << " -GCOST=" << (c.sad.census() ? 1 : 0)
      << " -GCENSUS_WINDOW=" << (c.sad.census() ? c.sad.census_window : 5)
      << " -GLR_CHECK=" << (c.sad.lrCheck() ? c.sad.lr_check : -1)
      << " -GMEDIAN=" << (c.sad.medianFilter() ? c.sad.median : 0) << " -GAGGREGATION=" << (c.sad.sgm() ? 1 : 0);
  if (c.sad.sgm())
    cmd << " -GSGM_PATHS=" << c.sad.sgm_paths << " -GSGM_P1=" << c.sad.sgm_p1 << " -GSGM_P2=" << c.sad.sgm_p2;
  cmd << " -I" << quote(t.hdl_dir);
  for (const fs::path& f : verilogSources(t.hdl_dir)) cmd << " " << quote(f.string());
  cmd << " --exe " << quote((fs::path(t.plugin_dir) / "hdl_plugin.cpp").string())
      << " -o libstereo_hdl.so --Mdir obj --build -j 2 > build.log 2>&1";
  if (std::system(cmd.str().c_str()) != 0) return false;
  std::error_code ec;
  fs::rename(dir / "obj" / "libstereo_hdl.so", dir / "libstereo_hdl.so", ec);
  if (ec) return false;
  fs::remove_all(dir / "obj", ec);  // the objects are in ccache; the entry keeps the plugin and the log
  return true;
}

}  // namespace

Toolchain defaultToolchain() {
  Toolchain t;
#ifdef STEREO_HDL_VERILATOR
  t.verilator = STEREO_HDL_VERILATOR;
#else
  t.verilator = "verilator";
#endif
#ifdef STEREO_HDL_SOURCE_DIR
  t.hdl_dir = STEREO_HDL_SOURCE_DIR;
#endif
#ifdef STEREO_HDL_PLUGIN_DIR
  t.plugin_dir = STEREO_HDL_PLUGIN_DIR;
#endif
#ifdef STEREO_HDL_CACHE_DIR
  t.cache_dir = STEREO_HDL_CACHE_DIR;
#endif
#ifdef STEREO_SYSTEMC_INCLUDE
  t.systemc_include = STEREO_SYSTEMC_INCLUDE;
#endif
#ifdef STEREO_SYSTEMC_LIBDIR
  t.systemc_libdir = STEREO_SYSTEMC_LIBDIR;
#endif
  t.verilator = findVerilator(t.verilator);
  t.hdl_dir = envOr("STEREO_HDL_DIR", t.hdl_dir);
  t.cache_dir = envOr("STEREO_HDL_CACHE_DIR", t.cache_dir);
  return t;
}

void checkSupported(const stereo::PipelineConfig& config, const Toolchain& tools) {
  if (config.openCvMode())
    throw stereo::ConfigError(
        "--model hdl/lockstep: the OpenCV mode's blocks (prefilter, texture, uniqueness, sub-pixel, left-right "
        "check) are not in the HDL yet; use --mode sad");
  if (config.sad.holeFill())
    throw stereo::ConfigError("--model hdl/lockstep: the Verilog twin has no hole fill (--model systemc runs it)");
  if (config.sad.window < stereo::Limits::kMinWindow)
    throw stereo::ConfigError("--model hdl/lockstep: the Verilog twin's window is 3..31 (window " +
                              std::to_string(config.sad.window) + " runs in --model systemc)");
  if (tools.verilator.empty())
    throw stereo::ConfigError("--model hdl/lockstep needs verilator, which is not installed (tools/setup.sh "
                              "installs it)");
  if (tools.hdl_dir.empty() || !fs::exists(fs::path(tools.hdl_dir) / "stereo_top.v"))
    throw stereo::ConfigError("--model hdl/lockstep: the Verilog sources are missing (no stereo_top.v in '" +
                              tools.hdl_dir + "')");
  if (tools.cache_dir.empty()) throw stereo::ConfigError("--model hdl/lockstep: no cache folder (set STEREO_HDL_CACHE_DIR)");
}

std::string entryDir(const stereo::PipelineConfig& config, const Toolchain& t) {
  std::uint64_t h = fnv1a(kVerilatorFlags);
  h = fnv1a(kCompileFlags, h);
  h = fnv1a(std::to_string(kAbiVersion), h);
  h = fnv1a(commandOutput(quote(t.verilator) + " --version 2>/dev/null"), h);
  h = fnv1a(readFile(fs::path(t.hdl_dir) / synth::kHdlFileList), h);
  for (const fs::path& f : verilogSources(t.hdl_dir)) h = fnv1a(f.filename().string() + readFile(f), h);
  for (const fs::path& f : verilogHeaders(t.hdl_dir)) h = fnv1a(f.filename().string() + readFile(f), h);
  for (const char* f : {"hdl_plugin.cpp", "hdl_plugin.hpp"}) h = fnv1a(readFile(fs::path(t.plugin_dir) / f), h);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return (fs::path(t.cache_dir) / (configName(config) + "_" + std::string(hex, 12))).string();
}

std::shared_ptr<Plugin> Plugin::load(const stereo::PipelineConfig& config, bool progress, const Toolchain& t) {
  config.validate();
  checkSupported(config, t);
  const fs::path entry = entryDir(config, t);
  const fs::path so = entry / "libstereo_hdl.so";
  auto plugin = std::make_shared<Plugin>();
  std::error_code ec;
  if (!fs::exists(so)) {
    fs::create_directories(t.cache_dir, ec);
    const std::string lock_path = entry.string() + ".lock";
    const int lock = ::open(lock_path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    if (lock < 0) throw std::runtime_error("cannot create the HDL cache lock " + lock_path);
    ::flock(lock, LOCK_EX);  // another process building the same entry finishes first
    if (!fs::exists(so)) {
      const auto t0 = std::chrono::steady_clock::now();
      if (progress)
        std::fprintf(stderr, "stereo_tb: Verilating and compiling stereo_top for %s (first use of this "
                             "configuration) into %s ...\n", configName(config).c_str(), entry.string().c_str());
      const fs::path tmp = entry.string() + ".tmp" + std::to_string(::getpid());
      fs::remove_all(tmp, ec);
      fs::create_directories(tmp, ec);
      const bool ok = build(config, t, tmp);
      if (!ok) {
        const std::string log = (tmp / "build.log").string();
        const std::string last = tail(tmp / "build.log", 15);
        ::flock(lock, LOCK_UN);
        ::close(lock);
        throw std::runtime_error("building the Verilated stereo_top failed (log: " + log + "):\n" + last);
      }
      fs::rename(tmp, entry, ec);
      if (ec) fs::remove_all(tmp, ec);  // someone else's complete entry is already there
      plugin->built_now_ = true;
      plugin->build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (progress) std::fprintf(stderr, "stereo_tb: built in %.1f s\n", plugin->build_seconds_);
    }
    ::flock(lock, LOCK_UN);
    ::close(lock);
  }
  void* handle = ::dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) throw std::runtime_error(std::string("cannot load ") + so.string() + ": " + ::dlerror());
  // The plugin stays loaded for the life of the process: SystemC keeps pointers into it.
  plugin->create_ = reinterpret_cast<StereoHdlCreateFn>(::dlsym(handle, "stereo_hdl_create"));
  if (plugin->create_ == nullptr) throw std::runtime_error(so.string() + " has no stereo_hdl_create");
  plugin->path_ = so.string();
  return plugin;
}

std::unique_ptr<Instance> Plugin::create(const char* name, const PortSignals& ports) const {
  std::unique_ptr<Instance> instance(create_(kAbiVersion, name, &ports));
  if (!instance) throw std::runtime_error(path_ + ": the plugin refused the testbench's interface version");
  return instance;
}

}  // namespace tb::hdl
