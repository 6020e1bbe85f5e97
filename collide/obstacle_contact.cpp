#include "collide/obstacle_contact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "collide/box_box_overlap.hpp"
#include "collide/halfspace_overlap.hpp"
#include "collide/kuhn_tets.hpp"
#include "collide/mesh_obstacle_overlap.hpp"
#include "collide/rolling_resistance.hpp"

namespace fracture::collide {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFrequencyPerStep = 0.2;  // omega h of the stiffest contact, see the header

// The cap of a sphere of radius r cut off by a plane at depth d below the sphere's
// outermost point: V = pi d^2 (3r - d) / 3, its section pi d (2r - d), and
// psi = integral_0^d V = pi d^3 (4r - d) / 12. Past d = 2r (wholly under the plane) V
// stays 4/3 pi r^3 and psi grows with it.
RigidOverlap cap(double radius, double depth) {
  RigidOverlap o;
  if (!(depth > 0)) return o;
  const double r = radius;
  if (depth >= 2 * r) {
    o.volume = 4.0 / 3.0 * kPi * r * r * r;
    o.psi = o.volume * (depth - r);
    return o;
  }
  const double d = depth;
  o.volume = kPi * d * d * (3 * r - d) / 3;
  o.area = kPi * d * (2 * r - d);
  o.psi = kPi * d * d * d * (4 * r - d) / 12;
  return o;
}

// The lens of two spheres whose centres are s apart (|r_a - r_b| <= s <= r_a + r_b).
double lensVolume(double s, double ra, double rb) {
  const double sum = ra + rb, diff = ra - rb;
  return kPi * (sum - s) * (sum - s) * (s * s + 2 * s * sum - 3 * diff * diff) / (12 * s);
}

// 1/kg: a rigid side's inverse effective mass at `point` along `direction` (unit);
// 0 for a side that does not respond (static, scripted, the ground).
double inverseMassAlong(const RigidContact* side, const Vec3& point, const Vec3& direction) {
  if (side == nullptr || !side->dynamic()) return 0;
  const RigidBodyState& s = side->state();
  const Mat3 r = s.pose.orientation.toRotationMatrix();
  const Vec3 arm = (point - s.pose.position).cross(direction);
  return 1.0 / s.mass + arm.dot(r * s.inertiaBody.inverse() * r.transpose() * arm);
}

Vec3 velocityAt(const RigidContact* side, const Vec3& point) {
  return side == nullptr ? Vec3::Zero() : side->pose().velocityAt(point);
}

// 1/(kg m^2): a side's u.I^-1 u (world frame); 0 for a side that does not respond.
double inverseInertiaAbout(const RigidContact* side, const Vec3& u) {
  if (side == nullptr || !side->dynamic()) return 0;
  const RigidBodyState& s = side->state();
  const Vec3 local = s.pose.orientation.toRotationMatrix().transpose() * u;
  return local.dot(s.inertiaBody.inverse() * local);
}

bool scripted(const RigidContact* side) {
  if (side == nullptr) return false;
  const RigidMotion::Type t = side->settings().motion.type;
  return t == RigidMotion::Type::Linear || t == RigidMotion::Type::Pendulum;
}

}  // namespace

RigidOverlap spherePlaneOverlap(const Vec3& centre, double radius, const Vec3& normal, double offset) {
  const double height = normal.dot(centre) - offset;
  RigidOverlap o = cap(radius, radius - height);
  o.normal = normal;
  o.point = centre - height * normal;
  return o;
}

RigidOverlap sphereSphereOverlap(const Vec3& centre_a, double radius_a, const Vec3& centre_b, double radius_b) {
  RigidOverlap o;
  const Vec3 between = centre_a - centre_b;
  const double s = between.norm(), sum = radius_a + radius_b, inner = std::abs(radius_a - radius_b);
  if (!(s < sum) || !(s > 1e-12 * sum)) return o;  // apart, or concentric (no direction)
  o.normal = between / s;
  // psi = integral of V over the approach, from s to sum, by five-point Gauss-Legendre
  // (V is smooth there: a rational function of s without a pole); once one sphere is
  // inside the other V stays the smaller sphere's volume.
  const double from = std::max(s, inner);
  static constexpr double kNode[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                      0.9061798459386640};
  static constexpr double kWeight[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                        0.2369268850561891, 0.2369268850561891};
  const double half = 0.5 * (sum - from), mid = 0.5 * (sum + from);
  for (int i = 0; i < 5; ++i) o.psi += kWeight[i] * half * lensVolume(mid + half * kNode[i], radius_a, radius_b);
  if (s > inner) {
    o.volume = lensVolume(s, radius_a, radius_b);
    const double x = (s * s + radius_a * radius_a - radius_b * radius_b) / (2 * s);  // a's centre to the lens plane
    o.area = kPi * std::max(0.0, radius_a * radius_a - x * x);
    o.point = centre_a - x * o.normal;
  } else {
    const double r = std::min(radius_a, radius_b);
    o.volume = 4.0 / 3.0 * kPi * r * r * r;
    o.psi += o.volume * (inner - s);
    o.point = centre_a - 0.5 * s * o.normal;
  }
  return o;
}

