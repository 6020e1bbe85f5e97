#include "app/sweep/sweep_command.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <thread>

#include "app/run/subprocess.hpp"
#include "app/sweep/slurm_runner.hpp"
#include "app/sweep/sweep_sheet.hpp"
#include "app/sweep/sweep_table.hpp"
#include "app/sweep/variant_pool.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace fs = std::filesystem;

CLI::App* addSweepCommand(CLI::App& cli, SweepOptions& o) {
  CLI::App* cmd = cli.add_subcommand("sweep", "run a scene's variants (a list or grid of keys) here or on Slurm, "
                                              "then one table and one contact sheet");
  cmd->add_option("sweep", o.sweep, "sweep file (YAML: base, list, grid, names)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--output,-o", o.output, "the sweep's folder (default: the sweep file's, out/<name>)");
  cmd->add_option("--runner", o.runner, "local (default) or slurm (one job array)")
      ->check(CLI::IsMember({"local", "slurm"}));
  cmd->add_option("--jobs,-j", o.jobs, "local: variants run at once (default: the core count)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--frames", o.frames, "simulate this many frames of every variant")->check(CLI::Range(0, 2000000000));
  cmd->add_flag("--no-render", [r = &o](std::size_t) { r->render = false; }, "no pictures (PLY and the log only)");
  cmd->add_option("--checkpoint-every", o.checkpointEvery, "checkpoint every N frames (default 1: a killed sweep "
                                                           "loses at most a frame per variant)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--sheet-frames", o.sheetFrames, "pictures per row of the contact sheet (default 6)")
      ->check(CLI::Range(1, 50));
  cmd->add_flag("--gather", o.gatherOnly, "only gather the table and contact sheet of what has run");
  cmd->add_flag("--no-wait", [r = &o](std::size_t) { r->wait = false; }, "slurm: submit and return (gather later "
                                                                          "with --gather)");
  cmd->add_option("--partition", o.partition, "slurm: sbatch --partition");
  cmd->add_option("--time", o.time, "slurm: sbatch --time, per variant (e.g. 30, 2:00:00)");
  cmd->add_option("--mem", o.mem, "slurm: sbatch --mem, per variant (e.g. 2G)");
  cmd->add_option("--cpus-per-task", o.cpusPerTask, "slurm: sbatch --cpus-per-task")->check(CLI::PositiveNumber);
  cmd->add_flag("--render-tasks", o.renderTasks, "slurm: simulate without pictures, then render the frames as a "
                                                 "second array of `fracture render DIR --frames A:B` tasks");
  cmd->add_option("--frames-per-task", o.framesPerTask, "slurm: frames per render task (default 10)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--task", o.task, "run one variant by index (what a Slurm array task runs)")
      ->check(CLI::Range(0, 2000000000));
  cmd->add_option("--render-task", o.renderTask, "render one chunk of frames by index (a Slurm render task)")
      ->check(CLI::Range(0, 2000000000));
  return cmd;
}

namespace {

// This executable, for the children and the Slurm tasks (argv[0] may be relative).
std::string selfPath() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("fracture") : self.string();
}

int cores() { return std::max(1, int(std::thread::hardware_concurrency())); }

VariantRunOptions runOptions(const SweepOptions& o) {
  VariantRunOptions r;
  r.program = selfPath();
  r.frames = o.frames;
  r.render = o.render && !(o.runner == "slurm" && o.renderTasks);
  r.checkpointEvery = o.checkpointEvery;
  return r;
}

std::vector<std::size_t> unfinished(const SweepSpec& sweep, const VariantRunOptions& run, std::ostream& out) {
  std::vector<std::size_t> todo;
  std::string done;
  for (std::size_t i = 0; i < sweep.variants.size(); ++i)
    if (variantDone(sweep, sweep.variants[i], run))
      done += (done.empty() ? "" : ", ") + sweep.variants[i].name;
    else
      todo.push_back(i);
  if (!done.empty()) out << "done already, skipped: " << done << "\n";
  return todo;
}

// The table and the contact sheet; 0 when every variant finished, else the first
// failed (or unfinished) variant's exit code.
int gather(const SweepSpec& sweep, const VariantRunOptions& run, const SweepOptions& o) {
  const std::vector<SweepRow> rows = gatherRows(sweep, run);
  writeSweepTable(sweep, rows, std::cout);
  writeSweepSheet(sweep, run, {o.sheetFrames, 2}, std::cout);
  for (const SweepRow& r : rows)
    if (r.exitCode != 0 || r.lastFrame < r.plannedFrame) return r.exitCode > 0 ? r.exitCode : 1;
  return 0;
}

