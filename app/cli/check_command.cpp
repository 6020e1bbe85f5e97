#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "sim/toughness_field.hpp"

#include "app/cli/commands.hpp"
#include "app/scene/scene.hpp"
#include "app/run/world_builder.hpp"
#include "sim/fracture_threshold.hpp"
#include "sim/mass_scaling.hpp"
#include "sim/time_step.hpp"

namespace fracture::app {

namespace {
std::string toughnessText(const sim::Material& m) {
  if (!m.breakable()) return "unbreakable";
  std::ostringstream s;
  if (m.strength < std::numeric_limits<double>::infinity())
    s << "strength " << m.strength << " Pa";
  else if (m.fractureEnergy < std::numeric_limits<double>::infinity())
    s << "fracture_energy " << m.fractureEnergy << " J/m^2";
  else if (m.toughnessField == nullptr)
    s << "toughness " << m.toughness << " N at every node (the paper's)";
  else
    s << "toughness " << m.toughness << " N (the paper's)";
  if (m.toughnessField) {
    const sim::ToughnessFieldSettings& f = m.toughnessField->settings();
    s << ", times a toughness field (";
    const char* sep = "";
    if (f.spread > 0) {
      s << "random: spread " << f.spread << ", correlation length " << f.correlationLength << " m, seed " << f.seed;
      sep = "; ";
    }
    const auto count = [&](std::size_t n, const char* one, const char* many) {
      if (n == 0) return;
      s << sep << n << " " << (n > 1 ? many : one);
      sep = "; ";
    };
    count(f.weakPlanes.size(), "weak plane", "weak planes");
    count(f.weakPolylines.size(), "weak polyline", "weak polylines");
    count(f.boxes.size(), "box", "boxes");
    if (!f.surface.triangles.empty())
      s << sep << "surface factor on " << f.surface.triangles.size() << " triangles, " << f.surface.vertices.size()
        << " vertices";
    s << ")";
  }
  return s.str();
}

// What sets the step of the body that binds it: each term's share of omega_max^2, and
// the damping (the material's viscosity explicit or implicit, the contacts' dampers).
void printStepBoundTerms(std::ostream& out, const sim::World& world, std::size_t b) {
  if (b >= world.bodies.size()) return;
  std::size_t node = 0;
  const std::vector<sim::StepBoundTerm> terms = world.stepBoundTerms(b, &node);
  double total = 0, rate = 0, largest = 0;
  for (const auto& t : terms) {
    total += t.omegaSq;
    rate += t.dampingRate;
    largest += t.largest;
  }
  if (!(total > 0)) return;
  out << "    what sets it (body " << world.bodies[b].name << ", omega^2 in 1/s^2, the terms' sum at node " << node
      << ", which binds it):";
  for (const auto& t : terms)
    if (t.omegaSq > 0) out << " " << t.name << " " << t.omegaSq << " (" << std::lround(100 * t.omegaSq / total) << "%)";
  // Beside it, each term's largest anywhere: their sum was the bound before 2026-12-24.
  out << "; the terms' largest at any node:";
  for (const auto& t : terms)
    if (t.largest > 0) out << " " << t.name << " " << t.largest;
  std::ostringstream share;
  share.precision(3);
  share << total / largest;
  out << " (sum " << largest << ", " << share.str() << " of it)";
  const sim::Material& m = world.bodies[b].material;
  out << "; damping: viscosity ";
  if (!(m.dampingTime() > 0))
    out << "none";
  else
    out << m.dampingTime() << " s, "
        << (world.integrator == sim::Integrator::Imex ? "implicit (not in the bound)" : "explicit (in the bound)");
  if (rate > 0) out << ", contact dampers " << rate << " 1/s";
  out << "\n";
}

// The mesh's own stiffest elements against its typical one, and what a longer step would
// cost in added mass: each body's elements capped, on a copy, by the law mass scaling
// applies (World::elementOmegaSqCap, sim::scaleMasses) for 2 and 4 times today's step.
// A gmsh mesh's few flat elements often hold the first step far below the rest's
// (docs/integrators.md, "Mass scaling"); target_fraction above 1 gives them mass at the
// start. The contact terms are not scaled, so they may hold the step lower. Today's
// step is the one mass scaling measures from: under the automatic step, the bound with
// contact rows everywhere (World::massScalingTarget), not the in-reach step.
void printStiffestElements(std::ostream& out, const sim::World& world) {
  const bool automatic = !(world.requestedStep > 0);
  const double dt = automatic ? world.automaticStep() : world.timeStep();
  if (!(dt > 0)) return;
  for (std::size_t b = 0; b < world.bodies.size(); ++b) {
    const sim::Body& body = world.bodies[b];
    std::vector<double> bound = body.mesh.omegaSqBound;
    if (bound.empty()) continue;
    std::nth_element(bound.begin(), bound.begin() + bound.size() / 2, bound.end());
    const double median = bound[bound.size() / 2];
    const double largest = *std::max_element(bound.begin(), bound.end());
    if (!(median > 0)) continue;
    std::ostringstream s;
    s.precision(3);
    s << "    stiffest elements of body " << body.name << ": the largest bound is " << largest / median
      << "x the median element's;";
    if (automatic && world.contactBound == sim::ContactBound::InReach)
      s << " from the step with contact rows everywhere, " << dt << " s (what mass scaling measures from),";
    const double own = body.mesh.totalMass() - body.mesh.addedMass(body.materials());  // without scaling's
    const char* sep = " for";
    for (const double factor : {2.0, 4.0}) {
      sim::TetMesh copy = body.mesh;
      const sim::MassScalingResult r =
          sim::scaleMasses(copy, body.materials(), world.elementOmegaSqCap(b, factor * dt),
                           std::numeric_limits<double>::infinity(), sim::AddedMassVelocity::Initial);
      s << sep << " " << factor << "x this step they need " << 100 * r.addedMass / own << "% of its mass ("
        << r.elementsScaled << (r.elementsScaled == 1 ? " element)" : " elements)");
      sep = ", for";
    }
    s << ": integrator.mass_scaling.target_fraction adds it at the start (the contact terms are not scaled and "
         "may hold the step lower; docs/integrators.md, \"Mass scaling\")\n";
    out << s.str();
  }
}
}  // namespace

int checkCommand(const std::string& path, std::ostream& out) {
  const Scene scene = loadScene(path);
  const BuiltWorld built = buildWorld(scene);
  const sim::World& world = built.world;
  out << "scene " << scene.name << " (" << path << "): ok\n";
  out << "  duration " << scene.duration << " s at " << scene.frameRate << " frames/s: " << scene.frameCount()
      << " frames to " << scene.output << "\n";
  for (std::size_t b = 0; b < world.bodies.size(); ++b) {
    const auto& body = world.bodies[b];
    const auto& m = body.material;
    out << "  body " << body.name << ": " << body.mesh.nodeCount() << " nodes, " << body.mesh.elementCount()
        << " elements, volume " << body.mesh.totalVolume() << " m^3, mass " << body.mesh.totalMass() << " kg, "
        << built.parts.fixedNodes[b] << " fixed nodes\n";
    out << "    material " << m.name << " (" << sim::elasticModelName(m.model) << "): E = " << m.youngsModulus() << " Pa, nu = " << m.poissonRatio()
        << ", c = " << m.dilatationalWaveSpeed() << " m/s, " << toughnessText(m) << "\n";
    for (const sim::Material& r : body.regionMaterials)
      out << "    region material " << r.name << ": E = " << r.youngsModulus() << " Pa, " << toughnessText(r) << "\n";
    if (body.materials().anyBreakable()) {
      const sim::ThresholdSummary t = sim::summarizeThresholds(body.mesh, body.materials());
      out << "    node thresholds tau_n " << t.medianThreshold << " N median (" << t.minThreshold << " to "
          << t.maxThreshold << "); node cross-section " << t.medianArea << " m^2 and crack length "
          << t.medianCrackLength << " m median: like strength " << t.equivalentStrength << " Pa, fracture_energy "
          << t.equivalentFractureEnergy << " J/m^2 (docs/toughness.md)\n";
    }
  }
  const sim::StepBound bound = world.stableStepBound();
  const double dt = world.timeStep();
  out << "  integrator " << sim::integratorName(world.integrator) << ": stable step bound " << bound.step
      << " s (omega_max " << bound.omegaMax << " 1/s), step " << dt << " s"
      << (scene.timeStep > 0 ? " (requested)" : " (automatic)") << "\n";
  if (const auto& c = built.integratorChoice)
    out << "    chosen by method auto (sim/integrator_choice.hpp): stable bound " << c->imexBound << " s with imex, "
        << c->explicitBound << " s with symplectic_euler, " << c->imexBound / c->explicitBound << "x; imex when over "
        << sim::kImexStepGain << "x\n";
  printStepBoundTerms(out, world, bound.body);
  if (world.contactBound == sim::ContactBound::InReach && !(scene.timeStep > 0))
    out << "    contact rows in reach (integrator.contact_bound: in_reach): the step above counts each contact "
           "force only at the nodes it can reach now, "
        << dt / world.automaticStep() << "x the step with them everywhere, and is found again after every step "
           "(docs/integrators.md, \"Contact rows in reach\")\n";
  if (scene.timeStep > 0 && dt > bound.step)
    out << "  warning: the requested step exceeds the stable bound; the run will likely stop as unstable\n";
  if (world.massScalingTarget() > 0)
    out << "  mass scaling: target step " << world.massScalingTarget() << " s (" << world.massScaling.targetFraction
        << " of the first), at most " << world.massScaling.maxAddedMassFraction
        << " of each body's mass added; added now " << world.addedMass() << " kg\n";
  else
    out << "  mass scaling: off" << (scene.timeStep > 0 ? " (the step is set by hand)" : "") << "\n";
  printStiffestElements(out, world);
  out << "  about " << std::llround(scene.duration / dt) << " steps\n";
  for (const auto& ext : world.externalForces) out << "  external force: " << ext->name() << "\n";
  return 0;
}

}  // namespace fracture::app