RigidOverlap sphereBoxOverlap(const Vec3& centre, double radius, const RigidPose& box, const Vec3& half_extents) {
  // The depth is the sphere's reach past the box's nearest surface point q, along the
  // normal from q to the centre (the box's face normal when the centre is inside): the
  // cap beyond the tangent plane at q, a function of that depth alone.
  const Mat3 r = box.orientation.toRotationMatrix();
  const Vec3 local = r.transpose() * (centre - box.position);
  Vec3 q = local.cwiseMax(-half_extents).cwiseMin(half_extents);
  Vec3 n;
  double distance;
  if ((local - q).squaredNorm() > 0) {
    distance = (local - q).norm();
    n = (local - q) / distance;
  } else {
    int axis = 0;
    double nearest = INFINITY;
    for (int i = 0; i < 3; ++i)
      if (half_extents[i] - std::abs(local[i]) < nearest) {
        nearest = half_extents[i] - std::abs(local[i]);
        axis = i;
      }
    const double side = local[axis] < 0 ? -1.0 : 1.0;
    n = side * Vec3::Unit(axis);
    q[axis] = side * half_extents[axis];
    distance = -nearest;
  }
  RigidOverlap o = cap(radius, radius - distance);
  o.normal = r * n;
  o.point = box.position + r * q;
  return o;
}

RigidOverlap boxPlaneOverlap(const RigidPose& box, const Vec3& half_extents, const Vec3& normal, double offset) {
  RigidOverlap o;
  const Mat3 r = box.orientation.toRotationMatrix();
  const KuhnTets& kuhn = kuhnTets();
  Vec3 moment = Vec3::Zero();
  for (int t = 0; t < 6; ++t) {
    Tet tet;
    for (int i = 0; i < 4; ++i) tet[i] = box.position + r * kuhn.corners[t][i].cwiseProduct(half_extents);
    const TetHalfSpaceOverlap piece = halfSpaceOverlap(tet, normal, offset);
    if (!(piece.volume > 0)) continue;
    o.volume += piece.volume;
    o.area += piece.cross_section;  // the box's section, shared out among the six tets
    moment += piece.volume * piece.centroid;
  }
  if (!(o.volume > 0)) return o;
  const Vec3 buoyancy = moment / o.volume;  // the centroid of the part below the plane
  const double depth = offset - normal.dot(buoyancy);
  o.psi = o.volume * depth;  // the depth is linear, so its integral is V d(centroid)
  o.normal = normal;
  o.point = buoyancy + depth * normal;  // on the plane, on the line of k V n
  return o;
}

ObstacleContact::ObstacleContact(std::vector<RigidContact*> obstacles, std::vector<GroundSettings> planes)
    : obstacles_(std::move(obstacles)), planes_(std::move(planes)) {
  // Mesh obstacles' distance fields, reaching as deep as a dynamic sphere's radius or a
  // dynamic box's smallest half extent (mesh_obstacle_overlap.hpp).
  double reach = 0;
  for (const RigidContact* o : obstacles_) {
    if (!o->dynamic()) continue;
    const RigidShape& s = o->settings().shape;
    reach = std::max(reach, s.type == RigidShape::Type::Box ? s.halfExtents.minCoeff() : s.radius);
  }
  meshDistance_.resize(obstacles_.size());
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const RigidShape& s = obstacles_[i]->settings().shape;
    if (s.type == RigidShape::Type::Mesh && s.surface && reach > 0)
      meshDistance_[i] = std::make_unique<TriangleMeshDistance>(s.surface->vertices, s.surface->triangles, reach);
  }
}

ObstacleContact::~ObstacleContact() = default;

