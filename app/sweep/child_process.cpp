#include "app/sweep/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "sim/error.hpp"

extern char** environ;

namespace fracture::app {

pid_t startChild(const std::vector<std::string>& argv, const std::string& logPath) {
  if (argv.empty()) throw Error(ErrorKind::Output, "startChild: no program");
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int log = ::open(logPath.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw Error(ErrorKind::Output, logPath + ": cannot open the log: " + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, log, STDERR_FILENO);
  // Its own process group: a Ctrl-C at the terminal reaches the sweep alone, which
  // passes one SIGTERM on (a second signal would stop a run before its checkpoint).
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = -1;
  const int failed = ::posix_spawnp(&pid, args[0], &actions, &attributes, args.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  ::close(log);
  if (failed != 0) throw Error(ErrorKind::Output, argv[0] + ": cannot start it: " + std::strerror(failed));
  return pid;
}

std::optional<ChildExit> reapChild() {
  int status = 0;
  pid_t pid;
  while ((pid = ::waitpid(-1, &status, WNOHANG)) < 0 && errno == EINTR) {
  }
  if (pid <= 0) return std::nullopt;
  ChildExit e;
  e.pid = pid;
  e.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
  return e;
}

void stopChild(pid_t pid) {
  if (pid > 0) ::kill(pid, SIGTERM);
}

}  // namespace fracture::app
