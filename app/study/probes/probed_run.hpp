#pragma once
// What every probe kind sees of one probe run (app/study/probe_run.cpp): the scene, the
// probed body and its material, the world being stepped, and the run's length, which
// a kind sets in ProbeKind::plan.
#include <cmath>
#include <cstddef>
#include <vector>

#include "app/scene/scene.hpp"
#include "sim/world.hpp"

namespace fracture::app {

// The probed body's extent along x at rest, and its nodes at the far (max x) end.
struct Extent {
  double minX = INFINITY, maxX = -INFINITY;
  std::vector<std::size_t> tip;  // nodes at max x
};

Extent extentOf(const sim::TetMesh& m);

struct ProbedRun {
  const Scene& scene;
  const ProbeSpec& probe;
  std::size_t b;  // the probed body
  sim::World& world;
  sim::TetMesh& mesh;  // the probed body's
  Extent ext;
  double length = 0;              // ext.maxX - ext.minX, m
  double e = 0, nu = 0, rho = 0;  // the probed body's Young's modulus, Poisson ratio, density
  double endTime = 0;             // s; the run stops at endTime or after endSteps (> 0)
  long long endSteps = 0;
  bool trial = false;  // a stability trial: exactly ProbeSettings::maxSteps steps
  sim::Vec3 groundNormal = sim::Vec3(0, 0, 1);  // the scene's first plane obstacle's
  sim::ExternalForce* ground = nullptr;          // the first ground, if any
  sim::Vec3 startCentre = sim::Vec3::Zero();     // all bodies' centre of mass at the start
};

// The probed body's shape, or Error(Input) naming the measure when it is not `type`.
const Shape& requireShape(const ProbedRun& r, Shape::Type type, const char* what);

// Mass-weighted centre of every body's nodes.
sim::Vec3 centreOfMass(const sim::World& world);

}  // namespace fracture::app