void ObstacleContact::roll(RigidContact& a, RigidContact* b, const RigidOverlap& overlap, double push) {
  const bool b_dynamic = b != nullptr && b->dynamic();
  const double coefficient =
      std::max(a.dynamic() ? a.settings().rollingResistance : 0.0, b_dynamic ? b->settings().rollingResistance : 0.0);
  if (!(coefficient > 0)) return;
  const Vec3& n = overlap.normal;  // towards a
  const Vec3 relative = a.pose().angularVelocity - (b != nullptr ? b->pose().angularVelocity : Vec3::Zero());
  const Vec3 rolling = relative - relative.dot(n) * n;  // w_t, relative to the other side
  const double spin = rolling.norm();
  if (!(spin > 0)) return;
  const Vec3 u = rolling / spin;
  // The lever: the rolling side's centre height over the contact (a's if it responds).
  const double lever = a.dynamic() ? std::max(0.0, (a.pose().position - overlap.point).dot(n))
                                   : std::max(0.0, (overlap.point - b->pose().position).dot(n));
  const double tau =
      rollingTorque(coefficient, push, lever, spin, inverseInertiaAbout(&a, u) + inverseInertiaAbout(b, u), step_);
  if (!(tau > 0)) return;
  const Vec3 couple = -tau * u;  // on a; -couple on b: the pair's angular momentum balances
  if (a.dynamic()) a.addWrench(Vec3::Zero(), couple);
  if (b_dynamic) b->addWrench(Vec3::Zero(), -couple);
  // A scripted side's couple does its work as its force does (respond, below).
  if (scripted(&a)) power_ -= couple.dot(a.pose().angularVelocity);
  if (scripted(b)) power_ += couple.dot(b->pose().angularVelocity);
}

void ObstacleContact::respond(RigidContact& a, RigidContact* b, double plane_friction, double largest_section,
                              const RigidOverlap& overlap, bool rolls) {
  if (!(overlap.volume > 0) || !(largestStep_ > 0)) return;
  const Vec3& p = overlap.point;
  const Vec3 v = velocityAt(&a, p) - velocityAt(b, p);
  const Vec3 slip = v - v.dot(overlap.normal) * overlap.normal;
  const double wn = inverseMassAlong(&a, p, overlap.normal) + inverseMassAlong(b, p, overlap.normal);
  const Vec3 along = slip.squaredNorm() > 0 ? Vec3(slip.normalized()) : Vec3::Zero();
  const double wt = slip.squaredNorm() > 0 ? inverseMassAlong(&a, p, along) + inverseMassAlong(b, p, along) : wn;
  const double translation = (a.dynamic() ? 1.0 / a.state().mass : 0.0) +
                             (b != nullptr && b->dynamic() ? 1.0 / b->state().mass : 0.0);
  if (!(translation > 0) || !(largest_section > 0)) return;
  const double omega = kFrequencyPerStep / largestStep_;
  const RigidObstacleSettings& sa = a.settings();
  RigidLawSettings law;
  law.stiffness = omega * omega / (translation * largest_section);
  law.dampingRatio = b != nullptr && b->dynamic() && !a.dynamic() ? b->settings().damping : sa.damping;
  law.friction = {std::max(sa.friction, b != nullptr ? b->settings().friction : plane_friction), sa.frictionVelocity};
  const ContactResponse r = rigidResponse(law, overlap, v, wn, wt, step_);
  const Vec3& f = r.force[0];  // on a
  if (a.dynamic()) a.addLoad(f, p);
  if (b != nullptr && b->dynamic()) b->addLoad(-f, p);
  if (scripted(&a)) power_ -= f.dot(velocityAt(&a, p));  // a pushes b with -f
  if (scripted(b)) power_ += f.dot(velocityAt(b, p));
  energy_ += r.energy;
  ++contacts_;
  if (rolls) roll(a, b, overlap, r.normalForce);
}

void ObstacleContact::addForces(std::span<const sim::Body>, double, sim::NodeForces&) {
  energy_ = 0;
  power_ = 0;
  contacts_ = 0;
  using Type = RigidShape::Type;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    RigidContact& a = *obstacles_[i];
    const RigidShape& shape_a = a.settings().shape;
    if (a.dynamic()) {
      for (const GroundSettings& plane : planes_) {
        if (shape_a.type == Type::Sphere)
          respond(a, nullptr, plane.friction, kPi * shape_a.radius * shape_a.radius,
                  spherePlaneOverlap(a.pose().position, shape_a.radius, plane.normal, plane.offset));
        else if (shape_a.type == Type::Box)
          respond(a, nullptr, plane.friction, 0.5 * shape_a.surfaceArea(),
                  boxPlaneOverlap(a.pose(), shape_a.halfExtents, plane.normal, plane.offset));
      }
    }
    // Each pair once; at least one of the two must respond.
    for (std::size_t j = i + 1; j < obstacles_.size(); ++j)
      if (a.dynamic() || obstacles_[j]->dynamic()) touch(i, j);
  }
}

