#include "app/study/probes/energy_drift_probe.hpp"

#include <algorithm>
#include <cmath>

namespace fracture::app {

void EnergyDriftProbe::setInitialConditions(ProbedRun& r) {
  sim::TetMesh& mesh = r.mesh;
  sim::Vec3 centroid = sim::Vec3::Zero();
  for (const sim::Vec3& x : mesh.world) centroid += x;
  centroid /= double(mesh.nodeCount());
  for (sim::Vec3& x : mesh.world) x = centroid + (1 + r.probe.stretch) * (x - centroid);
}

void EnergyDriftProbe::plan(ProbedRun& r) {
  r.endSteps = r.probe.steps;
  r.endTime = INFINITY;
  window_ = std::max<long long>(1, std::min<long long>(1000, r.probe.steps / 10));
  // Energy drift of symplectic Euler is read from its conserved (shadow) energy
  // 1/2 sum m v_n . v_{n+1} + U(x_n): the naive 1/2 m v^2 + U oscillates by O(w h).
  shadow_ = r.world.integrator == sim::Integrator::SymplecticEuler;
}

void EnergyDriftProbe::beforeStep(const ProbedRun& r) {
  recording_ = r.world.steps < window_ || r.world.steps >= r.probe.steps - window_;
  if (!recording_) return;
  before_ = r.mesh.velocity;
  elasticBefore_ = r.world.energies().elastic;
}

void EnergyDriftProbe::afterStep(ProbedRun& r) {
  if (!recording_) return;
  const sim::TetMesh& mesh = r.mesh;
  double kinetic = 0;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
    kinetic += 0.5 * mesh.mass[n] * (shadow_ ? before_[n].dot(mesh.velocity[n]) : mesh.velocity[n].squaredNorm());
  const double energy = kinetic + (shadow_ ? elasticBefore_ : r.world.energies().elastic);
  (r.world.steps <= window_ ? firstEnergy_ : lastEnergy_) += energy / window_;
}

void EnergyDriftProbe::addQuantities(const ProbedRun& r, ProbeResult& result) const {
  const bool complete = r.world.steps >= r.probe.steps && !r.trial;
  result.quantities.push_back({"energy_drift", "1", complete ? (lastEnergy_ - firstEnergy_) / firstEnergy_ : NAN, 0.0});
}

}  // namespace fracture::app
