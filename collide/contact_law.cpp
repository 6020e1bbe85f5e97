#include "collide/contact_law.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#include "collide/halfspace_overlap.hpp"
#include "collide/overlap_volume.hpp"

namespace fracture::collide {

using Vec3 = Eigen::Vector3d;

namespace {

// Barycentric coordinates in one tet by a precomputed frame (Cramer's rule as
// barycentricCoordinates, its cross products formed once per tet instead of per polygon).
struct BarycentricFrame {
  Vec3 origin, c23, c31, c12;
  double inverse_det = 0;
  explicit BarycentricFrame(const Tet& t) : origin(t[0]) {
    const Vec3 e1 = t[1] - t[0], e2 = t[2] - t[0], e3 = t[3] - t[0];
    c23 = e2.cross(e3);
    c31 = e3.cross(e1);
    c12 = e1.cross(e2);
    const double det = e1.dot(c23);
    inverse_det = det != 0 ? 1.0 / det : 0.0;
  }
  Eigen::Vector4d operator()(const Vec3& x) const {
    if (inverse_det == 0) return Eigen::Vector4d::Constant(0.25);
    const Vec3 r = x - origin;
    Eigen::Vector4d w;
    w[1] = r.dot(c23) * inverse_det;
    w[2] = r.dot(c31) * inverse_det;
    w[3] = r.dot(c12) * inverse_det;
    w[0] = 1.0 - w[1] - w[2] - w[3];
    return w;
  }
};

// Adds area_vector(P) lambda_i(centroid(P)) to the gradient of the face's three nodes,
// given twice the fan triangles' area vectors (twice[k], k = 1..count-2) and their sum.
// `frame` is the source tet's, in the polygon's frame; lambda of the node opposite the
// face is zero on the face (the face's plane does not depend on it), so it is left out
// rather than given its rounding.
template <class Vertices>
void addFans(const Vertices& v, int count, const Vec3* twice, const Vec3& twice_area, const BarycentricFrame& frame,
             int face, int offset, OverlapGradient& out) {
  // The centroid as the mean of the fan triangles' centroids weighted by their signed
  // areas along the polygon's normal.
  const double twice_norm_sq = twice_area.squaredNorm();
  if (!(twice_norm_sq > 0)) return;
  Vec3 moment = Vec3::Zero();
  double weight = 0;
  for (int k = 1; k + 1 < count; ++k) {
    const double w = twice_area.dot(twice[k]);  // |twice_area| x the signed area, x 2
    moment += w * (v[0] + v[k] + v[k + 1]);
    weight += w;
  }
  if (!(weight > 0)) return;
  const Eigen::Vector4d lambda = frame(moment / (3 * weight));
  for (int i = 0; i < 4; ++i)
    if (i != face) out.gradient[offset + i] += (0.5 * lambda[i]) * twice_area;
}

// addFans with the fan triangles (v0, vk, vk+1) formed here.
template <class Vertices>
void addPolygon(const Vertices& v, int count, const BarycentricFrame& frame, int face, int offset,
                OverlapGradient& out) {
  std::array<Vec3, kMaxPolygonVertices> twice;
  Vec3 twice_area = Vec3::Zero();
  for (int k = 1; k + 1 < count; ++k) {
    twice[k] = (v[k] - v[0]).cross(v[k + 1] - v[0]);
    twice_area += twice[k];
  }
  addFans(v, count, twice.data(), twice_area, frame, face, offset, out);
}

// The two tets' barycentric frames about the intersection's origin, where its polygon
// vertices are given (overlapGradient and overlapVolumeGradient).
std::pair<BarycentricFrame, BarycentricFrame> localFrames(const TetIntersection& intersection, const Tet& a,
                                                          const Tet& b) {
  Tet local_a, local_b;
  for (int i = 0; i < 4; ++i) {
    local_a[i] = a[i] - intersection.origin;
    local_b[i] = b[i] - intersection.origin;
  }
  return {BarycentricFrame(local_a), BarycentricFrame(local_b)};
}

}  // namespace

OverlapGradient overlapGradient(const TetIntersection& intersection, const Tet& a, const Tet& b) {
  OverlapGradient out;
  if (intersection.relation == TetRelation::Separated || intersection.count == 0 || intersection.overflow)
    return out;
  // The volume test of overlapMoments, so the gradient is zero exactly when V is.
  double six_volume = 0;
  for (int p = 0; p < intersection.count; ++p) {
    const IntersectionPolygon& poly = intersection.polygon[p];
    for (int k = 1; k + 1 < poly.count; ++k)
      six_volume += poly.vertex[0].dot(poly.vertex[k].cross(poly.vertex[k + 1]));
  }
  const double length = intersection.length_scale;
  if (!(six_volume > 6.0 * kOverlapRelativeVolumeTolerance * length * length * length)) return out;
  const auto [frame_a, frame_b] = localFrames(intersection, a, b);
  for (int p = 0; p < intersection.count; ++p) {
    const IntersectionPolygon& poly = intersection.polygon[p];
    const bool on_a = poly.source == FaceSource::A;
    addPolygon(poly.vertex, poly.count, on_a ? frame_a : frame_b, poly.face, on_a ? 0 : 4, out);
  }
  return out;
}

OverlapVolumeGradient overlapVolumeGradient(const TetIntersection& intersection, const Tet& a, const Tet& b,
                                            double gradientAbove) {
  OverlapVolumeGradient out;
  out.centroid = 0.5 * (vertexMean(a) + vertexMean(b));
  if (intersection.relation == TetRelation::Separated || intersection.count == 0 || intersection.overflow)
    return out;
  // overlapMoments's sums (the cones of the fan triangles with the local origin as apex)
  // and the fans' doubled area vectors overlapGradient needs, in one loop.
  std::array<std::array<Vec3, kMaxPolygonVertices>, kMaxIntersectionPolygons> twice;
  std::array<Vec3, kMaxIntersectionPolygons> twice_area;
  double six_volume = 0.0;
  Vec3 moment = Vec3::Zero();
  for (int p = 0; p < intersection.count; ++p) {
    const IntersectionPolygon& poly = intersection.polygon[p];
    const Vec3& v0 = poly.vertex[0];
    twice_area[p] = Vec3::Zero();
    for (int k = 1; k + 1 < poly.count; ++k) {
      const Vec3& v1 = poly.vertex[k];
      const Vec3& v2 = poly.vertex[k + 1];
      const double cone = v0.dot(v1.cross(v2));
      six_volume += cone;
      moment += cone * (v0 + v1 + v2);
      twice[p][k] = (v1 - v0).cross(v2 - v0);
      twice_area[p] += twice[p][k];
    }
  }
  const double length = intersection.length_scale;
  if (!(six_volume > 6.0 * kOverlapRelativeVolumeTolerance * length * length * length)) return out;
  out.volume = six_volume / 6.0;
  out.centroid = intersection.origin + moment / (4.0 * six_volume);
  if (!(out.volume > gradientAbove)) return out;
  const auto [frame_a, frame_b] = localFrames(intersection, a, b);
  for (int p = 0; p < intersection.count; ++p) {
    const IntersectionPolygon& poly = intersection.polygon[p];
    const bool on_a = poly.source == FaceSource::A;
    addFans(poly.vertex, poly.count, twice[p].data(), twice_area[p], on_a ? frame_a : frame_b, poly.face,
            on_a ? 0 : 4, out.gradient);
  }
  return out;
}

HalfSpaceContact halfSpaceContact(const Tet& tet, const Vec3& normal, double offset) {
  HalfSpaceContact out;
  out.overlap = halfSpaceOverlap(tet, normal, offset);
  Tet local;
  std::array<double, 4> s;  // signed height above the plane; < 0 inside H
  for (int i = 0; i < 4; ++i) {
    local[i] = tet[i] - tet[0];
    s[i] = normal.dot(tet[i]) - offset;
  }
  const double s0 = s[0];  // the depth of a local point x is -(s0 + normal.x)
  const auto depth = [&](const Vec3& x) { return -(s0 + normal.dot(x)); };
  const bool positive = sixSignedVolume(local) >= 0;
  const BarycentricFrame frame(local);
  for (int f = 0; f < 4; ++f) {
    const auto fv = outwardFace(f, positive);
    // Sutherland-Hodgman: the part of the triangle with s <= 0 (at most a quadrilateral).
    std::array<Vec3, 4> v;
    int n = 0;
    for (int k = 0; k < 3; ++k) {
      const int i = fv[k], j = fv[(k + 1) % 3];
      if (s[i] < 0) v[n++] = local[i];
      if ((s[i] < 0) != (s[j] < 0)) v[n++] = local[i] + (s[i] / (s[i] - s[j])) * (local[j] - local[i]);
    }
    if (n >= 3) addPolygon(v, n, frame, f, 0, out.volumeGradient);
    for (int k = 1; k + 1 < n; ++k) {
      const Vec3 twice_area = (v[k] - v[0]).cross(v[k + 1] - v[0]);
      // Edge midpoints: exact for the quadratic d lambda_i over the triangle.
      const Vec3 mid[3] = {0.5 * (v[0] + v[k]), 0.5 * (v[k] + v[k + 1]), 0.5 * (v[k + 1] + v[0])};
      Eigen::Vector4d moment = Eigen::Vector4d::Zero();
      for (const Vec3& m : mid) moment += depth(m) * frame(m);
      for (int i = 0; i < 4; ++i)  // (area / 3) x the sum, area vector = twice_area / 2
        if (i != f) out.potential.gradient.gradient[i] += (moment[i] / 6.0) * twice_area;
    }
  }
  const TetHalfSpaceOverlap& o = out.overlap;
  out.potential.psi = o.volume > 0 ? o.volume * (offset - normal.dot(o.centroid)) : 0.0;
  return out;
}

OverlapGradient halfSpaceGradient(const Tet& tet, const Vec3& normal, double offset) {
  return halfSpaceContact(tet, normal, offset).volumeGradient;
}

HalfSpacePotential halfSpacePotential(const Tet& tet, const Vec3& normal, double offset) {
  return halfSpaceContact(tet, normal, offset).potential;
}

namespace {

// Coulomb friction at the centroid: +w_i f_t on the first side's nodes, -w_i f_t on the
// second's.
void addFriction(const ContactLawSettings& s, const ContactPatch& patch, const Vec3& n, double fn, double step,
                 ContactResponse& out) {
  if (!(s.friction.coefficient > 0) || !(fn > 0)) return;
  Vec3 vrel = Vec3::Zero();
  double inverse_mass = 0;
  for (int i = 0; i < patch.count; ++i) {
    vrel += (i < 4 ? patch.weight[i] : -patch.weight[i]) * patch.velocity[i];
    inverse_mass += patch.weight[i] * patch.weight[i] * patch.inverseMass[i];
  }
  const Vec3 vt = vrel - vrel.dot(n) * n;
  out.frictionGain = frictionGain(s.friction, fn, vt.norm(), inverse_mass, step);
  const Vec3 ft = -out.frictionGain * vt;
  out.friction = ft;
  for (int i = 0; i < patch.count; ++i) out.force[i] += (i < 4 ? patch.weight[i] : -patch.weight[i]) * ft;
}

ContactResponse potentialLaw(const ContactLawSettings& s, const ContactPatch& patch, double step) {
  ContactResponse out;
  const double k = s.stiffness, volume = patch.volume;
  Vec3 ga = Vec3::Zero();
  double vdot = 0, stiffness_sum = 0;  // Vdot; sum |dV/dx_i|^2 / m_i
  for (int i = 0; i < patch.count; ++i) {
    const Vec3& g = patch.dV.gradient[i];
    if (i < 4) ga += g;
    vdot += g.dot(patch.velocity[i]);
    stiffness_sum += g.squaredNorm() * patch.inverseMass[i];
  }
  const double area = ga.norm();
  double c = 0;  // N s / m^6
  if (step > 0 && area > 0 && s.impedance > 0) {
    c = s.impedance / area;
    if (stiffness_sum > 0) c = std::min(c, 0.5 / (step * stiffness_sum));
  }
  if (patch.hydrostatic) {
    // Elastic -k dpsi/dx_i; damping -q dV/dx_i with q = c Vdot, clamped so the total
    // normal force does not pull (q a >= -k |sum dpsi|): q keeps the sign of Vdot, its
    // power -q Vdot is never positive.
    Vec3 gp = Vec3::Zero();
    for (int i = 0; i < patch.count; ++i) gp += patch.pressure.gradient.gradient[i];
    const double elastic = k * gp.norm();  // N: |sum dpsi| = V (divergence theorem), so k V
    const double q = area > 0 ? std::max(-elastic / area, c * vdot) : 0.0;
    for (int i = 0; i < patch.count; ++i)
      out.force[i] = -k * patch.pressure.gradient.gradient[i] - q * patch.dV.gradient[i];
    out.energy = k * patch.pressure.psi;
    out.normalForce = std::max(0.0, elastic + q * area);
    if (area > 0) addFriction(s, patch, -ga / area, out.normalForce, step, out);
    return out;
  }
  const double p = std::max(0.0, k * volume + c * vdot);  // N/m^2: the force per unit gradient
  for (int i = 0; i < patch.count; ++i) out.force[i] = -p * patch.dV.gradient[i];
  out.energy = 0.5 * k * volume * volume;
  out.normalForce = p * area;
  if (area > 0) addFriction(s, patch, -ga / area, out.normalForce, step, out);
  return out;
}

ContactResponse paperLaw(const ContactLawSettings& s, const ContactPatch& patch, double step) {
  ContactResponse out;
  const Vec3& n = patch.normal;
  Vec3 vrel = Vec3::Zero();
  for (int i = 0; i < patch.count; ++i) vrel += (i < 4 ? patch.weight[i] : -patch.weight[i]) * patch.velocity[i];
  const double fn = std::max(0.0, s.stiffness * patch.volume - s.impedance * patch.area * vrel.dot(n));
  for (int i = 0; i < patch.count; ++i) out.force[i] = ((i < 4 ? fn : -fn) * patch.weight[i]) * n;
  out.energy = patch.area > 0 ? s.stiffness * patch.volume * patch.volume / (2 * patch.area) : 0.0;
  out.normalForce = fn;
  addFriction(s, patch, n, fn, step, out);
  return out;
}

}  // namespace

ContactResponse contactResponse(const ContactLawSettings& settings, const ContactPatch& patch, double step) {
  if (!(patch.volume > 0)) return ContactResponse{};
  return settings.law == ContactLaw::Potential ? potentialLaw(settings, patch, step)
                                               : paperLaw(settings, patch, step);
}

ContactResponse nodePressure(const ContactLawSettings& settings, double depth, double area, const Vec3& normal,
                             const Vec3& relative_velocity, double inverse_mass, double step) {
  ContactResponse out;
  if (!(depth > 0) || !(area > 0)) return out;
  double z = settings.impedance;
  if (settings.law == ContactLaw::Potential) {
    if (!(step > 0)) z = 0;
    else if (inverse_mass > 0) z = std::min(z, 0.5 / (step * area * inverse_mass));
  }
  const double vn = relative_velocity.dot(normal);
  const double fn = std::max(0.0, area * (settings.stiffness * depth - z * vn));
  out.force[0] = fn * normal;
  if (settings.friction.coefficient > 0)
    out.force[0] += frictionForce(settings.friction, fn, relative_velocity - vn * normal, inverse_mass, step);
  out.normalForce = fn;
  out.energy = 0.5 * settings.stiffness * depth * depth * area;
  return out;
}

ContactResponse rigidResponse(const RigidLawSettings& settings, const RigidOverlap& overlap,
                              const Vec3& relative_velocity, double normal_inverse_mass, double tangent_inverse_mass,
                              double step) {
  ContactResponse out;
  if (!(overlap.volume > 0) || !(normal_inverse_mass > 0)) return out;
  const double k = settings.stiffness;
  const Vec3& n = overlap.normal;
  double c = 0;  // N s/m
  if (step > 0 && settings.dampingRatio > 0 && overlap.area > 0)
    c = std::min(2 * settings.dampingRatio * std::sqrt(k * overlap.area / normal_inverse_mass),
                 0.5 / (step * normal_inverse_mass));
  const double vn = relative_velocity.dot(n);
  const double fn = std::max(0.0, k * overlap.volume - c * vn);
  out.force[0] = fn * n;
  if (settings.friction.coefficient > 0)
    out.force[0] += frictionForce(settings.friction, fn, relative_velocity - vn * n, tangent_inverse_mass, step);
  out.normalForce = fn;
  out.energy = k * overlap.psi;
  return out;
}

namespace {
double inverseMassAlong(const RigidSide& side, const Vec3& arm, const Vec3& direction) {
  const Vec3 r = arm.cross(direction);
  return side.inverseMass + r.dot(side.inverseInertia * r);
}
}  // namespace

RigidWrench rigidFieldResponse(const RigidLawSettings& settings, const RigidFieldOverlap& overlap,
                               const std::array<RigidSide, 2>& sides, double step) {
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  RigidWrench out;
  if (!(overlap.volume > 0)) return out;
  const double k = settings.stiffness;
  for (int s = 0; s < 2; ++s) {
    out.force[s] = -k * overlap.dPsidx[s];
    out.torque[s] = -k * overlap.dPsidtheta[s];
  }
  out.energy = k * overlap.psi;
  const double area = overlap.section.norm();
  if (!(area > 0)) return out;  // one inside the other: no normal, the elastic push only
  const Vec3 n = -overlap.section / area, at = overlap.centroid;
  const std::array<Vec3, 2> arm{at - overlap.centre[0], at - overlap.centre[1]};
  const double wn = inverseMassAlong(sides[0], arm[0], n) + inverseMassAlong(sides[1], arm[1], n);
  if (!(wn > 0)) return out;
  // Side 1 seen from c_0: a wrench (F, T) about c_0 is (F, T + r x F) about c_1, r = c_0 - c_1.
  const Vec3 r = overlap.centre[0] - overlap.centre[1];
  Mat6 x = Mat6::Identity();
  x.block<3, 3>(3, 0) << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  Mat6 w0 = Mat6::Zero(), w1 = Mat6::Zero();
  w0.block<3, 3>(0, 0) = sides[0].inverseMass * Eigen::Matrix3d::Identity();
  w0.block<3, 3>(3, 3) = sides[0].inverseInertia;
  w1.block<3, 3>(0, 0) = sides[1].inverseMass * Eigen::Matrix3d::Identity();
  w1.block<3, 3>(3, 3) = sides[1].inverseInertia;
  const Mat6 w = w0 + x.transpose() * w1 * x;
  Vec6 u0, u1;
  u0 << sides[0].velocity, sides[0].angularVelocity;
  u1 << sides[1].velocity, sides[1].angularVelocity;
  const Vec6 u = u0 - x.transpose() * u1;  // the relative twist about c_0
  double z = 0;  // N s/m^3
  const double trace = (w * overlap.damping).trace();
  if (step > 0 && settings.dampingRatio > 0 && trace > 0)
    z = std::min(2 * settings.dampingRatio * std::sqrt(k * area / wn) / area, 0.5 / (step * trace));
  Vec6 wrench = -z * (overlap.damping * u);  // on side 0, about c_0
  const double elastic = out.force[0].dot(n), damper = wrench.head<3>().dot(n);
  if (elastic + damper < 0) wrench *= damper < 0 ? std::max(0.0, -elastic) / -damper : 0.0;  // never pull
  out.normalForce = std::max(0.0, elastic + wrench.head<3>().dot(n));
  Vec3 friction = Vec3::Zero();
  const Vec3 v = (sides[0].velocity + sides[0].angularVelocity.cross(arm[0])) -
                 (sides[1].velocity + sides[1].angularVelocity.cross(arm[1]));
  const Vec3 slip = v - v.dot(n) * n;
  if (settings.friction.coefficient > 0 && out.normalForce > 0 && slip.squaredNorm() > 0) {
    const Vec3 t = slip.normalized();
    const double wt = inverseMassAlong(sides[0], arm[0], t) + inverseMassAlong(sides[1], arm[1], t);
    friction = frictionForce(settings.friction, out.normalForce, slip, wt, step);
  }
  const Vec3 f = wrench.head<3>() + friction, torque = wrench.tail<3>() + arm[0].cross(friction);
  out.force[0] += f;
  out.torque[0] += torque;
  out.force[1] -= f;
  out.torque[1] -= torque + r.cross(f);
  return out;
}

}  // namespace fracture::collide
