#include "sim/stability_monitor.hpp"

#include <cmath>
#include <sstream>

#include "sim/error.hpp"
#include "sim/world.hpp"

namespace fracture::sim {

namespace {

// What to try: a smaller step (never larger than half the one that failed nor than half
// the stable bound), or, for a collapsed material, the inversion-robust model.
std::string stepAdvice(const World& w) {
  std::ostringstream s;
  s.precision(4);
  const double suggested = std::min(0.5 * w.timeStep(), 0.5 * w.stableStepBound().step);
  if (suggested > 0 && w.requestedStep > 0)
    s << "Try integrator.time_step: " << suggested << " (the requested step; the stable bound estimate is "
      << w.stableStepBound().step << " s)";
  else if (suggested > 0)
    s << "Try integrator.time_step: " << suggested << " (or a smaller integrator.safety)";
  else
    s << "This integrator has no stable step without damping: use integrator.method: symplectic_euler";
  return s.str();
}

[[noreturn]] void stop(const World& w, const std::string& what, const std::string& advice) {
  std::ostringstream s;
  s.precision(4);
  s << "simulation unstable at t = " << w.time << " s (step " << w.steps << ", dt = " << w.timeStep()
    << " s, integrator " << integratorName(w.integrator) << "): " << what << ". " << advice
    << "; the frames written so far are kept.";
  throw Error(ErrorKind::Unstable, s.str());
}

[[noreturn]] void stop(const World& w, const std::string& what) { stop(w, what, stepAdvice(w)); }

}  // namespace

double jacobianAfterTheStep(const World& w, std::size_t body, std::size_t element) {
  const TetMesh& m = w.bodies[body].mesh;
  if (element >= m.elementCount()) return NAN;  // remeshed since the pass: unknown
  Mat3 F = Mat3::Zero();
  for (int c = 0; c < 4; ++c) F += m.world[m.elements[element][c]] * m.beta[element].row(c);
  return F.determinant();
}

bool collapseTheStepResolved(double jacobianBefore, double jacobianNow) {
  return std::abs(jacobianNow - jacobianBefore) <= kResolvedJacobianChange;
}

void requireRepresentableGeometry(const World& w) {
  for (const Body& body : w.bodies) requireRepresentableGeometry(body);
}

void requireRepresentableGeometry(const Body& body) {
  const TetMesh& m = body.mesh;
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    const bool finite = m.beta[e].allFinite() && (e >= m.omegaSqBound.size() || std::isfinite(m.omegaSqBound[e]));
    if (m.volume[e] >= kMinElementVolume && finite) continue;
    std::ostringstream s;
    s.precision(4);
    s << "body '" << body.name << "': element " << e << " has volume " << m.volume[e] << " m^3 (edge about "
      << std::cbrt(6 * m.volume[e]) << " m), "
      << (finite ? "below" : "and shape gradients or a stable-step bound that are not finite numbers, at or near")
      << " the smallest volume double precision can simulate (" << kMinElementVolume
      << " m^3): the geometry is degenerate, not the time step or the integrator. Scale the mesh up (shape "
         "scale) or give it real dimensions in metres";
    throw inputError(s.str());
  }
}

void StabilityMonitor::arm(const World& w) {
  const Energies e = w.energies();
  referenceEnergy_ = e.total();
  double mass = 0;
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const Body& b : w.bodies) {
    mass += b.mesh.totalMass();
    for (const Vec3& x : b.mesh.world) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
  }
  const double extent = mass > 0 ? (hi - lo).norm() : 0.0;
  // A projectile thrown at bodies at rest carries the run's energy: it counts.
  double projectiles = 0;
  for (const auto& f : w.externalForces) projectiles += f->rigidKineticEnergy();
  energyScale_ = std::max({e.kinetic + e.elastic + projectiles, mass * w.gravity.norm() * extent, 1e-30});
}

void StabilityMonitor::check(const World& w) const {
  for (std::size_t b = 0; b < w.bodies.size(); ++b) {
    const Body& body = w.bodies[b];
    const ForcePassSummary pass = w.lastForcePass(b);
    if (!pass.finite) stop(w, "non-finite force or energy in body '" + body.name + "'");
    // The stable Neo-Hookean law pushes an inverted element back (its energy is defined
    // for any F), so only St. Venant-Kirchhoff stops here.
    const Material& inverted =
        body.materials()[pass.minJacobianElement < body.mesh.elementCount()
                             ? body.mesh.elementMaterial(pass.minJacobianElement)
                             : 0];
    if (pass.minJacobian <= 0 && inverted.model == ElasticModel::StVenantKirchhoff) {
      // The pass saw the step's start; the positions now are one step on.
      const double after = jacobianAfterTheStep(w, b, pass.minJacobianElement);
      std::ostringstream s;
      s.precision(4);
      s << "element " << pass.minJacobianElement << " of body '" << body.name << "' inverted (det F = "
        << pass.minJacobian << ", and " << after << " one step later)";
      if (!collapseTheStepResolved(pass.minJacobian, after)) stop(w, s.str());
      // Crushed at a rate the step follows: the material, not the step, gave way.
      s << ": the element was crushed over many steps, which a smaller step only repeats; St. Venant-Kirchhoff "
           "(the paper's law) stops resisting when strongly compressed";
      stop(w, s.str(),
           "Use model: stable_neo_hookean in material '" + inverted.name +
               "' (inversion-robust, docs/method.md), or a stiffer material");
    }
    const ViscousSolve solve = w.lastViscousSolve(b);
    if (!solve.converged) {
      std::ostringstream s;
      s.precision(3);
      s << "the implicit viscous solve of body '" << body.name << "' did not converge: relative residual "
        << solve.residual << " after " << solve.iterations << " conjugate-gradient iterations (tolerance "
        << kViscousSolveTolerance << ")";
      stop(w, s.str());
    }
    for (std::size_t n = 0; n < body.mesh.nodeCount(); ++n)
      if (!body.mesh.world[n].allFinite() || !body.mesh.velocity[n].allFinite())
        stop(w, "non-finite position or velocity at node " + std::to_string(n) + " of body '" + body.name + "'");
  }
  if (energyCheckInterval > 0 && w.steps % energyCheckInterval == 0) {
    const Energies e = w.energies();
    const double total = e.total();
    if (!std::isfinite(total) || total - e.injected - referenceEnergy_ > runawayFactor * energyScale_) {
      std::ostringstream s;
      s.precision(4);
      s << "runaway energy: total " << total << " J against " << referenceEnergy_ << " J at the start (scale "
        << energyScale_ << " J)";
      stop(w, s.str());
    }
  }
}

}  // namespace fracture::sim
