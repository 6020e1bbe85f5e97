#include "sim/stability_monitor.hpp"

#include <cmath>
#include <sstream>

#include "sim/error.hpp"
#include "sim/world.hpp"

namespace fracture::sim {

namespace {

[[noreturn]] void stop(const World& w, const std::string& what) {
  std::ostringstream s;
  s.precision(4);
  const double suggested = std::min(0.5 * w.timeStep(), 0.5 * w.stableStepBound().step);
  s << "simulation unstable at t = " << w.time << " s (step " << w.steps << ", dt = " << w.timeStep()
    << " s, integrator " << integratorName(w.integrator) << "): " << what << ". ";
  if (suggested > 0 && w.requestedStep > 0)
    s << "Try integrator.time_step: " << suggested << " (the requested step; the stable bound estimate is "
      << w.stableStepBound().step << " s)";
  else if (suggested > 0)
    s << "Try integrator.time_step: " << suggested << " (or a smaller integrator.safety)";
  else
    s << "This integrator has no stable step without damping: use integrator.method: symplectic_euler";
  s << "; the frames written so far are kept.";
  throw Error(ErrorKind::Unstable, s.str());
}

}  // namespace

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
  energyScale_ = std::max({e.kinetic + e.elastic, mass * w.gravity.norm() * extent, 1e-30});
}

void StabilityMonitor::check(const World& w) const {
  for (std::size_t b = 0; b < w.bodies.size(); ++b) {
    const Body& body = w.bodies[b];
    const ForcePassSummary pass = w.lastForcePass(b);
    if (!pass.finite) stop(w, "non-finite force or energy in body '" + body.name + "'");
    if (pass.minJacobian <= 0) {
      std::ostringstream s;
      s << "element " << pass.minJacobianElement << " of body '" << body.name << "' inverted (det F = "
        << pass.minJacobian << ")";
      stop(w, s.str());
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
