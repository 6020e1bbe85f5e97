#include "collide/rigid_contact.hpp"

#include <algorithm>
#include <cmath>

#include "collide/contact_bounds.hpp"
#include "collide/contact_law.hpp"
#include "collide/kuhn_tets.hpp"
#include "collide/overlap_volume.hpp"
#include "collide/sphere_tets.hpp"

namespace fracture::collide {

using sim::Body;


RigidContact::RigidContact(RigidObstacleSettings settings)
    : settings_(std::move(settings)), restitution_(settings_.restitution) {
  pose_ = scriptedPose(settings_.motion, settings_.gravity, 0.0);
  if (settings_.motion.type == RigidMotion::Type::Dynamic) {
    pose_ = settings_.motion.initial;
    body_.initialize(pose_, settings_.motion.mass, settings_.motion.mass * settings_.shape.unitInertia());
  }
}

bool RigidContact::overlapVolume() const {
  return settings_.shape.type == RigidShape::Type::Box ||
         (settings_.shape.type == RigidShape::Type::Sphere &&
          settings_.sphereMethod == RigidObstacleSettings::SphereMethod::OverlapVolume);
}

bool RigidContact::potential() const { return settings_.law == ContactLaw::Potential && overlapVolume(); }

double RigidContact::stiffnessFor(const Body& body) const {
  if (settings_.stiffness > 0) return settings_.stiffness;
  for (const auto& [b, k] : stiffness_)
    if (b == &body) return k;
  stiffness_.emplace_back(&body, potential() ? automaticPotentialStiffness(body) : automaticStiffness(body));
  return stiffness_.back().second;
}

void RigidContact::refreshBoundaries(std::span<const Body> bodies) {
  bool changed = boundary_.size() != bodies.size();
  for (std::size_t b = 0; !changed && b < bodies.size(); ++b)
    changed = bodies[b].mesh.elementCount() != elementCount_[b] || bodies[b].mesh.nodeCount() != nodeCount_[b];
  if (!changed) return;
  boundary_.resize(bodies.size());
  elementCount_.resize(bodies.size());
  nodeCount_.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    boundary_[b] = meshBoundary(bodies[b].mesh);
    elementCount_[b] = bodies[b].mesh.elementCount();
    nodeCount_[b] = bodies[b].mesh.nodeCount();
  }
  if (overlapVolume()) return;  // no node test: no offsets
  knownBoundary_.resize(bodies.size());
  entering_.resize(bodies.size());
  offset_.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const MeshBoundary& bd = boundary_[b];
    std::vector<uint8_t>& known = knownBoundary_[b];
    const bool first = known.empty();  // the first sight of the body: nothing enters
    entering_[b].assign(bd.nodes.size(), 0);
    for (std::size_t i = 0; i < bd.nodes.size(); ++i) {
      const auto node = static_cast<std::size_t>(bd.nodes[i]);
      entering_[b][i] = !first && (node >= known.size() || !known[node]);
    }
    known.assign(bodies[b].mesh.nodeCount(), 0);
    for (const int32_t node : bd.nodes) known[node] = 1;
    offset_[b].resize(bodies[b].mesh.nodeCount(), 0.0);
  }
}

double RigidContact::enteringOffset(const Body& body, std::size_t b, std::size_t i, double depth) const {
  const MeshBoundary& bd = boundary_[b];
  const Vec3& x = body.mesh.world[bd.nodes[i]];
  for (std::size_t j = 0; j < bd.nodes.size(); ++j)
    if (!entering_[b][j] && body.mesh.world[bd.nodes[j]] == x) return offset_[b][bd.nodes[j]];
  return depth;
}

void RigidContact::react(const Vec3& f, const Vec3& point) {
  addLoad(-f, point);
  power_ += f.dot(pose_.velocityAt(point));
}

void RigidContact::applyRestitution(const Body& body, std::size_t b, sim::NodeForces& force) {
  restitutionLoads_.clear();
  RigidCounterpart other;
  if (dynamic()) {
    const Mat3 r = body_.pose.orientation.toRotationMatrix();
    other.centre = pose_.position;
    other.inverseMass = 1 / body_.mass;
    other.inverseInertia = r * body_.inertiaBody.inverse() * r.transpose();
  }
  restitution_.apply(body, stiffnessFor(body), step_, force[b], dynamic() ? &other : nullptr, &restitutionLoads_);
  // J on the body at p: its reaction on the obstacle (a dynamic one moves with it), and
  // a scripted one's work J.u on the body (react).
  for (const RestitutionLoad& l : restitutionLoads_) react(l.force, l.point);
}

