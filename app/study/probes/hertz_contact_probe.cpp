#include "app/study/probes/hertz_contact_probe.hpp"

#include <algorithm>
#include <cmath>

#include "sim/error.hpp"

namespace fracture::app {

void HertzContactProbe::plan(ProbedRun& r) {
  requireShape(r, Shape::Type::Sphere, "sphere");
  if (!r.ground) throw inputError(r.probe.where + ": hertz_contact needs a ground plane under obstacles");
  contactForce_.resize(r.world.bodies.size());
}

// The ground's force at the new state, evaluated on its own (exactly zero out of
// contact, unlike a momentum difference with its rounding).
void HertzContactProbe::afterStep(ProbedRun& r) {
  sim::World& world = r.world;
  for (std::size_t k = 0; k < world.bodies.size(); ++k)
    contactForce_[k].assign(world.bodies[k].mesh.nodeCount(), sim::Vec3::Zero());
  r.ground->addForces(world.bodies, world.time, contactForce_);
  double fn = 0;
  for (const sim::Vec3& f : contactForce_[r.b]) fn += f.dot(r.groundNormal);
  if (fn > 0) {
    if (contactStart_ < 0) contactStart_ = world.time - world.timeStep();
    contactEnd_ = world.time;
    peakForce_ = std::max(peakForce_, fn);
  } else if (contactStart_ >= 0) {
    contactOver_ = true;  // the first contact is over
    if (!r.trial) r.endTime = world.time;
  }
}

void HertzContactProbe::addQuantities(const ProbedRun& r, ProbeResult& result) const {
  const Shape& s = r.scene.bodies[r.b].shape;
  const double radius = s.radius, v = std::abs(r.scene.bodies[r.b].velocity.dot(r.groundNormal));
  const double mass = r.rho * 4.0 / 3.0 * M_PI * radius * radius * radius, eStar = r.e / (1 - r.nu * r.nu);
  // Hertz, rigid plane: delta = (15 m v^2 / (16 E* sqrt R))^(2/5),
  // F = 4/3 E* sqrt(R) delta^(3/2), contact time 2.9432 delta / v.
  const double delta = std::pow(15 * mass * v * v / (16 * eStar * std::sqrt(radius)), 0.4);
  result.quantities.push_back({"peak_force", "N", contactStart_ >= 0 ? peakForce_ : NAN,
                               4.0 / 3.0 * eStar * std::sqrt(radius) * std::pow(delta, 1.5)});
  result.quantities.push_back(
      {"contact_time", "s", contactOver_ ? contactEnd_ - contactStart_ : NAN, 2.9432 * delta / v});
}

}  // namespace fracture::app
