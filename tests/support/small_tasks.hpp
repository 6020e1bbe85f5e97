#pragma once
// Runs every test of a binary at small task grains (sim/task_grain.hpp): 256 elements and
// 512 nodes, as fine as or finer than each pass's grain before 2026-12-25. The default
// grains leave the small meshes of the tests in one task, where a thread-count test would
// compare a pass with itself; at these, those meshes still split into tasks. The grain
// changes no bit (tests/sim/task_grain_test.cpp). Included by test_sim and test_collide; the inline
// variable registers the environment once per binary however many include it, and a test
// in each binary names it (so it is used) and checks the grains took.
#include <gtest/gtest.h>

#include "sim/task_grain.hpp"

namespace fracture::test {

class SmallTasks : public ::testing::Environment {
public:
  void SetUp() override { sim::taskGrain() = sim::TaskGrain{256, 512}; }
};
inline const ::testing::Environment* const kSmallTasks = ::testing::AddGlobalTestEnvironment(new SmallTasks);

// Sets the grains for one scope and puts the ones before back.
struct GrainScope {
  sim::TaskGrain saved = sim::taskGrain();
  explicit GrainScope(sim::TaskGrain g) { sim::taskGrain() = g; }
  ~GrainScope() { sim::taskGrain() = saved; }
};

}  // namespace fracture::test