void RigidContact::addForces(std::span<const Body> bodies, double time, sim::NodeForces& force) {
  if (settings_.motion.type == RigidMotion::Type::Dynamic)
    pose_ = body_.pose;
  else
    pose_ = scriptedPose(settings_.motion, settings_.gravity, time);
  time_ = time;
  refreshBoundaries(bodies);
  for (const Body& b : bodies) stiffnessFor(b);
  force_.setZero();
  torque_.setZero();
  power_ = 0;
  energy_ = 0;
  if (!overlapVolume()) {
    areaNormal_.resize(bodies.size());
    for (std::size_t b = 0; b < bodies.size(); ++b) nodeAreaNormals(bodies[b].mesh, boundary_[b], areaNormal_[b]);
  }
  if (overlapVolume())
    volumeContacts(bodies, force);
  else if (settings_.shape.type == RigidShape::Type::Sphere)
    sphereContacts(bodies, force);
  else
    meshContacts(bodies, force);
}

void RigidContact::volumeContacts(std::span<const Body> bodies, sim::NodeForces& force) {
  const RigidShape& shape = settings_.shape;
  const bool sphere = shape.type == RigidShape::Type::Sphere;
  const Mat3 r = pose_.orientation.toRotationMatrix();
  const Vec3 reach = sphere ? Vec3::Constant(shape.radius * sphereTets().scale) : shape.worldHalfExtents(pose_.orientation);
  const Vec3 lo = pose_.position - reach, hi = pose_.position + reach;
  // The obstacle's tets (world), each with the mask of its faces on the obstacle's surface.
  std::vector<Tet>& obstacleTets = obstacleTets_;
  std::vector<unsigned>& surfaceMask = obstacleMasks_;
  obstacleTets.clear();
  surfaceMask.clear();
  const SphereTets* ball = sphere ? &sphereTets() : nullptr;
  const double outerRadius = sphere ? shape.radius * ball->scale : 0.0;
  // The sphere's 320 are placed when an element first comes near it (most passes of a
  // ball in flight have none).
  const auto placeSphere = [&] {
    if (!sphere || !obstacleTets.empty()) return;
    for (const auto& corners : ball->corners) {
      Tet t;
      for (int i = 0; i < 4; ++i) t[i] = pose_.position + r * (shape.radius * corners[i]);
      obstacleTets.push_back(t);
      surfaceMask.push_back(1u);  // face 0, opposite the centre
    }
  };
  if (!sphere) {
    const KuhnTets& kuhn = kuhnTets();
    for (int t = 0; t < 6; ++t) {
      Tet box;
      for (int i = 0; i < 4; ++i) box[i] = pose_.position + r * kuhn.corners[t][i].cwiseProduct(shape.halfExtents);
      obstacleTets.push_back(box);
      surfaceMask.push_back(kuhn.surfaceMask[t]);
    }
  }
  const FrictionSettings friction{settings_.friction, settings_.frictionVelocity};
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const sim::TetMesh& m = bodies[b].mesh;
    const ContactLawSettings law{settings_.law, stiffnessFor(bodies[b]), settings_.damping * impedance(bodies[b]),
                                 friction};
    if (restitution_.active()) restitution_.begin(bodies[b]);
    touches_.clear();
    for (int32_t e : boundary_[b].elements) {
      const sim::Tet& t = m.elements[e];
      Vec3 elo = m.world[t[0]], ehi = m.world[t[0]];
      for (int i = 1; i < 4; ++i) {
        elo = elo.cwiseMin(m.world[t[i]]);
        ehi = ehi.cwiseMax(m.world[t[i]]);
      }
      if ((ehi.array() < lo.array()).any() || (elo.array() > hi.array()).any()) continue;
      const Tet x = worldCorners(m, e);
      ContactPatch patch;
      patch.count = 4;
      Vec3 moment = Vec3::Zero(), normal = Vec3::Zero();
      // The sphere: only the tets whose cone (sphere_tets.hpp) meets the cone from the
      // centre around the element's bounding ball (centre m, radius rho), none when that
      // ball is beyond the polytope's vertices. Both conservative: a pair left out has no
      // overlap. rho is inflated by far more than rounding.
      Vec3 u = Vec3::Zero();
      double cosAlpha = -1, sinAlpha = 0;
      if (sphere) {
        const Vec3 mid = 0.5 * (elo + ehi);
        const double rho = 0.5 * (ehi - elo).norm() * (1 + 1e-9);
        const Vec3 towards = mid - pose_.position;
        const double dist = towards.norm();
        if (dist - rho >= outerRadius) continue;
        // A face plane with the polytope wholly beyond it (its vertices' sphere) separates
        // (after the bounding ball: this one costs the four planes).
        const TetPlanes planes = tetPlanes(x);
        bool apart = false;
        for (int f = 0; f < 4 && !apart; ++f)
          apart = planes.normal[f].squaredNorm() > 0 && planes.signedDistance(f, pose_.position) >= outerRadius;
        if (apart) continue;
        if (dist > rho) {
          u = r.transpose() * (towards / dist);  // in the ball's frame, where its cones are
          sinAlpha = rho / dist;
          cosAlpha = std::sqrt(1 - sinAlpha * sinAlpha);
        }
        placeSphere();
      }
      for (std::size_t j = 0; j < obstacleTets.size(); ++j) {
        // cos(alpha + beta) <= u . axis: the two cones meet (alpha + beta < pi here).
        if (sphere && cosAlpha > -1 &&
            u.dot(ball->axis[j]) < cosAlpha * ball->cosHalfAngle[j] - sinAlpha * ball->sinHalfAngle[j])
          continue;
        const TetIntersection inter = intersectTets(x, obstacleTets[j]);
        if (inter.relation == TetRelation::Separated) continue;
        const TetOverlap o = overlapMoments(inter, x, obstacleTets[j]);
        if (!(o.volume > 0)) continue;
        patch.volume += o.volume;
        moment += o.volume * o.centroid;
        if (potential()) {
          // V is the sum over the obstacle's tets; only the element's nodes move with the
          // body (the obstacle's side is its rigid motion, subtracted from the velocities).
          const OverlapGradient g = overlapGradient(inter, x, obstacleTets[j]);
          for (int i = 0; i < 4; ++i) patch.dV.gradient[i] += g.gradient[i];
        } else {
          normal += surfaceAreaNormal(inter, obstacleTets[j], boundary_[b].faceMask[e], surfaceMask[j]);
        }
      }
      if (!(patch.volume > 0)) continue;
      const Vec3 c = moment / patch.volume;
      if (!potential()) {
        patch.area = normal.norm();
        if (patch.area > 0) {
          patch.normal = normal / patch.area;
        } else if (sphere) {  // deep inside: out along the radius (at the centre: up)
          const Vec3 out = c - pose_.position;
          patch.normal = out.norm() > 0 ? Vec3(out.normalized()) : Vec3::UnitZ();
        } else {  // deep inside: out through the nearest face of the box
          const Vec3 local = r.transpose() * (c - pose_.position);
          int axis = 0;
          double best = INFINITY;
          for (int i = 0; i < 3; ++i)
            if (shape.halfExtents[i] - std::abs(local[i]) < best) {
              best = shape.halfExtents[i] - std::abs(local[i]);
              axis = i;
            }
          patch.normal = r.col(axis) * (local[axis] < 0 ? -1.0 : 1.0);
        }
      }
      const Eigen::Vector4d w = barycentricCoordinates(x, c);
      for (int i = 0; i < 4; ++i) {
        patch.weight[i] = w[i];
        patch.velocity[i] = m.velocity[t[i]] - pose_.velocityAt(x[i]);
        patch.inverseMass[i] = m.fixed[t[i]] ? 0.0 : 1.0 / m.mass[t[i]];
      }
      Touch touch{e, x, contactResponse(law, patch, step_), {}};
      touch.stick.count = 4;
      for (int i = 0; i < 4; ++i) {
        touch.stick.node[i] = static_cast<std::size_t>(t[i]);
        touch.stick.weight[i] = w[i];
        touch.stick.inverseMass[i] = patch.inverseMass[i];
      }
      touch.stick.gain = touch.response.frictionGain;
      energy_ += touch.response.energy;
      if (restitution_.active()) {
        const PatchSpring spring = patchSpring(patch, settings_.law);
        restitution_.add(t[0], touch.response.normalForce * spring.normal, c, spring.perStiffness,
                         pose_.velocityAt(c));
      }
      touches_.push_back(touch);
    }
    // The friction's cap over the elements that share a node (shared_stick_cap.hpp), then
    // the forces and their reactions.
    if (friction.coefficient > 0 && step_ > 0)
      stickCap_.cap(m.nodeCount(), step_, [&](auto&& visit) {
        for (Touch& touch : touches_) visit(touch.stick, touch.response.friction, touch.response.force);
      });
    for (const Touch& touch : touches_) {
      const sim::Tet& t = m.elements[touch.element];
      for (int i = 0; i < 4; ++i) {
        force[b][t[i]] += touch.response.force[i];
        react(touch.response.force[i], touch.corners[i]);  // sum_i w_i x_i = c: the same net moment as at c
      }
    }
    if (restitution_.active()) applyRestitution(bodies[b], b, force);
  }
}

