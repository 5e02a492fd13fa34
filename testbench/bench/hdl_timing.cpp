#include "hdl_timing.hpp"

#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "hdl_model.hpp"

namespace bench {

namespace {

double cpuNow() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

HdlTiming timeHdl(const stereo::PipelineConfig& config, const std::vector<tb::Frame>& frames) {
  tb::hdl::checkSupported(config, tb::hdl::defaultToolchain());
  int fd[2];
  if (::pipe(fd) != 0) throw std::runtime_error("stereo_bench --hdl: pipe failed");
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("stereo_bench --hdl: fork failed");
  if (pid == 0) {
    ::close(fd[0]);
    HdlTiming t;
    try {
      // Build (or find) the plugin first, so neither timer sees Verilator or the compiler.
      t.build_seconds = tb::hdl::Plugin::load(config)->buildSeconds();
      tb::SimOptions options;
      options.config = config;
      options.model = tb::Model::kHdl;
      const double c0 = cpuNow();
      const tb::SimResult r = tb::runSimulation(options, frames);
      t.cpu_seconds = cpuNow() - c0;
      t.passed = r.passed();
      t.simulated_cycles = r.simulated_cycles;
      t.wall_seconds = r.wall_seconds;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "stereo_bench: HDL run: %s\n", e.what());
      ::_exit(3);
    }
    const ssize_t n = ::write(fd[1], &t, sizeof t);
    ::_exit(n == static_cast<ssize_t>(sizeof t) ? 0 : 3);
  }
  ::close(fd[1]);
  HdlTiming t;
  const ssize_t n = ::read(fd[0], &t, sizeof t);
  ::close(fd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (n != static_cast<ssize_t>(sizeof t) || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("stereo_bench --hdl: the HDL simulation (child process) failed");
  return t;
}

}  // namespace bench
