#pragma once
// Contact between the deformable bodies and one rigid obstacle (a box or a sphere; static,
// scripted or dynamic), by the same penalty idea as the rest of collide/:
//  - Box: exact overlap volume. The box is cut into its six Kuhn tetrahedra (around one
//    main diagonal) and every element near it is intersected with each (overlapVolume),
//    which sums to the element's exact overlap V with the box, and the contact law acts on
//    it (contact_law.hpp): potential law, node forces -(k V + c Vdot) dV/dx_i with dV/dx_i
//    summed over the six pieces; paper law, k V n at the overlap centroid, n from the
//    area normals of the polygons on the element's boundary and the box's faces (the
//    cuts between the six tets cancel). A box has edges and
//    corners that poke into a body between its nodes, which a node test would miss.
//  - Sphere: node penetration with an area-weighted pressure. A boundary node at depth
//    d = r - |x - c| gets k d A_i along the sphere's normal n, A_i = max(0, -n . N_i) with
//    N_i its share of the area-weighted outward normal of the boundary (nodeAreaNormals,
//    at the current positions): the pressure k d integrated over the surface that faces
//    the sphere (faces edge-on to it, a block's sides, add nothing), the same stiffness
//    as the volume penalty (k V = k A d on a flat patch), so it does not depend on the
//    tessellation, and it sees the exact round surface (a tet-sphere overlap volume has no
//    closed form). It misses a sphere smaller than the elements (state that in a scene).
//    With `sphereMethod` OverlapVolume the sphere is instead the box's kind of obstacle:
//    a polytope of 320 tets (sphere_tets.hpp) of the sphere's volume, each element's
//    exact overlap with it under the contact law, so nothing passes between nodes and
//    the force is the gradient of k V^2 / 2 (no offsets needed: a remesh splits an
//    element's overlap among its pieces, and the sum of their V^2 is at most the old V^2;
//    only an element a crack opens to the surface while it already overlaps the sphere,
//    which needs the sphere past the first layer of elements, would bring its energy at
//    once: not measured).
//  - Triangle mesh (a closed surface; static or scripted): the same node test against the
//    nearest triangle (triangle_mesh_distance.hpp), depth along that triangle's normal,
//    for nodes at most one element height deep (deeper ones are not pushed: the
//    automatic stiffness keeps penetration far below that). Like the sphere it can miss
//    mesh features smaller than the elements.
// A node that reaches the sphere or the mesh through a change of the mesh rather than by
// moving (a crack's remesh made it, or opened it to the surface) starts with its depth
// as an offset that only shrinks: it is pushed by k (d - s) A_i, s = min(s, d) each pass,
// and s is 0 again once it leaves. Why: the node test lets the obstacle sink between
// nodes (up to the sagitta L^2 / (8 r) of an edge under a sphere), so a node a remesh
// makes there starts deep, and without the offset 1/2 k d^2 A_i appeared in one step
// (measured on wall.yaml: 31,315 J from 104 J; docs/contact.md). A copy of a node (a
// split's n-, a pinch's copy: the same position, bit for bit) takes that node's offset
// instead, so a split under the obstacle keeps its pressure. Explicit codes treat
// initial penetrations so; fragment contact's allowance V0 (tet_contact.hpp) is the same
// idea for overlap volumes. Not covered: a node that sank deep past faces edge-on to the
// obstacle (A_i near 0) and whose face then turns towards it gains 1/2 k d^2 dA_i with no
// force doing that work (the node law is not the gradient of its energy; docs/contact.md
// "Node contacts").
// Both add the damper -z A v_n (z = damping x the body's impedance rho c, as for the
// ground: the obstacle is rigid) and penalty Coulomb friction (friction.hpp), with v the
// velocity of the body point relative to the obstacle's surface point.
// The restitution damper (restitution.hpp, the ground's law) acts on each fragment's rigid
// motion while it separates from the obstacle, at the separation speed relative to the
// obstacle's surface; a dynamic obstacle's mass and inertia enter its w_n and it takes
// the reaction -J at p.
// The reaction -f acts on the obstacle at the same point (a dynamic one integrates it in
// advance()), so the pair's linear and angular momentum balance exactly. A scripted
// obstacle's work on the bodies, sum f . v_obstacle, is reported as injectedWork().
// Obstacles touching the ground or each other: obstacle_contact.hpp.
#include <memory>
#include <string>
#include <vector>