void RigidContact::nodeContact(const Body& body, std::size_t b, std::size_t i, const Vec3& n, double depth,
                               sim::NodeForces& force) {
  const sim::TetMesh& m = body.mesh;
  const int32_t node = boundary_[b].nodes[i];
  double& s = offset_[b][node];
  if (!entering_[b].empty() && entering_[b][i]) s = enteringOffset(body, b, i, depth);
  s = std::min(s, depth);
  const double area = std::max(0.0, -n.dot(areaNormal_[b][i]));
  if (!(area > 0) || !(depth > s)) return;
  depth -= s;
  const ContactLawSettings law{settings_.law, stiffnessFor(body), settings_.damping * impedance(body),
                               {settings_.friction, settings_.frictionVelocity}};
  const ContactResponse r = nodePressure(law, depth, area, n, m.velocity[node] - pose_.velocityAt(m.world[node]),
                                         m.fixed[node] ? 0.0 : 1.0 / m.mass[node], step_);
  force[b][node] += r.force[0];
  react(r.force[0], m.world[node]);
  energy_ += r.energy;
  if (restitution_.active())  // force k d A: spring k A
    restitution_.add(node, r.normalForce * n, m.world[node], area, pose_.velocityAt(m.world[node]));
}

void RigidContact::sphereContacts(std::span<const Body> bodies, sim::NodeForces& force) {
  const double radius = settings_.shape.radius;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const sim::TetMesh& m = bodies[b].mesh;
    const MeshBoundary& bd = boundary_[b];
    if (restitution_.active()) restitution_.begin(bodies[b]);
    for (std::size_t i = 0; i < bd.nodes.size(); ++i) {
      const Vec3 offset = m.world[bd.nodes[i]] - pose_.position;
      const double distanceSq = offset.squaredNorm();
      if (distanceSq >= radius * radius || !(distanceSq > 0)) {  // outside, or at the centre: no direction
        nodeOutside(b, i);
        continue;
      }
      const double distance = std::sqrt(distanceSq);
      nodeContact(bodies[b], b, i, offset / distance, radius - distance, force);
    }
    entering_[b].clear();  // consumed: later passes on this mesh see no entering node
    if (restitution_.active()) applyRestitution(bodies[b], b, force);
  }
}

