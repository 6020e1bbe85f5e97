// sim/task_grain.hpp: how much work a parallel pass gives one task. The grain decides only
// which thread computes what, never what is computed: every pass writes per element or
// per node and sums over fixed chunks of its own. So a whole run gives the same bits at
// any grain, on any number of threads.
//
// This binary runs every test at small grains (support/small_tasks.hpp), so that the
// thread-count tests' small meshes still split into many tasks; the tests below set the
// grains they compare themselves.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>

#include "sim/task_grain.hpp"
#include "sim/world.hpp"
#include "support/box_mesh.hpp"
#include "support/flying_apart_bar.hpp"
#include "support/one_body_world.hpp"
#include "support/small_tasks.hpp"
#include "support/test_material.hpp"
#include "support/uniform_stretch_separation.hpp"

namespace fracture::sim {
namespace {

using test::GrainScope;

bool sameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

// The environment took: the thread-count tests of this binary split their meshes.
TEST(TaskGrain, ThisBinaryRunsAtTheSmallGrains) {
  EXPECT_NE(test::kSmallTasks, nullptr);
  EXPECT_EQ(taskGrain().elements, 256u);
  EXPECT_EQ(taskGrain().nodes, 512u);
}

// The fracture stage's passes (the screen, the decomposition, the per-node eigenvalues)
// and the explicit force pass: a bar pulled apart through its first cracks.
TEST(TaskGrain, TheGrainChangesNoBitOfACrackingRun) {
  const testing::GridSpec g = test::irregularBar();  // 648 elements, 208 nodes
  const double tau = test::uniformStretchSeparation(g, test::barMaterial(1), 0.01);
  auto run = [&](TaskGrain grain) {
    GrainScope scope(grain);
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
    test::FlyingApartBar bar(g, test::barMaterial(tau), 15.0, FractureSettings{});
    while (bar.world.time < 0.001) bar.world.step();
    EXPECT_GT(bar.stage->total().nodesSplit, 5);  // so there is something to compare
    return bar.world.bodies[0].mesh;
  };
  // 8 elements and 16 nodes a task: the bar in up to 81 tasks a pass; the test binary's
  // grains; the default, under which the bar is one task.
  const TetMesh tiny = run({8, 16}), before = run({256, 512}), standard = run(TaskGrain{});
  for (const TetMesh* other : {&before, &standard}) {
    ASSERT_EQ(tiny.elements, other->elements);
    EXPECT_TRUE(sameBits(tiny.world, other->world));
    EXPECT_TRUE(sameBits(tiny.velocity, other->velocity));
    EXPECT_EQ(tiny.mass, other->mass);
  }
}

// The imex step's passes (the damping operator's prepare and apply, the preconditioner,
// the conjugate-gradient sums) on a viscous block under gravity, 2,160 elements.
TEST(TaskGrain, TheGrainChangesNoBitOfAnImexRun) {
  auto run = [](TaskGrain grain) {
    GrainScope scope(grain);
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
    Material mat = test::testMaterial(1e6, 0.3, 1000);
    mat.phi = 50;
    mat.psi = 100;  // stiff enough damping that the solve takes iterations
    TetMesh mesh = test::boxMesh(10, 6, 6, Vec3(0.2, 0.12, 0.12), mat);
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n)  // a shear and a spin to damp
      mesh.velocity[n] = Vec3(-3 * mesh.world[n].z(), 2 * mesh.world[n].x(), 0.5);
    World w = test::oneBodyWorld(std::move(mesh), mat, Vec3(0, 0, -9.81));
    w.integrator = Integrator::Imex;
    w.initialize();
    for (int i = 0; i < 200; ++i) w.step();
    EXPECT_GT(w.viscousIterations, 200);  // the solve ran, more than one iteration a step
    return w.bodies[0].mesh;
  };
  const TetMesh tiny = run({8, 16}), standard = run(TaskGrain{});
  EXPECT_TRUE(sameBits(tiny.world, standard.world));
  EXPECT_TRUE(sameBits(tiny.velocity, standard.velocity));
}

}  // namespace
}  // namespace fracture::sim
