#include "app/world_builder.hpp"

#include <sstream>

#include "app/meshing.hpp"
#include "collide/ground_contact.hpp"
#include "collide/rigid_contact.hpp"
#include "collide/tet_contact.hpp"
#include "sim/fracture.hpp"
#include "sim/mesh_order.hpp"
#include "sim/error.hpp"

namespace fracture::app {

sim::World buildWorld(const Scene& scene, BuildReport* report) {
  sim::World world;
  world.gravity = scene.gravity;
  world.integrator = scene.integrator;
  world.requestedStep = scene.timeStep;
  world.safetyFactor = scene.safety;
  world.maxElements = scene.maxElements;
  world.maxNodes = scene.maxNodes;
  for (const BodySpec& spec : scene.bodies) {
    RawTetMesh raw = meshShape(spec.shape, spec.meshSize);
    // Once, before anything is cached: neighbours in space become neighbours in memory.
    sim::reorderForLocality(raw.nodes, raw.elements);
    sim::Body body;
    body.name = spec.name;
    body.material = scene.materials.at(spec.material);
    sim::TetMesh& m = body.mesh;
    // Material coordinates are the placed rest shape: the material frame is the
    // world frame at t = 0.
    for (const Vec3& u : raw.nodes) {
      const Vec3 x = spec.placement.orientation * u + spec.placement.position;
      const int32_t n = m.addNode(x);
      m.velocity[n] = spec.velocity + spec.angularVelocity.cross(x - spec.placement.position);
    }
    m.elements = std::move(raw.elements);
    m.initialize(body.material);
    std::size_t pinned = 0;
    for (const sim::FixedRegion& f : spec.fixed) pinned += sim::fixNodes(m, f);
    if (!spec.fixed.empty() && pinned == 0)
      throw inputError(spec.where + ": bodies." + spec.name + ".fixed selects no node of the body");
    if (report) report->fixedNodes.push_back(pinned);
    world.bodies.push_back(std::move(body));
  }
  // Pay for use: the fracture stage exists only if some body can break.
  bool breakable = false;
  for (const sim::Body& b : world.bodies) breakable = breakable || b.material.breakable();
  if (breakable) world.postStepStages.push_back(std::make_unique<sim::FractureStage>(scene.fracture));
  for (const ObstacleSpec& o : scene.obstacles) {
    if (o.type == ObstacleSpec::Type::Plane) {
      collide::GroundSettings ground = o.ground;
      ground.law = scene.contact.settings.law;  // contact.law applies to every contact
      world.externalForces.push_back(std::make_unique<collide::GroundContact>(ground));
    } else {
      collide::RigidObstacleSettings rigid = o.rigid;
      rigid.gravity = scene.gravity;
      rigid.law = scene.contact.settings.law;
      world.externalForces.push_back(std::make_unique<collide::RigidContact>(rigid));
    }
  }
  // Pay for use: the tet-tet broad phase exists only when two bodies could meet or a
  // body could break into fragments that meet (or the scene asks for self contact).
  // Planes and rigid obstacles test the bodies directly and never need it.
  const bool selfAlways = scene.contact.settings.self == collide::TetContactSettings::Self::All;
  if (world.bodies.size() > 1 || breakable || selfAlways)
    world.externalForces.push_back(std::make_unique<collide::TetContact>(scene.contact.settings));
  world.initialize();
  // The automatic step comes from the meshes, so it is bounded here (kMaxSteps).
  const double steps = scene.duration / world.timeStep();
  if (scene.timeStep == 0 && !(steps <= kMaxSteps)) {
    const BodySpec& spec = scene.bodies[world.stableStepBound().body];
    std::ostringstream m;
    m << spec.where << ": bodies." << spec.name << " needs a time step of " << world.timeStep()
      << " s, which gives more than a billion steps for the duration " << scene.duration
      << " s (is its mesh or scale far too small?)";
    throw inputError(m.str());
  }
  return world;
}

}  // namespace fracture::app