void RigidContact::meshContacts(std::span<const Body> bodies, sim::NodeForces& force) {
  if (!distance_) {
    double reach = 0;
    for (const Body& body : bodies) reach = std::max(reach, sim::meanMinimumAltitude(body.mesh));
    const TriangleSurfaceShape& s = *settings_.shape.surface;
    distance_ = std::make_unique<TriangleMeshDistance>(s.vertices, s.triangles, reach);
  }
  const Mat3 r = pose_.orientation.toRotationMatrix();
  const double outer = distance_->boundingRadius() + distance_->reach();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const sim::TetMesh& m = bodies[b].mesh;
    const MeshBoundary& bd = boundary_[b];
    if (restitution_.active()) restitution_.begin(bodies[b]);
    for (std::size_t i = 0; i < bd.nodes.size(); ++i) {
      const Vec3 offset = m.world[bd.nodes[i]] - pose_.position;
      TriangleMeshDistance::Hit hit;
      if (offset.squaredNorm() > outer * outer || !distance_->nearest(r.transpose() * offset, hit) ||
          !(hit.signedDistance < 0)) {
        nodeOutside(b, i);
        continue;
      }
      nodeContact(bodies[b], b, i, r * hit.normal, -hit.signedDistance, force);
    }
    entering_[b].clear();  // consumed: later passes on this mesh see no entering node
    if (restitution_.active()) applyRestitution(bodies[b], b, force);
  }
}

void RigidContact::advance(std::span<const Body>, double, double h) {
  switch (settings_.motion.type) {
    case RigidMotion::Type::Dynamic:
      body_.advance(force_, torque_, settings_.gravity, h);
      pose_ = body_.pose;
      break;
    case RigidMotion::Type::Linear:
    case RigidMotion::Type::Pendulum:
      injected_ += h * power_;
      pose_ = scriptedPose(settings_.motion, settings_.gravity, time_ + h);
      break;
    default:
      break;
  }
}