#include "collide/boundary.hpp"
#include "collide/contact_law.hpp"
#include "collide/restitution.hpp"
#include "collide/rigid_motion.hpp"
#include "collide/shared_stick_cap.hpp"
#include "collide/tet_geometry.hpp"
#include "collide/triangle_mesh_distance.hpp"
#include "sim/external_force.hpp"

namespace fracture::collide {

struct RigidObstacleSettings {
  std::string name = "obstacle";
  RigidShape shape;
  RigidMotion motion;
  Vec3 gravity = Vec3(0, 0, -9.81);  ///< m/s^2: for a dynamic body and the pendulum's rate
  ContactLaw law = ContactLaw::Potential;  ///< for overlap volumes (box; sphere by volume)
  /// Sphere only: Nodes (the default) pushes each boundary node inside it by k d A_i;
  /// OverlapVolume intersects each element with the sphere as 320 tets (sphere_tets.hpp)
  /// under `law`, as the box: exact for that polytope, it sees the sphere between nodes
  /// and past faces edge-on to it, and under the potential law its force is its energy's
  /// gradient (docs/contact.md, "Sphere by overlap volume").
  enum class SphereMethod { Nodes, OverlapVolume } sphereMethod = SphereMethod::Nodes;
  double stiffness = 0;              ///< N/m^3 (N/m^5 for a box under the potential law); 0: automatic
  double damping = 0.5;              ///< fraction of the body's impedance rho c
  double friction = 0;               ///< Coulomb coefficient (0: off)
  double frictionVelocity = 1e-3;    ///< m/s, see FrictionSettings
  /// The share of normal speed a piece keeps when it leaves the obstacle
  /// (collide/restitution.hpp); 1: no restitution damper. As the ground's.
  double restitution = 0.3;
  /// Dynamic only: the coefficient mu_r of rolling resistance where it presses on a plane,
  /// another obstacle or a mesh (collide/obstacle_contact.hpp, the law of
  /// collide/rolling_resistance.hpp; dimensionless); 0: off.
  double rollingResistance = 0;
};

class RigidContact : public sim::ExternalForce {
public:
  explicit RigidContact(RigidObstacleSettings settings);
  std::string_view name() const override { return settings_.name; }
  void addForces(std::span<const sim::Body> bodies, double time, sim::NodeForces& force) override;
  void addNodeOmegaSq(const sim::Body& body, std::vector<double>& nodeOmegaSq) const override;
  bool markNodesInReach(std::span<const sim::Body> bodies, std::size_t b, double reach,
                        std::vector<std::uint8_t>& mark) const override;
  double dampingRateBound(const sim::Body& body) const override;
  /// From the last addForces: sum k V^2 / (2 A) (box), sum k d^2 A / 2 (sphere), J.
  double potentialEnergy(std::span<const sim::Body> bodies) const override { return energy_; }
  double rigidEnergy() const override;
  double rigidKineticEnergy() const override { return dynamic() ? body_.energy(Vec3::Zero()) : 0.0; }
  double injectedWork() const override { return injected_; }
  // The step the dampers' and the friction's caps take (sim/external_force.hpp).
  void beginStep(double h) override { step_ = h; }
  void advance(std::span<const sim::Body> bodies, double time, double h) override;
  // Checkpoints (collide/contact_state.cpp): pose, rigid-body state, reaction, injected
  // work, stiffness per body, the mesh distance's reach, the step last begun.
  void saveState(sim::StateWriter& out, std::span<const sim::Body> bodies) const override;
  void loadState(sim::StateReader& in, std::span<const sim::Body> bodies) override;

