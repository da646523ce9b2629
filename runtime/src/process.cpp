#include "hybridyn/process.hpp"

#include <cerrno>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

extern char** environ;

namespace hybridyn {

ProcessResult run_process(const std::vector<std::string>& args, const std::string& log, const std::string& directory,
                          bool append) {
  ProcessResult r;
  if (args.empty()) {
    r.spawn_error = EINVAL;
    return r;
  }
  std::vector<std::string> store = args;
  std::vector<char*> argv;
  for (auto& a : store) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  // The log first, then the folder: a relative log path means the same file
  // as it does to the caller.
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC), 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  if (!directory.empty()) posix_spawn_file_actions_addchdir_np(&fa, directory.c_str());
  pid_t pid = 0;
  r.spawn_error = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (r.spawn_error != 0) return r;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) {
      r.spawn_error = errno;
      return r;
    }
  r.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace hybridyn
