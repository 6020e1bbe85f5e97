#include "app/run/world_builder.hpp"

#include <algorithm>
#include <sstream>

#include "app/mesh_io/meshing.hpp"
#include "app/mesh_io/region_surfaces.hpp"
#include "app/mesh_io/structured_box.hpp"
#include "app/mesh_io/surface_file.hpp"
#include "app/run/start_overlap.hpp"
#include "app/scene/material_regions.hpp"
#include "sim/mesh_order.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace {

// One placement path for every mesh: material coordinates are the placed rest shape
// (the material frame is the world frame at t = 0).
sim::Body placedBody(const Scene& scene, const BodySpec& spec, RawTetMesh raw, std::size_t& pinned) {
  // Once, before anything is cached: neighbours in space become neighbours in memory.
  sim::reorderForLocality(raw.nodes, raw.elements);
  sim::Body body;
  body.name = spec.name;
  // Each element's material from the regions and CSG operands (after the reordering:
  // the indices follow the final element order).
  const ElementMaterials materials = assignElementMaterials(spec, raw.nodes, raw.elements, regionSurfaces(spec));
  body.material = scene.materials.at(materials.names[0]);
  for (std::size_t k = 1; k < materials.names.size(); ++k)
    body.regionMaterials.push_back(scene.materials.at(materials.names[k]));
  sim::TetMesh& m = body.mesh;
  for (const Vec3& u : raw.nodes) {
    const Vec3 x = spec.placement.orientation * u + spec.placement.position;
    const int32_t n = m.addNode(x);
    m.velocity[n] = spec.velocity + spec.angularVelocity.cross(x - spec.placement.position);
  }
  m.elements = std::move(raw.elements);
  m.materialIndex = materials.index;
  m.initialize(body.materials());
  pinned = 0;
  for (const sim::FixedRegion& f : spec.fixed) pinned += sim::fixNodes(m, f);
  if (!spec.fixed.empty() && pinned == 0)
    throw inputError(spec.where + ": bodies." + spec.name + ".fixed selects no node of the body");
  return body;
}

// Obstacles, then body-body contact, each kept by its type in `parts`.
void addContacts(const Scene& scene, bool breakable, sim::World& world, WorldParts& parts) {
  for (const ObstacleSpec& o : scene.obstacles) {
    if (o.type == ObstacleSpec::Type::Plane) {
      collide::GroundSettings settings = o.ground;
      settings.law = scene.contact.settings.law;  // contact.law applies to every contact
      auto ground = std::make_unique<collide::GroundContact>(settings);
      parts.grounds.push_back(ground.get());
      world.externalForces.push_back(std::move(ground));
    } else {
      collide::RigidObstacleSettings settings = rigidObstacleSettings(o, scene.gravity);
      settings.law = scene.contact.settings.law;
      auto rigid = std::make_unique<collide::RigidContact>(settings);
      parts.obstacles.push_back(rigid.get());
      world.externalForces.push_back(std::move(rigid));
    }
  }
  // Obstacles against the ground and each other, after every RigidContact (it adds to
  // their reactions): only when a dynamic one has something to touch.
  const bool anyDynamic = std::any_of(parts.obstacles.begin(), parts.obstacles.end(),
                                      [](const collide::RigidContact* r) { return r->dynamic(); });
  if (anyDynamic && (!parts.grounds.empty() || parts.obstacles.size() > 1)) {
    std::vector<collide::GroundSettings> planes;
    for (const collide::GroundContact* g : parts.grounds) planes.push_back(g->settings());
    auto between = std::make_unique<collide::ObstacleContact>(parts.obstacles, std::move(planes));
    parts.obstacleContact = between.get();
    world.externalForces.push_back(std::move(between));
  }
  // Pay for use: the tet-tet broad phase exists only when two bodies could meet or a
  // body could break into fragments that meet (or the scene asks for self contact).
  // Planes and rigid obstacles test the bodies directly and never need it.
  const bool selfAlways = scene.contact.settings.self == collide::TetContactSettings::Self::All;
  if (world.bodies.size() > 1 || breakable || selfAlways) {
    auto tet = std::make_unique<collide::TetContact>(scene.contact.settings);
    parts.tetContact = tet.get();
    world.externalForces.push_back(std::move(tet));
  }
}

