#pragma once
// What one fuzz input means to each loader. Shared by the libFuzzer targets in this
// folder and by tests/end_to_end/fuzz_regression_test.cpp (built with g++ in the normal
// suite), so a kept input replays exactly the code path that found it.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <string_view>

#include "app/cli/command_line.hpp"
#include "app/mesh_io/meshing.hpp"
#include "app/scene/scene.hpp"
#include "app/mesh_io/tet_file.hpp"
#include "app/run/world_builder.hpp"
#include "sim/error.hpp"

namespace fracture::fuzz {

// Relative mesh paths in a fuzzed scene resolve from scenes/, so `path:
// stability/sliver.node` reaches a real file and its reader.
inline std::string scenePath() { return std::string(FRACTURE_SOURCE_DIR) + "/scenes/fuzz_input.yaml"; }

// The scene loader, then the readers of any tetrahedral-file bodies (cheap: no gmsh).
// Primitive and surface shapes are not meshed: gmsh's cost is not the loader's.
inline void loadSceneText(std::string_view text) {
  const app::Scene scene = app::parseScene(std::string(text), scenePath());
  for (const app::BodySpec& b : scene.bodies)
    if (b.shape.type == app::Shape::Type::TetFile) app::meshShape(b.shape, b.meshSize);
}

// A scene built into a world and stepped a little: the obstacle list, the start-overlap
// check, the contacts and the first steps, which loading alone does not reach. Only
// scenes whose bodies are tetrahedral files (no gmsh) of at most kWorldElements elements
// are built; the rest only load. The run may stop as unstable (a stop with its cause,
// exit 3): that is an outcome a user can see, not a crash.
inline constexpr std::size_t kWorldElements = 2000;
inline constexpr int kWorldSteps = 20;
inline void buildAndStepSceneText(std::string_view text) {
  app::Scene scene = app::parseScene(std::string(text), scenePath());
  std::size_t elements = 0;
  for (const app::BodySpec& b : scene.bodies) {
    if (b.shape.type != app::Shape::Type::TetFile) return;
    elements += app::meshShape(b.shape, b.meshSize).elements.size();
  }
  if (elements > kWorldElements) return;
  app::BuiltWorld built = app::buildWorld(scene);
  for (int i = 0; i < kWorldSteps && built.world.time < scene.duration; ++i) built.world.step();
}

// A command line: one argument per line of the input, after the program name; parsed,
// never run. A refusal (exit 2) becomes the input error with the message it printed,
// so a refusal that says nothing fails the contract below.
inline void parseCommandLineText(std::string_view text) {
  std::vector<std::string> args{"fracture"};
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    args.emplace_back(text.substr(at, end - at));
    at = end + 1;
  }
  app::CommandLine line("fracture");
  std::ostringstream out, err;
  const auto code = line.parse(args, out, err);
  if (code && *code != 0) throw Error(ErrorKind::Input, err.str());
}

// A gmsh .msh file, read and validated as a body's mesh would be.
inline void loadMshText(std::string_view text) {
  app::RawTetMesh mesh = app::parseGmshMsh4(text, "fuzz.msh", 1.0);
  app::validateTetMesh(mesh, "fuzz.msh");
}

// TetGen needs two files: the input is the .node text, a line "@ele", then the .ele
// text (an input without the marker is a .node file with an empty .ele).
inline constexpr std::string_view kEleMarker = "\n@ele\n";
inline void loadTetGenText(std::string_view text) {
  const std::size_t at = text.find(kEleMarker);
  const std::string_view node = text.substr(0, at);
  const std::string_view ele = at == std::string_view::npos ? std::string_view() : text.substr(at + kEleMarker.size());
  app::RawTetMesh mesh = app::parseTetGen(node, "fuzz.node", ele, "fuzz.ele", 1.0);
  app::validateTetMesh(mesh, "fuzz.node");
}

// The contract every input must keep: load, or end in the one input error with a
// message. Anything else (another exception, another error kind, an empty message)
// aborts, which libFuzzer reports as a crash and saves the input.
template <class Load>
void expectLoadOrInputError(Load&& load, bool unstableAllowed = false) {
  try {
    load();
  } catch (const Error& e) {
    const bool allowed = e.kind() == ErrorKind::Input || (unstableAllowed && e.kind() == ErrorKind::Unstable);
    if (allowed && e.what()[0] != '\0') return;
    std::fprintf(stderr, "fuzz: error of kind %d (not Input) or without a message: '%s'\n", e.exitCode(), e.what());
    std::abort();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: exception other than fracture::Error: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz: a non-std exception escaped\n");
    std::abort();
  }
}

}  // namespace fracture::fuzz
