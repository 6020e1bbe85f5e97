#include "collide/rolling_resistance.hpp"

#include <algorithm>
#include <cmath>

namespace fracture::collide {

using sim::Vec3;

double rollingTorque(double coefficient, double push, double lever, double spin, double inverse_inertia,
                     double step) {
  if (!(coefficient > 0) || !(push > 0) || !(lever > 0) || !(spin > 0) || !(inverse_inertia > 0) || !(step > 0))
    return 0;
  return std::min(coefficient * push * lever, 0.5 * spin / (step * inverse_inertia));
}

int RollingResistance::apply(const sim::Body& body, const FragmentContacts& contacts,
                             const std::vector<FragmentMotion>& motion, double step, std::vector<Vec3>& force) const {
  if (!active() || !(step > 0) || motion.empty()) return 0;
  const sim::TetMesh& m = body.mesh;
  const std::vector<FragmentContacts::Load>& loads = contacts.loads();
  std::vector<Vec3> alpha(loads.size(), Vec3::Zero());  // I^-1 T per fragment, 1/s^2
  std::vector<uint8_t> on(loads.size(), 0);
  int count = 0;
  for (std::size_t f = 0; f < loads.size(); ++f) {
    const FragmentContacts::Load& l = loads[f];
    const FragmentMotion& r = motion[f];
    const double resultant = l.force.norm();
    if (!r.valid || !(resultant > 0)) continue;
    const Vec3 n = l.force / resultant;
    const Vec3 p = l.moment / l.magnitude;
    const Vec3 rolling = r.angularVelocity - r.angularVelocity.dot(n) * n;  // w_t
    const double spin = rolling.norm();
    if (!(spin > 0)) continue;
    const Vec3 u = rolling / spin;
    const double lever = std::max(0.0, (r.centre - p).dot(n));  // R_eff
    const double tau = rollingTorque(coefficient_, resultant, lever, spin, u.dot(r.inverseInertia * u), step);
    if (!(tau > 0)) continue;
    alpha[f] = r.inverseInertia * (-tau * u);
    on[f] = 1;
    ++count;
  }
  if (count == 0) return 0;
  // Node i of a turned fragment gets m_i alpha x (x_i - c): a couple, no strain.
  for (std::size_t i = 0; i < m.nodeCount(); ++i) {
    const int32_t f = contacts.nodeFragment()[i];
    if (f < 0 || !on[f]) continue;
    force[i] += m.mass[i] * alpha[f].cross(m.world[i] - motion[f].centre);
  }
  return count;
}

}  // namespace fracture::collide
