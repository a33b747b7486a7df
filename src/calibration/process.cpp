#include "calibration/process.h"

#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>

extern char **environ;

namespace crush {

int run_program(const std::vector<std::string> &argv, const std::string &cwd) {
  if (argv.empty()) throw std::invalid_argument("run_program: no program given");
  std::vector<char *> args;
  for (const std::string &a : argv) args.push_back(const_cast<char *>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot run " + argv[0] + " (is it installed?)");
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) throw std::runtime_error("lost the process of " + argv[0]);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace crush
