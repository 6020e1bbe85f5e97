#pragma once
// Child processes of a sweep (`fracture run` per variant, sbatch, squeue), started
// from an argument list with posix_spawnp (never through a shell) and waited for
// without blocking the parent's signal handling.
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace fracture::app {

// Starts argv[0] (looked up on PATH) with stdin from /dev/null and stdout and stderr
// appended to `logPath`. Throws Error(Output) when the log cannot be opened or the
// program cannot start.
pid_t startChild(const std::vector<std::string>& argv, const std::string& logPath);

struct ChildExit {
  pid_t pid = -1;
  int exitCode = -1;  // the exit status, or 128 + the signal that killed it
};

// The next child of this process that has exited, or nothing when none has yet.
std::optional<ChildExit> reapChild();

// Sends SIGTERM to a child (a `fracture run` checkpoints and exits 6 on it).
void stopChild(pid_t pid);

}  // namespace fracture::app
