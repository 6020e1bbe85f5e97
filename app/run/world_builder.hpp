#pragma once
// Scene -> sim::World: meshes every body, places it, sets its initial velocity field,
// pins its fixed nodes and wires the obstacles in as external forces. It hands back,
// typed, what it built (WorldParts), so no caller finds a part again by cast or name.
#include <optional>
#include <vector>

#include "app/scene/scene.hpp"
#include "collide/ground_contact.hpp"
#include "collide/obstacle_contact.hpp"
#include "collide/rigid_contact.hpp"
#include "collide/tet_contact.hpp"
#include "sim/fracture.hpp"
#include "sim/integrator_choice.hpp"
#include "sim/world.hpp"

namespace fracture::app {

// How the bodies are meshed, decided before the world exists.
struct BuildOptions {
  // Box bodies get the structured mesh of app/mesh_io/structured_box.hpp instead of
  // gmsh's, so mesh refinement is uniform (`fracture study --structured`).
  bool structuredBoxes = false;
};

// The parts of the world, by type. The world owns them (by unique_ptr), so these stay
// valid while it lives, also after it is moved.
struct WorldParts {
  std::vector<std::size_t> fixedNodes;             // per body, nodes pinned
  sim::FractureStage* fracture = nullptr;          // null: no body can break
  std::vector<collide::GroundContact*> grounds;    // the scene's planes, in order
  std::vector<collide::RigidContact*> obstacles;   // its rigid obstacles, in order
  collide::ObstacleContact* obstacleContact = nullptr;  // null: no dynamic obstacle can touch anything
  collide::TetContact* tetContact = nullptr;       // null: no two bodies or fragments can meet
};

struct BuiltWorld {
  sim::World world;
  WorldParts parts;
  // integrator.method: auto: what was chosen and why (empty when the scene names one).
  std::optional<sim::IntegratorChoice> integratorChoice;
};

// A rigid obstacle's contact settings: the scene's gravity, and a mesh obstacle's
// closed surface read from its file (Error(Input) naming the file if it is not closed).
collide::RigidObstacleSettings rigidObstacleSettings(const ObstacleSpec& obstacle, const sim::Vec3& gravity);

BuiltWorld buildWorld(const Scene& scene, const BuildOptions& options = {});

}  // namespace fracture::app