// The automatic step comes from the meshes, so it is bounded here (kMaxSteps).
void requireFiniteRun(const Scene& scene, const sim::World& world) {
  const double steps = scene.duration / world.timeStep();
  if (scene.timeStep == 0 && !(steps <= kMaxSteps)) {
    const BodySpec& spec = scene.bodies[world.stableStepBound().body];
    std::ostringstream m;
    m << spec.where << ": bodies." << spec.name << " needs a time step of " << world.timeStep()
      << " s, which gives more than a billion steps for the duration " << scene.duration
      << " s (is its mesh or scale far too small?)";
    throw inputError(m.str());
  }
}

}  // namespace

collide::RigidObstacleSettings rigidObstacleSettings(const ObstacleSpec& o, const sim::Vec3& gravity) {
  collide::RigidObstacleSettings rigid = o.rigid;
  rigid.gravity = gravity;
  if (o.type == ObstacleSpec::Type::Mesh) {
    TriangleSurface surface = readSurfaceFile(o.surfacePath, o.surfaceScale);
    requireClosedSurface(surface, o.surfacePath);
    requireOutwardSurface(surface, o.surfacePath);
    auto shape = std::make_shared<collide::TriangleSurfaceShape>();
    shape->vertices = std::move(surface.vertices);
    shape->triangles = std::move(surface.triangles);
    for (const Vec3& v : shape->vertices) rigid.shape.radius = std::max(rigid.shape.radius, v.norm());
    rigid.shape.surface = std::move(shape);
  }
  return rigid;
}

BuiltWorld buildWorld(const Scene& scene, const BuildOptions& options) {
  BuiltWorld built;
  sim::World& world = built.world;
  WorldParts& parts = built.parts;
  world.gravity = scene.gravity;
  if (scene.integrator) world.integrator = *scene.integrator;
  world.requestedStep = scene.timeStep;
  world.safetyFactor = scene.safety;
  world.contactBound = scene.contactBound;
  world.massScaling = scene.massScaling;
  world.maxElements = scene.maxElements;
  world.maxNodes = scene.maxNodes;
  std::size_t elements = 0;  // so far: the initial meshes share one budget (app/mesh_io/meshing.hpp)
  for (const BodySpec& spec : scene.bodies) {
    const bool structured = (options.structuredBoxes || spec.structured) && spec.shape.type == Shape::Type::Box;
    const MeshBudget budget = meshBudget(scene, spec, elements);
    RawTetMesh raw = structured ? structuredBoxMesh(spec.shape, spec.meshSize, budget)
                                : meshShape(spec.shape, spec.meshSize, budget);
    elements += raw.elements.size();
    std::size_t pinned = 0;
    world.bodies.push_back(placedBody(scene, spec, std::move(raw), pinned));
    parts.fixedNodes.push_back(pinned);
  }
  // Pay for use: the fracture stage exists only if some body can break.
  bool breakable = false;
  for (const sim::Body& b : world.bodies) breakable = breakable || b.materials().anyBreakable();
  if (breakable) {
    auto fracture = std::make_unique<sim::FractureStage>(scene.fracture);
    parts.fracture = fracture.get();
    world.postStepStages.push_back(std::move(fracture));
  }
  addContacts(scene, breakable, world, parts);
  for (std::size_t b = 0; b < world.bodies.size(); ++b) try {
      sim::requireRepresentableGeometry(world.bodies[b]);  // World::initialize checks it too, without the file
    } catch (const Error& e) {
      throw inputError(scene.bodies[b].where + ": " + e.what());
    }
  if (!scene.integrator) built.integratorChoice = sim::chooseIntegrator(world);  // method: auto
  world.initialize();
  requireContactFreeStart(scene, world, parts.obstacles);
  requireFiniteRun(scene, world);
  return built;
}

}  // namespace fracture::app
