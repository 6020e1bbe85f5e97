#pragma once
// Rigid obstacles touching the ground and each other: a dynamic sphere or box on a plane
// (the ground or a plane obstacle), against another sphere or box (static, scripted or
// dynamic), and against a triangle-mesh obstacle (static or scripted). The bodies'
// contact with obstacles is RigidContact's; this is the contact between the obstacles
// themselves, under the contact law's rigid rules (contact_law.hpp; docs/contact.md):
//  - Elastic, with a contact plane: the hydrostatic energy E = k psi of the overlap,
//    psi = integral of the depth below the contact plane over the overlap; its gradient
//    is the force k V along the contact normal through the overlap's centre of buoyancy,
//    so the contact is conservative (rigidResponse). Sphere-plane, sphere-sphere,
//    sphere-box and sphere-mesh use the cap (or lens) of the sphere beyond the contact
//    plane, a function of the depth alone; box-plane the exact volume below the plane
//    from the box's six Kuhn tets; box-mesh a spring k d at each corner below the mesh
//    surface (mesh_obstacle_overlap.hpp).
//  - Elastic, box against box: E = k psi with psi the integral of one box's depth field
//    over the exact overlap (box_box_overlap.hpp), its gradient as force and moment
//    (rigidFieldResponse): k V against a face, as box-plane.
//  - Stiffness: rigid means stiff as the step allows: k = (0.2 / h)^2 / (w A_max), h the
//    largest step so far (this one included), w = 1/m_a + 1/m_b, A_max the largest section the overlap can
//    have (pi r^2 for a sphere, half the surface for a box, 8 corners for box-mesh), so
//    the contact's frequency stays below 0.2 / h, ten times inside the explicit limit
//    2 / h: a dynamic ball sinks a fraction of a millimetre into the floor, not centimetres.
//  - Damping at the obstacle's `damping` as a ratio of critical (0.5: a bounce keeps
//    about 3% of its energy), friction at the larger of the two sides' coefficients, so
//    that a ball that lands with spin or speed rolls.
// The reaction acts on each dynamic side at the contact point; a scripted side's work
// is reported as injected. Not modelled: two mesh obstacles (neither can be dynamic), and
// a mesh feature pressed into a box between its corners.
#include <memory>
#include <vector>

#include "collide/contact_law.hpp"
#include "collide/ground_contact.hpp"
#include "collide/rigid_contact.hpp"
#include "collide/triangle_mesh_distance.hpp"

namespace fracture::collide {

/// Overlap geometry of each pair of shapes the law sees; the first shape is pushed along
/// `normal`. Empty (volume 0) when apart.
RigidOverlap spherePlaneOverlap(const Vec3& centre, double radius, const Vec3& normal, double offset);
RigidOverlap sphereSphereOverlap(const Vec3& centre_a, double radius_a, const Vec3& centre_b, double radius_b);
RigidOverlap sphereBoxOverlap(const Vec3& centre, double radius, const RigidPose& box, const Vec3& half_extents);
RigidOverlap boxPlaneOverlap(const RigidPose& box, const Vec3& half_extents, const Vec3& normal, double offset);

class ObstacleContact : public sim::ExternalForce {
public:
  /// `obstacles` are the world's RigidContacts (this must be added to the world after
  /// them: it adds to their reactions after their own addForces); `planes` its grounds.
  ObstacleContact(std::vector<RigidContact*> obstacles, std::vector<GroundSettings> planes);
  ~ObstacleContact() override;
  std::string_view name() const override { return "obstacle contact"; }
  void addForces(std::span<const sim::Body> bodies, double time, sim::NodeForces& force) override;
  double potentialEnergy(std::span<const sim::Body>) const override { return energy_; }
  double injectedWork() const override { return injected_; }
  // The stiffness takes the largest step so far, this one included; the dampers', the
  // friction's and the rolling's caps take this step (sim/external_force.hpp).
  void beginStep(double h) override;
  void advance(std::span<const sim::Body> bodies, double time, double h) override;
  // Checkpoints (collide/contact_state.cpp): the steps, injected work, energy.
  void saveState(sim::StateWriter& out, std::span<const sim::Body> bodies) const override;
  void loadState(sim::StateReader& in, std::span<const sim::Body> bodies) override;

  /// Contacts found in the last addForces.
  std::size_t lastContacts() const { return contacts_; }

private:
  // The law on one overlap between a and b (b null: a plane, whose friction is given);
  // `rolls`: with rolling resistance (not for one of a box's corner springs).
  void respond(RigidContact& a, RigidContact* b, double plane_friction, double largest_section,
               const RigidOverlap& overlap, bool rolls = true);
  // Rolling resistance on that overlap, pressed with `push` (N): the couples.
  void roll(RigidContact& a, RigidContact* b, const RigidOverlap& overlap, double push);
  // The depth-field law (box against box) between a and b.
  void respondField(RigidContact& a, RigidContact& b, double largest_section, const RigidFieldOverlap& overlap);
  // Obstacles i and j, whichever shapes they are.
  void touch(std::size_t i, std::size_t j);

  std::vector<RigidContact*> obstacles_;
  std::vector<GroundSettings> planes_;
  std::vector<std::unique_ptr<TriangleMeshDistance>> meshDistance_;  // per obstacle; mesh ones only
  double largestStep_ = 0;  // s, so far, this one included (the stiffness's)
  double step_ = 0;         // s, the step being taken (the caps')
  double injected_ = 0;  // J
  double energy_ = 0;    // J
  double power_ = 0;     // W, a scripted side's at the last addForces
  std::size_t contacts_ = 0;
};

}  // namespace fracture::collide