void ObstacleContact::touch(std::size_t i, std::size_t j) {
  using Type = RigidShape::Type;
  if (obstacles_[i]->settings().shape.type > obstacles_[j]->settings().shape.type) std::swap(i, j);
  // Now the types are in the order Box, Sphere, Mesh.
  RigidContact &a = *obstacles_[i], &b = *obstacles_[j];
  const RigidShape &sa = a.settings().shape, &sb = b.settings().shape;
  if (sa.type == Type::Sphere && sb.type == Type::Sphere) {
    const double r = std::min(sa.radius, sb.radius);
    respond(a, &b, 0, kPi * r * r, sphereSphereOverlap(a.pose().position, sa.radius, b.pose().position, sb.radius));
  } else if (sa.type == Type::Box && sb.type == Type::Sphere) {
    respond(b, &a, 0, kPi * sb.radius * sb.radius,
            sphereBoxOverlap(b.pose().position, sb.radius, a.pose(), sa.halfExtents));
  } else if (sa.type == Type::Box && sb.type == Type::Box) {
    // Bounding spheres apart: skip the 216 tet-tet tests of boxBoxOverlap (no overlap,
    // no load, as it would find).
    if ((a.pose().position - b.pose().position).norm() > sa.halfExtents.norm() + sb.halfExtents.norm()) return;
    respondField(a, b, 0.5 * std::min(sa.surfaceArea(), sb.surfaceArea()),
                  boxBoxOverlap(a.pose(), sa.halfExtents, b.pose(), sb.halfExtents));
  } else if (sb.type == Type::Mesh && meshDistance_[j] && a.dynamic()) {
    const TriangleMeshDistance& field = *meshDistance_[j];
    if ((a.pose().position - b.pose().position).norm() >
        field.boundingRadius() + field.reach() + (sa.type == Type::Box ? sa.halfExtents.norm() : sa.radius))
      return;  // bounding spheres apart
    if (sa.type == Type::Sphere) {
      respond(a, &b, 0, kPi * sa.radius * sa.radius, sphereMeshOverlap(a.pose().position, sa.radius, b.pose(), field));
    } else if (sa.type == Type::Box) {
      // Eight corner springs of k d: all pressed at once they ring at the contact frequency.
      for (const RigidOverlap& corner : boxMeshCorners(a.pose(), sa.halfExtents, b.pose(), field))
        respond(a, &b, 0, 8.0, corner, false);
    }
  }
}

void ObstacleContact::respondField(RigidContact& a, RigidContact& b, double largest_section,
                                    const RigidFieldOverlap& overlap) {
  if (!(overlap.volume > 0) || !(largestStep_ > 0)) return;
  const double translation = (a.dynamic() ? 1.0 / a.state().mass : 0.0) + (b.dynamic() ? 1.0 / b.state().mass : 0.0);
  if (!(translation > 0) || !(largest_section > 0)) return;
  std::array<RigidContact*, 2> side{&a, &b};
  std::array<RigidSide, 2> sides;
  for (int s = 0; s < 2; ++s) {
    sides[s].velocity = side[s]->pose().velocity;
    sides[s].angularVelocity = side[s]->pose().angularVelocity;
    if (!side[s]->dynamic()) continue;
    const RigidBodyState& st = side[s]->state();
    const Mat3 r = st.pose.orientation.toRotationMatrix();
    sides[s].inverseMass = 1.0 / st.mass;
    sides[s].inverseInertia = r * st.inertiaBody.inverse() * r.transpose();
  }
  const double omega = kFrequencyPerStep / largestStep_;
  RigidLawSettings law;
  law.stiffness = omega * omega / (translation * largest_section);
  law.dampingRatio = b.dynamic() && !a.dynamic() ? b.settings().damping : a.settings().damping;
  law.friction = {std::max(a.settings().friction, b.settings().friction), a.settings().frictionVelocity};
  const RigidWrench r = rigidFieldResponse(law, overlap, sides, step_);
  for (int s = 0; s < 2; ++s) {
    if (side[s]->dynamic()) side[s]->addWrench(r.force[s], r.torque[s]);
    if (scripted(side[s])) power_ -= r.force[s].dot(sides[s].velocity) + r.torque[s].dot(sides[s].angularVelocity);
  }
  energy_ += r.energy;
  ++contacts_;
}

void ObstacleContact::advance(std::span<const sim::Body>, double, double h) {
  injected_ += h * power_;
}

void ObstacleContact::beginStep(double h) {
  step_ = h;
  largestStep_ = std::max(largestStep_, h);
}

}  // namespace fracture::collide