  const RigidObstacleSettings& settings() const { return settings_; }
  /// The pose at the last addForces or advance (the current one), world.
  const RigidPose& pose() const { return pose_; }
  const RigidBodyState& state() const { return body_; }  ///< Dynamic only
  /// Total force and torque (about the centre) the bodies exerted on the obstacle in the
  /// last addForces, N and N m.
  const Vec3& reactionForce() const { return force_; }
  const Vec3& reactionTorque() const { return torque_; }
  bool dynamic() const { return settings_.motion.type == RigidMotion::Type::Dynamic; }
  /// A force on the obstacle from outside the bodies (another obstacle, the ground:
  /// obstacle_contact.hpp) at `point`, added to this step's reaction after addForces.
  void addLoad(const Vec3& f, const Vec3& point) {
    force_ += f;
    torque_ += (point - pose_.position).cross(f);
  }
  /// The same for a force and a torque about the centre.
  void addWrench(const Vec3& f, const Vec3& torque) {
    force_ += f;
    torque_ += torque;
  }

private:
  double stiffnessFor(const sim::Body& body) const;
  bool potential() const;  ///< overlap volumes under the potential law
  /// A box, or a sphere with method OverlapVolume: contact by overlap volume.
  bool overlapVolume() const;
  void refreshBoundaries(std::span<const sim::Body> bodies);
  // Overlap volumes of the boundary elements with the obstacle cut into tets (the box's six
  // Kuhn tets, the sphere's 320), under settings_.law.
  void volumeContacts(std::span<const sim::Body> bodies, sim::NodeForces& force);
  void sphereContacts(std::span<const sim::Body> bodies, sim::NodeForces& force);
  void meshContacts(std::span<const sim::Body> bodies, sim::NodeForces& force);
  // Pressure k (d - s) - z v_n over a node's area along n, plus friction, s the node's
  // offset (updated here); shared by the node tests.
  void nodeContact(const sim::Body& body, std::size_t b, std::size_t i, const Vec3& n, double depth,
                   sim::NodeForces& force);
  // A node test's pass over body b has found boundary node i outside the obstacle.
  void nodeOutside(std::size_t b, std::size_t i) {
    double& s = offset_[b][boundary_[b].nodes[i]];
    if (s != 0) s = 0;
  }
  // The offset an entering boundary node i at `depth` starts with: that of a node at the
  // same position that is not entering, else its depth.
  double enteringOffset(const sim::Body& body, std::size_t b, std::size_t i, double depth) const;
  // Adds f on the body (at `point`, already distributed by the caller) to the reaction.
  void react(const Vec3& f, const Vec3& point);
  // The restitution damper's node forces on body b from the patches gathered since
  // restitution_.begin, and their reactions on the obstacle.
  void applyRestitution(const sim::Body& body, std::size_t b, sim::NodeForces& force);

  RigidObstacleSettings settings_;
  RigidPose pose_;
  RigidBodyState body_;
  double time_ = 0;
  std::vector<MeshBoundary> boundary_;
  std::vector<std::size_t> elementCount_, nodeCount_;
  // The node offsets (see the top): [body][node] on the boundary at the last refresh (empty
  // before the first), [body][boundary index] not on it then (emptied by the next node
  // pass: empty means none), [body][node] the depth s not pressed, m.
  std::vector<std::vector<uint8_t>> knownBoundary_, entering_;
  std::vector<std::vector<double>> offset_;
  mutable std::vector<std::pair<const sim::Body*, double>> stiffness_;
  // volumeContacts' patches of one body, kept for the friction's shared cap.
  struct Touch {
    int32_t element;
    Tet corners;  // world
    ContactResponse response;
    StickPatch stick;
  };
  std::vector<Touch> touches_;
  SharedStickCap stickCap_;
  Vec3 force_ = Vec3::Zero(), torque_ = Vec3::Zero();
  double power_ = 0;     // sum f_on_bodies . v_obstacle(point) at the last addForces, W
  double injected_ = 0;  // J
  double energy_ = 0;    // J
  double step_ = 0;  // s, the step being taken (beginStep); 0 before the first
  std::unique_ptr<TriangleMeshDistance> distance_;  // Mesh: built at the first addForces
  std::vector<std::vector<Vec3>> areaNormal_;       // [body][boundary node], nodeAreaNormals
  std::vector<Tet> obstacleTets_;                   // scratch of volumeContacts: the obstacle as tets (world)
  std::vector<unsigned> obstacleMasks_;             //   and their faces on its surface
  Restitution restitution_;                         // per-pass scratch and fragment labels (no state)
  std::vector<RestitutionLoad> restitutionLoads_;   // scratch
};

}  // namespace fracture::collide
