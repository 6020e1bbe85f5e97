#include "app/sweep/variant_pool.hpp"

#include <chrono>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "app/run/atomic_file.hpp"
#include "app/run/run_guard.hpp"
#include "app/sweep/child_process.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

struct Attempt {
  std::size_t slot;  // into indices
  bool resume;
};

struct Running {
  Attempt attempt;
  Clock::time_point start;
  long long logFrom;  // the log's size when this attempt started
};

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const std::string& a : args) s += (s.empty() ? "" : " ") + a;
  return s;
}

class Pool {
public:
  Pool(const SweepSpec& sweep, const std::vector<std::size_t>& indices, const VariantRunOptions& o, std::ostream& out)
      : sweep_(sweep), indices_(indices), o_(o), out_(out), codes_(indices.size(), -1) {}

  void start(const Attempt& a) {
    const SweepVariant& v = sweep_.variants[indices_[a.slot]];
    const std::string log = logPath(sweep_, v);
    const std::vector<std::string> args = runArguments(sweep_, v, o_, a.resume);
    std::error_code ec;
    const long long from = fs::exists(log, ec) ? static_cast<long long>(fs::file_size(log, ec)) : 0;
    {
      std::ofstream note(log, std::ios::app);
      note << "== fracture sweep: " << joined(args) << "\n";
    }
    const long long logFrom = fs::exists(log, ec) ? static_cast<long long>(fs::file_size(log, ec)) : from;
    const pid_t pid = startChild(args, log);
    running_[pid] = {a, Clock::now(), logFrom};
    out_ << v.name << ": " << (a.resume ? "resuming from its checkpoint" : "started") << "\n" << std::flush;
  }

  // A child has exited: record it, or retry a refused resume from the start.
  void finish(const ChildExit& e, std::deque<Attempt>& queue, bool interrupted) {
    const auto it = running_.find(e.pid);
    if (it == running_.end()) return;
    const Running r = it->second;
    running_.erase(it);
    const SweepVariant& v = sweep_.variants[indices_[r.attempt.slot]];
    const std::string message = lastErrorLine(logPath(sweep_, v), r.logFrom);
    VariantStatus s = readVariantStatus(statusPath(sweep_, v));
    s.present = true;
    s.exitCode = e.exitCode;
    s.message = e.exitCode == 0 ? "" : message;
    s.seconds += std::chrono::duration<double>(Clock::now() - r.start).count();
    ++s.attempts;
    s.scene = sceneHash(v);
    writeVariantStatus(statusPath(sweep_, v), s);
    codes_[r.attempt.slot] = e.exitCode;
    // A checkpoint of another build or scene is refused (exit 2): start the variant over.
    if (e.exitCode == 2 && r.attempt.resume && !interrupted) {
      out_ << v.name << ": its checkpoint was refused (" << message << "); starting it over\n";
      queue.push_front({r.attempt.slot, false});
      return;
    }
    if (e.exitCode == 0)
      out_ << v.name << ": done (" << s.seconds << " s)\n";
    else
      out_ << v.name << ": exit " << e.exitCode << (message.empty() ? "" : ": " + message) << "\n";
    out_ << std::flush;
  }

  std::vector<int> run(int jobs) {
    std::deque<Attempt> queue;
    for (std::size_t i = 0; i < indices_.size(); ++i)
      queue.push_back({i, hasCheckpoint(sweep_, sweep_.variants[indices_[i]])});
    const InterruptGuard guard;
    bool stopping = false;
    while (!queue.empty() || !running_.empty()) {
      if (guard.flag()->load() && !stopping) {
        stopping = true;
        queue.clear();
        for (const auto& [pid, r] : running_) stopChild(pid);
      }
      while (!stopping && !queue.empty() && int(running_.size()) < jobs) {
        start(queue.front());
        queue.pop_front();
      }
      if (const auto e = reapChild())
        finish(*e, queue, stopping);
      else
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (stopping)
      throw Error(ErrorKind::Interrupted,
                  "the sweep was interrupted; its variants kept their checkpoints: run the same command again to "
                  "finish only the unfinished ones");
    return codes_;
  }

private:
  const SweepSpec& sweep_;
  const std::vector<std::size_t>& indices_;
  const VariantRunOptions& o_;
  std::ostream& out_;
  std::vector<int> codes_;
  std::map<pid_t, Running> running_;
};

}  // namespace

std::vector<int> runVariants(const SweepSpec& sweep, const std::vector<std::size_t>& indices,
                             const VariantRunOptions& options, int jobs, std::ostream& out) {
  ensureDirectory((fs::path(sweep.output) / "logs").string());
  ensureDirectory((fs::path(sweep.output) / "status").string());
  return Pool(sweep, indices, options, out).run(std::max(1, jobs));
}

}  // namespace fracture::app
