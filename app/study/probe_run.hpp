#pragma once
// Runs a benchmark scene (one with a `measure:` section) once, headless (no renderer,
// no output files), and returns what it measured beside the exact answer.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "app/scene/scene.hpp"

namespace fracture::app {

struct ProbeSettings {
  std::optional<sim::Integrator> integrator;  // default: the scene's
  double stepFactor = 0;  // step = factor x World::stableStepBound(); 0: the scene's step
  double meshSize = 0;    // m, for every body; 0: the scene's
  long long maxSteps = 0; // > 0: run exactly this many steps (stability trials); 0: the probe's length
  // Adds a 1e-9 relative random perturbation to the initial positions, so that every
  // mode, the stiffest included, starts above rounding (stability bisection).
  bool seedAllModes = false;
  // Box bodies get app/mesh_io/structured_box.hpp's regular mesh instead of gmsh's, so that
  // mesh refinement is uniform (clean spatial convergence orders): BuildOptions.
  bool structured = false;
};

struct Quantity {
  std::string name, unit;
  double measured = std::numeric_limits<double>::quiet_NaN();
  double exact = std::numeric_limits<double>::quiet_NaN();  // NaN: no exact answer
  // |measured - exact| / |exact|, or |measured| when the exact answer is 0.
  double error() const;
};

struct ProbeResult {
  std::vector<Quantity> quantities;
  double seconds = 0;       // wall-clock time of the stepping loop (meshing excluded), s
  double buildSeconds = 0;  // meshing and set-up, s
  long long steps = 0;
  double step = 0;          // s
  double stableBound = 0;   // World::stableStepBound().step, s
  std::size_t elements = 0; // of the measured body
  std::string failure;      // empty: ran to the end; else why it stopped
  bool unstable = false;    // stopped by the stability monitor (or no stable step exists)
};

// Throws Error(Input) when the scene has no `measure:` section or does not fit it
// (for example a cantilever that is not a box). Unstable runs are reported, not thrown.
ProbeResult runProbe(Scene scene, const ProbeSettings& settings);

}  // namespace fracture::app
