#include "stereo/process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <system_error>

#include "stereo/errors.hpp"

extern char** environ;

namespace stereo {

ScratchDir::ScratchDir(const std::filesystem::path& parent, const std::string& prefix) {
  std::string templ = (parent / (prefix + "XXXXXX")).string();
  if (::mkdtemp(templ.data()) == nullptr) throw InputError("cannot create a folder in " + parent.string());
  path_ = templ;
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

namespace {

// A null-terminated array of pointers into `strings`, as exec wants it.
std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

}  // namespace

int runProgram(const ChildProcess& child) {
  std::vector<std::string> argv_strings{child.program};
  argv_strings.insert(argv_strings.end(), child.args.begin(), child.args.end());
  std::vector<std::string> env_strings = child.extra_env;  // getenv() finds the first of a repeated name
  for (char** e = environ; *e != nullptr; ++e) env_strings.emplace_back(*e);
  std::vector<char*> argv = pointers(argv_strings), envp = pointers(env_strings);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!child.working_dir.empty()) posix_spawn_file_actions_addchdir_np(&actions, child.working_dir.c_str());
  posix_spawn_file_actions_addopen(&actions, 1, child.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (child.stderr_path.empty())
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  else
    posix_spawn_file_actions_addopen(&actions, 2, child.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, child.program.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw InputError("cannot run '" + child.program + "'");
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace stereo
