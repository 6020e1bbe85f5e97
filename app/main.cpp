// fracture: scene file in, simulated and rendered brittle fracture out.
#include <tbb/global_control.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "sim/error.hpp"

int main(int argc, char** argv) {
  using namespace fracture;
  CLI::App cli{"fracture: brittle fracture after O'Brien and Hodgins (1999), from a scene file to frames"};
  cli.set_version_flag("--version", FRACTURE_VERSION);
  cli.require_subcommand(1);
  int threads = 0;
  cli.add_option("--threads", threads, "worker threads (default: all cores); results are identical for any count")
      ->check(CLI::NonNegativeNumber);

  app::RunOptions run;
  CLI::App* runCmd = cli.add_subcommand("run", "simulate a scene and write its frames");
  runCmd->add_option("scene", run.scene, "scene file (YAML)")->required()->check(CLI::ExistingFile);
  runCmd->add_option("--output,-o", run.output, "output folder (default: the scene's, out/<name>)");
  runCmd->add_option("--frames", run.frames, "simulate this many frames instead of the scene's duration")
      ->check(CLI::NonNegativeNumber);
  runCmd->add_flag("--no-render", [&](std::size_t) { run.render = false; }, "skip rendering (no renderer starts)");
  runCmd->add_flag("--quiet,-q", run.quiet, "no progress output");
  runCmd->add_flag("--check-mesh", run.checkMesh, "check the mesh invariants after every frame");

  std::string checkScene;
  CLI::App* checkCmd = cli.add_subcommand("check", "validate a scene and print what a run would do");
  checkCmd->add_option("scene", checkScene, "scene file (YAML)")->required()->check(CLI::ExistingFile);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : 2;
  }
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
  try {
    if (*runCmd) return app::runCommand(run);
    if (*checkCmd) return app::checkCommand(checkScene, std::cout);
  } catch (const Error& e) {
    std::cerr << "fracture: " << e.what() << "\n";
    return e.exitCode();
  } catch (const std::exception& e) {
    std::cerr << "fracture: internal error: " << e.what() << "\n";
    return 70;
  }
  return 0;
}
