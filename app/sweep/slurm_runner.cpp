#include "app/sweep/slurm_runner.hpp"

#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "app/run/atomic_file.hpp"
#include "app/run/subprocess.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace fs = std::filesystem;

namespace {

// Fixed text: every path and option reaches the task as an argument, never as script.
constexpr const char* kTaskScript =
    "#!/bin/sh\n"
    "# Written by fracture sweep: one task of a job array runs its arguments with the\n"
    "# array task id appended (a fracture sweep ... --task or --render-task command).\n"
    "exec \"$@\" \"$SLURM_ARRAY_TASK_ID\"\n";

std::string taskScript(const SweepSpec& sweep) {
  const std::string dir = (fs::path(sweep.output) / "slurm").string();
  ensureDirectory(dir);
  const std::string path = (fs::path(dir) / "array_task.sh").string();
  writeFileAtomically(path, kTaskScript);
  ::chmod(path.c_str(), 0755);
  return path;
}

std::string submit(std::vector<std::string> args, const std::string& script, const std::vector<std::string>& command) {
  args.push_back(script);
  args.insert(args.end(), command.begin(), command.end());
  if (!findProgram("sbatch"))
    throw inputError("--runner slurm: sbatch is not on PATH (install slurm-wlm, or run on a login node)");
  const ProgramResult r = runProgram(args, true);
  std::string out = r.output;
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  if (r.exitCode != 0)
    throw inputError("sbatch refused the sweep's job array (exit " + std::to_string(r.exitCode) + "): " + out);
  const std::size_t line = out.rfind('\n');
  std::string id = line == std::string::npos ? out : out.substr(line + 1);
  id = id.substr(0, id.find(';'));  // --parsable: "ID" or "ID;cluster"
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw Error(ErrorKind::Output, "sbatch printed no job id: " + out);
  return id;
}

std::vector<std::string> sbatchArguments(const SweepSpec& sweep, const SlurmOptions& o, const std::string& array,
                                         const std::string& what) {
  const fs::path log = fs::path(sweep.output) / "logs" / ("slurm_%A_%a" + what + ".out");
  std::vector<std::string> args = {"sbatch", "--parsable", "--array=" + array, "--job-name=" + sweep.name + what,
                                   "--output=" + log.string()};
  if (!o.partition.empty()) args.push_back("--partition=" + o.partition);
  if (!o.time.empty()) args.push_back("--time=" + o.time);
  if (!o.mem.empty()) args.push_back("--mem=" + o.mem);
  if (o.cpusPerTask > 0) args.push_back("--cpus-per-task=" + std::to_string(o.cpusPerTask));
  return args;
}

}  // namespace

int renderChunksPerVariant(int lastFrame, int framesPerTask) {
  return (lastFrame + 1 + framesPerTask - 1) / framesPerTask;
}

RenderChunk renderChunk(int id, int lastFrame, int framesPerTask) {
  const int chunks = renderChunksPerVariant(lastFrame, framesPerTask);
  RenderChunk c;
  c.variant = std::size_t(id / chunks);
  c.first = (id % chunks) * framesPerTask;
  c.last = std::min(lastFrame, c.first + framesPerTask - 1);
  return c;
}

std::vector<std::string> submitSweep(const SweepSpec& sweep, const std::vector<std::size_t>& indices,
                                     const std::vector<std::string>& taskCommand,
                                     const std::vector<std::string>& renderCommand, int renderTasks,
                                     const SlurmOptions& o, std::ostream& out) {
  ensureDirectory((fs::path(sweep.output) / "logs").string());
  const std::string script = taskScript(sweep);
  std::vector<std::string> ids;
  if (!indices.empty()) {
    std::string array;
    for (std::size_t i : indices) array += (array.empty() ? "" : ",") + std::to_string(i);
    ids.push_back(submit(sbatchArguments(sweep, o, array, ""), script, taskCommand));
    out << "submitted job array " << ids.back() << " (" << indices.size() << " variants)\n";
  }
  if (o.renderTasks && renderTasks > 0) {
    std::vector<std::string> args = sbatchArguments(sweep, o, "0-" + std::to_string(renderTasks - 1), "_render");
    if (!ids.empty()) args.push_back("--dependency=afterany:" + ids.front());
    ids.push_back(submit(args, script, renderCommand));
    out << "submitted render array " << ids.back() << " (" << renderTasks << " tasks of fracture render)\n";
  }
  return ids;
}

void waitForJobs(const std::vector<std::string>& ids, std::ostream& out) {
  if (ids.empty()) return;
  std::string list;
  for (const std::string& id : ids) list += (list.empty() ? "" : ",") + id;
  out << "waiting for Slurm jobs " << list << " (squeue every 2 s)\n" << std::flush;
  int failures = 0;
  while (true) {
    const ProgramResult r = runProgram({"squeue", "--noheader", "--jobs=" + list, "--format=%i"}, true);
    if (r.exitCode == 0 && r.output.find_first_not_of(" \n") == std::string::npos) return;
    // squeue refuses ids it no longer knows once they have left the queue (MinJobAge).
    if (r.exitCode != 0 && r.output.find("Invalid job id") != std::string::npos) return;
    if (r.exitCode != 0 && ++failures >= 15)
      throw Error(ErrorKind::Output, "squeue failed 15 times in a row: " + r.output);
    if (r.exitCode == 0) failures = 0;
    std::this_thread::sleep_for(std::chrono::seconds(2));
  }
}

}  // namespace fracture::app
