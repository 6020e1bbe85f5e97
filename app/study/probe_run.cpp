#include "app/study/probe_run.hpp"

#include <chrono>
#include <cmath>
#include <random>

#include "app/run/world_builder.hpp"
#include "app/study/probes/probe_kind.hpp"
#include "sim/error.hpp"

namespace fracture::app {

double Quantity::error() const {
  if (exact == 0) return std::abs(measured);
  return std::abs(measured - exact) / std::abs(exact);
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::size_t probedBody(const Scene& scene, const ProbeSpec& p) {
  if (p.body.empty()) return 0;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b)
    if (scene.bodies[b].name == p.body) return b;
  throw inputError(p.where + ": measure.body names no body of the scene: '" + p.body + "'");
}

// Runs `stage`; an unstable set-up or run is reported in `result` (false), not thrown.
template <class Stage>
bool reportingInstability(ProbeResult& result, Stage&& stage) {
  try {
    stage();
    return true;
  } catch (const Error& err) {
    if (err.kind() != ErrorKind::Unstable) throw;
    result.failure = err.what();
    result.unstable = true;
    return false;
  }
}

// The settings' overrides of the scene's integrator, mesh size and step.
void applySettings(Scene& scene, const ProbeSettings& settings) {
  if (settings.integrator) scene.integrator = *settings.integrator;
  if (settings.meshSize > 0)
    for (BodySpec& body : scene.bodies) body.meshSize = settings.meshSize;
  if (settings.stepFactor > 0) {
    scene.timeStep = 0;
    scene.safety = settings.stepFactor;  // World::automaticStep = safety x bound; > 1 allowed here
  }
}

// A 1e-9 relative random perturbation of the free nodes (ProbeSettings::seedAllModes).
void seedAllModes(ProbedRun& r) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1e-9 * r.length, 1e-9 * r.length);
  for (std::size_t n = 0; n < r.mesh.nodeCount(); ++n)
    if (!r.mesh.fixed[n]) r.mesh.world[n] += sim::Vec3(u(rng), u(rng), u(rng));
}

// The run's length: the scene's duration unless the kind sets another; a stability
// trial runs exactly maxSteps, whatever the probe's own length (a barely unstable step
// needs many steps to show).
void planRun(ProbedRun& r, ProbeKind& kind, const ProbeSettings& settings) {
  r.endTime = r.scene.duration;
  for (const ObstacleSpec& o : r.scene.obstacles)
    if (o.type == ObstacleSpec::Type::Plane) {
      r.groundNormal = o.ground.normal;
      break;
    }
  kind.plan(r);
  r.startCentre = centreOfMass(r.world);
  r.trial = settings.maxSteps > 0;
  if (r.trial) r.endSteps = settings.maxSteps, r.endTime = INFINITY;
}

void stepToTheEnd(ProbedRun& r, ProbeKind& kind) {
  sim::World& world = r.world;
  while (world.time < r.endTime * (1 - 1e-12) && (r.endSteps == 0 || world.steps < r.endSteps)) {
    kind.beforeStep(r);
    world.step();
    kind.afterStep(r);
  }
}

}  // namespace

ProbeResult runProbe(Scene scene, const ProbeSettings& settings) {
  ProbeSpec probe;
  probe.type = ProbeSpec::Type::CentreOfMass;
  if (scene.measure) probe = *scene.measure;
  const std::unique_ptr<ProbeKind> kind = makeProbeKind(probe);
  const std::size_t b = probedBody(scene, probe);
  applySettings(scene, settings);
  const sim::Material& mat = scene.materials.at(scene.bodies[b].material);

  ProbeResult result;
  const auto buildStart = Clock::now();
  BuiltWorld built;
  const auto build = [&] { built = buildWorld(scene, BuildOptions{.structuredBoxes = settings.structured}); };
  if (!reportingInstability(result, build)) return result;
  sim::TetMesh& mesh = built.world.bodies[b].mesh;
  ProbedRun r{scene, probe, b, built.world, mesh, extentOf(mesh)};
  r.length = r.ext.maxX - r.ext.minX;
  r.e = mat.youngsModulus(), r.nu = mat.poissonRatio(), r.rho = mat.density;
  kind->setInitialConditions(r);
  if (settings.seedAllModes) seedAllModes(r);
  // Re-initialize after the probe's initial conditions (forces, monitor).
  if (!reportingInstability(result, [&] { r.world.initialize(); })) return result;
  result.buildSeconds = since(buildStart);
  result.step = r.world.timeStep();
  result.stableBound = r.world.stableStepBound().step;
  result.elements = r.mesh.elementCount();
  r.ground = built.parts.grounds.empty() ? nullptr : built.parts.grounds.front();
  planRun(r, *kind, settings);
  const auto runStart = Clock::now();
  reportingInstability(result, [&] { stepToTheEnd(r, *kind); });
  result.seconds = since(runStart);
  result.steps = r.world.steps;
  kind->addQuantities(r, result);
  return result;
}

}  // namespace fracture::app