double RigidContact::rigidEnergy() const {
  return settings_.motion.type == RigidMotion::Type::Dynamic ? body_.energy(settings_.gravity) : 0.0;
}

namespace {
// A dynamic obstacle on the penalty springs: at most half its surface pressed in, k A / M
// (and z A / M for the damper). Added to the body's bound so the step also keeps the
// light projectile stable.
double rigidShare(const RigidObstacleSettings& s, double perArea) {
  if (s.motion.type != RigidMotion::Type::Dynamic || !(s.motion.mass > 0)) return 0.0;
  return perArea * 0.5 * s.shape.surfaceArea() / s.motion.mass;
}

// The surface area per mass of each boundary node, m^2/kg (0 at the others): a sphere or
// mesh contact presses each node on its own over its area A_i (nodePressure).
std::vector<double> nodeAreaPerMass(const sim::TetMesh& mesh) {
  const MeshBoundary bd = meshBoundary(mesh);
  std::vector<double> perNode(mesh.nodeCount(), 0.0);
  for (std::size_t i = 0; i < bd.nodes.size(); ++i)
    if (mesh.mass[bd.nodes[i]] > 0) perNode[bd.nodes[i]] = bd.nodeArea[i] / mesh.mass[bd.nodes[i]];
  return perNode;
}

double maxNodeAreaPerMass(const sim::TetMesh& mesh) {
  const std::vector<double> perNode = nodeAreaPerMass(mesh);
  return perNode.empty() ? 0.0 : *std::max_element(perNode.begin(), perNode.end());
}
}  // namespace

void RigidContact::addNodeOmegaSq(const Body& body, std::vector<double>& nodeOmegaSq) const {
  const double k = stiffnessFor(body);
  // The obstacle's own row (its rigid motion on the springs), added at every node as the
  // bound has always added it. Potential law: sum over the elements of
  // k |dV/dx_box| sum_j |dV/dx_j| / M, with the patches at most half the box's surface
  // and sum_j below an element's surface.
  double own, scale;
  std::vector<double> row;
  if (potential()) {
    own = kPotentialHessianMargin * rigidShare(settings_, k * maxElementSurface(body.mesh));
    scale = kPotentialHessianMargin * k;
    row = potentialRowPerNodeMass(body.mesh);
  } else {
    own = rigidShare(settings_, k);
    scale = k;
    // Sphere and mesh: a node alone on a spring k A_i.
    row = overlapVolume() ? sectionPerNodeMass(body.mesh) : nodeAreaPerMass(body.mesh);
  }
  for (std::size_t n = 0; n < row.size(); ++n) nodeOmegaSq[n] += own + scale * row[n];
}

bool RigidContact::markNodesInReach(std::span<const Body> bodies, std::size_t b, double reach,
                                    std::vector<std::uint8_t>& mark) const {
  // The elements whose box comes within reach of the obstacle where it is now: of its
  // world box (a box), of its bounding sphere (a sphere, its polytope of equal volume
  // reaching 1.0115 r, and a mesh).
  const sim::TetMesh& m = bodies[b].mesh;
  const RigidShape& shape = settings_.shape;
  const Vec3 c = pose_.position;
  const bool box = shape.type == RigidShape::Type::Box;
  const Vec3 half = box ? Vec3(shape.worldHalfExtents(pose_.orientation).array() + reach) : Vec3::Zero();
  const double r = (shape.type == RigidShape::Type::Sphere ? 1.02 : 1.0) * shape.radius + reach;
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    const sim::Tet& t = m.elements[e];
    Vec3 lo = m.world[t[0]], hi = lo;
    for (int j = 1; j < 4; ++j) {
      lo = lo.cwiseMin(m.world[t[j]]);
      hi = hi.cwiseMax(m.world[t[j]]);
    }
    const bool near = box ? ((lo - c).array() <= half.array()).all() && ((c - hi).array() <= half.array()).all()
                          : (c.cwiseMax(lo).cwiseMin(hi) - c).squaredNorm() <= r * r;
    if (near)
      for (int32_t n : t) mark[n] = 1;
  }
  return true;
}

double RigidContact::dampingRateBound(const Body& body) const {
  const double z = settings_.damping * impedance(body);
  const double own = rigidShare(settings_, z);
  // The potential law caps the damping with the body's node masses, not the obstacle's:
  // only the obstacle's share stays.
  if (settings_.law == ContactLaw::Potential) return own;
  if (overlapVolume()) return own + z * maxSectionPerNodeMass(body.mesh);
  return own + z * maxNodeAreaPerMass(body.mesh);
}

}  // namespace fracture::collide