std::vector<std::string> taskCommand(const SweepOptions& o, const SweepSpec& sweep, const VariantRunOptions& run,
                                     const std::string& mode) {
  std::vector<std::string> c = {run.program, "sweep", fs::absolute(o.sweep).string(), "-o", sweep.output};
  if (o.frames >= 0) c.insert(c.end(), {"--frames", std::to_string(o.frames)});
  if (!run.render) c.push_back("--no-render");
  c.insert(c.end(), {"--checkpoint-every", std::to_string(o.checkpointEvery)});
  c.insert(c.end(), {"--frames-per-task", std::to_string(o.framesPerTask), mode});
  return c;
}

// The longest variant's last frame: every variant gets as many render chunks.
int lastFrameOfAll(const SweepSpec& sweep, const VariantRunOptions& run) {
  int last = 0;
  for (const SweepVariant& v : sweep.variants) last = std::max(last, plannedFrames(v, run));
  return last;
}

// A render task: `fracture render` of one chunk of one variant's frames (untested until
// `fracture render` is merged: it is built on another branch).
int renderTask(const SweepSpec& sweep, const VariantRunOptions& run, const SweepOptions& o) {
  const RenderChunk c = renderChunk(o.renderTask, lastFrameOfAll(sweep, run), o.framesPerTask);
  if (c.variant >= sweep.variants.size())
    throw inputError("--render-task " + std::to_string(o.renderTask) + ": past the last chunk");
  const SweepVariant& v = sweep.variants[c.variant];
  const int last = std::min(c.last, plannedFrames(v, run));  // variants may differ in length
  if (c.first > last) return 0;
  const std::vector<std::string> args = {run.program, "render", sweep.runFolder(v), "--frames",
                                         std::to_string(c.first) + ":" + std::to_string(last)};
  const ProgramResult r = runProgram(args, true);
  std::cout << r.output;
  return r.exitCode < 0 ? 1 : r.exitCode;
}

int slurmSweep(const SweepSpec& sweep, const VariantRunOptions& run, const SweepOptions& o) {
  const std::vector<std::size_t> todo = unfinished(sweep, run, std::cout);
  const int renderTasks =
      int(sweep.variants.size()) * renderChunksPerVariant(lastFrameOfAll(sweep, run), o.framesPerTask);
  SlurmOptions s{o.partition, o.time, o.mem, o.cpusPerTask, o.renderTasks, o.framesPerTask};
  const std::vector<std::string> ids = submitSweep(sweep, todo, taskCommand(o, sweep, run, "--task"),
                                                   taskCommand(o, sweep, run, "--render-task"), renderTasks, s,
                                                   std::cout);
  if (!o.wait) {
    std::cout << "gather when they have run with: fracture sweep " << o.sweep << " -o " << sweep.output
              << " --gather\n";
    return 0;
  }
  waitForJobs(ids, std::cout);
  return gather(sweep, run, o);
}

}  // namespace

int sweepCommand(const SweepOptions& o) {
  const SweepSpec sweep = loadSweep(o.sweep, o.output);
  const VariantRunOptions run = runOptions(o);
  writeVariantScenes(sweep);
  if (o.task >= 0) {
    if (std::size_t(o.task) >= sweep.variants.size())
      throw inputError("--task " + std::to_string(o.task) + ": the sweep has " +
                       std::to_string(sweep.variants.size()) + " variants (0 to " +
                       std::to_string(sweep.variants.size() - 1) + ")");
    const SweepVariant& v = sweep.variants[std::size_t(o.task)];
    if (variantDone(sweep, v, run)) {
      std::cout << v.name << ": done already\n";
      return 0;
    }
    return runVariants(sweep, {std::size_t(o.task)}, run, 1, std::cout).front();
  }
  if (o.renderTask >= 0) return renderTask(sweep, run, o);
  if (o.gatherOnly) return gather(sweep, run, o);
  if (o.runner == "slurm") return slurmSweep(sweep, run, o);
  const std::vector<std::size_t> todo = unfinished(sweep, run, std::cout);
  const int jobs = std::min<int>(o.jobs > 0 ? o.jobs : cores(), std::max<std::size_t>(1, todo.size()));
  VariantRunOptions local = run;
  local.threads = std::max(1, cores() / jobs);  // the cores shared out (same bits for any count)
  std::cout << "running " << todo.size() << " of " << sweep.variants.size() << " variants, " << jobs
            << " at once, in " << sweep.output << "\n";
  runVariants(sweep, todo, local, jobs, std::cout);
  return gather(sweep, run, o);
}

}  // namespace fracture::app
