#pragma once
// The scene file, parsed once into plain validated structs (SI units throughout).
// Every struct keeps `where` ("file:line:column") for errors found after parsing.
// Free of yaml-cpp: the loaders (scene.cpp, *_loader.hpp) are the only readers of YAML.
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/scene/obstacle_spec.hpp"
#include "app/scene/output_spec.hpp"
#include "app/scene/probe.hpp"
#include "app/scene/render_spec.hpp"
#include "collide/ground_contact.hpp"
#include "sim/fracture.hpp"
#include "sim/fixed_region.hpp"
#include "sim/integrator.hpp"
#include "sim/mass_scaling.hpp"
#include "sim/time_step.hpp"
#include "sim/material.hpp"

namespace fracture::app {

using sim::Vec3;

struct Placement {
  Vec3 position = Vec3::Zero();                          // m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

struct Shape {
  enum class Type { Box, Sphere, Cylinder, Bowl, Union, Difference, Intersection, SurfaceFile, TetFile } type;
  Vec3 size = Vec3::Zero();   // Box: edge lengths, m (centred on the origin)
  double radius = 0;          // Sphere, Cylinder; Bowl: outer radius, m
  double height = 0;          // Cylinder: along z, centred, m
  double thickness = 0;       // Bowl: wall thickness, m
  std::string path;           // SurfaceFile (.stl, .obj) or TetFile (.msh, .node/.ele), resolved
  double scale = 1;           // files: factor applied to coordinates (e.g. 0.001 for mm)
  std::vector<Shape> children;  // CSG operands, the first one is the base
  Placement placement;        // relative to the parent (CSG) or to the body
  // A CSG operand's own material (a name under materials:), empty: the body's. Elements
  // whose centroid lies in the operand take it (app/scene/material_regions.hpp).
  std::string material;
  std::string where;
};

// A part of a body made of another material: elements whose centroid lies in `shape`
// (a box, sphere, cylinder or closed triangle surface file, placed in the body's frame
// like the body's shape) take `material`; the first region that contains a centroid
// decides. A surface file is read and checked closed when the world is built
// (app/mesh_io/region_surfaces.hpp): the scene types do not read meshes.
struct MaterialRegion {
  Shape shape;
  std::string material;
  std::string where;
  std::string key;  // "bodies[i].regions[k]", for errors found after parsing
};

struct BodySpec {
  std::string name;
  Shape shape;
  double meshSize = 0;        // target element size, m
  // `mesher: structured` (box shapes only): cubes of mesh_size split into six tets each
  // (app/mesh_io/structured_box.hpp), so region faces on the cube grid are element faces.
  bool structured = false;
  std::string material;
  std::vector<MaterialRegion> regions;  // `regions:`, in the order given
  Placement placement;        // world from body
  Vec3 velocity = Vec3::Zero();         // m/s, of the body's origin
  Vec3 angularVelocity = Vec3::Zero();  // rad/s, about the body's origin
  std::vector<sim::FixedRegion> fixed;  // world frame
  std::string where;
};

// Obstacles a scene may list unless its limits say otherwise: each is tested against
// every body every step and each plane adds its stiffness to the step bound, so the
// cost grows as n^1.5. One frame of a 0.1 m box took 1.0 s with 1 plane, 6.5 s with
// 100 and 134 s with 1000 (848, 4866 and 15244 steps).
inline constexpr std::size_t kDefaultMaxObstacles = 100;

struct Scene {
  std::string file;        // path of the scene file
  std::string name;        // defaults to the file's stem
  double duration = 1;     // s
  double frameRate = 30;   // frames per simulated second
  std::string output;      // output folder; default out/<name>
  OutputSpec outputs;      // files per frame (`outputs:`); default PNG and PLY
  Vec3 gravity = Vec3(0, 0, -9.81);
  // integrator.method; empty: auto, chosen when the world is built (sim/integrator_choice.hpp)
  std::optional<sim::Integrator> integrator;
  double timeStep = 0;     // s; 0 = automatic
  double safety = 0;       // 0 = default safety factor
  // integrator.contact_bound: where contact enters the automatic step (sim/world.hpp);
  // in_reach by default since 2026-12-25 (docs/integrators.md, "Contact rows in reach")
  sim::ContactBound contactBound = sim::ContactBound::InReach;
  sim::MassScalingSettings massScaling;  // integrator.mass_scaling
  std::map<std::string, sim::Material> materials;
  std::vector<BodySpec> bodies;
  std::vector<ObstacleSpec> obstacles;  // app/scene/obstacle_spec.hpp
  ContactSpec contact;                  // body-body contact settings
  std::size_t maxElements = 0, maxNodes = 0;  // limits: budget on mesh growth; 0 = none
  std::size_t maxObstacles = kDefaultMaxObstacles;  // limits.max_obstacles
  sim::FractureSettings fracture;  // remeshing thresholds (used when a body can break)
  RenderSpec render;
  std::optional<ProbeSpec> measure;  // benchmark scenes: what to measure (app/probe_loader)

  int frameCount() const;  // frames after frame 0
};

// More steps than any run could finish (a billion: days at the measured rates). A
// time step that gives more (time_step: 1e-300, or a mesh at scale 1e-100 whose
// stable step is 1e-103 s) is an input error, not a run that never ends.
inline constexpr double kMaxSteps = 1e9;

// Parses and validates a scene file; throws Error(Input) with file:line:column.
Scene loadScene(const std::string& path);
// The same from the file's text; `path` names it in messages and anchors relative
// mesh paths (tests/fuzz/fuzz_scene.cpp parses from memory through this).
Scene parseScene(const std::string& text, const std::string& path);

}  // namespace fracture::app
