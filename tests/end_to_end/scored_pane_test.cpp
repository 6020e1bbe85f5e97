// scenes/scored_pane.yaml (issue 17): a glass pane on two supports, scored across its
// width at x = 0.05 m (a weak plane of the toughness field, 1.2 cm wide, 0.3 of the
// strength), struck at its centre by a steel ball. The ball crushes the glass under it
// first, scored or not; away from that, the scored pane cracks along its score.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/run/world_builder.hpp"
#include "app/scene/scene.hpp"
#include "sim/toughness_field.hpp"

namespace {

using namespace fracture;

// Material positions of the first `count` split nodes farther than `crush` (m, in the
// pane's plane) from the point under the ball, within `until` seconds.
std::vector<sim::Vec3> firstSplitsAwayFromTheBall(app::Scene scene, std::size_t count, double crush, double until) {
  app::BuiltWorld built = app::buildWorld(scene);
  sim::World& world = built.world;
  EXPECT_NE(built.parts.fracture, nullptr);
  const sim::Vec3 impact = scene.obstacles.back().rigid.motion.initial.position;
  std::vector<sim::Vec3> out;
  while (world.time < until && out.size() < count) {
    world.step();
    for (const sim::FractureEvent& e : built.parts.fracture->takeFrame().events) {
      const sim::Vec3 u = world.bodies[e.body].mesh.material[e.node];
      if (out.size() < count && std::hypot(u.x() - impact.x(), u.y() - impact.y()) > crush) out.push_back(u);
    }
  }
  return out;
}

TEST(ScoredPane, BreaksAlongItsScore) {
  const app::Scene scene = app::loadScene(std::string(FRACTURE_SOURCE_DIR) + "/scenes/scored_pane.yaml");
  const sim::Material& glass = scene.materials.at("glass");
  ASSERT_NE(glass.toughnessField, nullptr);
  ASSERT_EQ(glass.toughnessField->settings().weakPlanes.size(), 1u);
  const sim::WeakPlane score = glass.toughnessField->settings().weakPlanes[0];
  ASSERT_EQ(scene.obstacles.back().rigid.name, "ball");
  // The crushed patch: within two ball radii of the point under it (measured: the splits
  // there reach 0.037 m from it, 1.8 radii).
  const double crush = 2 * scene.obstacles.back().rigid.shape.radius;
  // The first five splits away from it lie inside the band: the weakened nodes are those
  // within width / 2 of the plane at rest, so no tolerance beyond rounding. (Measured over
  // the first 4 ms: 136 of the 142 splits away from the ball are in the band; the fifth
  // comes at 2.46 ms.)
  const std::vector<sim::Vec3> scored = firstSplitsAwayFromTheBall(scene, 5, crush, 0.003);
  ASSERT_EQ(scored.size(), 5u) << "fewer than 5 splits away from the ball in 3 ms";
  for (const sim::Vec3& u : scored)
    EXPECT_LE(std::abs(u.x() - score.point.x()), score.width / 2 + 1e-9) << "split at " << u.transpose();
  // Unscored, the same blow does not crack the pane at the score's place by 2.5 ms
  // (measured over 4 ms: two splits away from the ball, both at x = -0.002, radial).
  app::Scene plain = scene;
  plain.materials.at("glass").toughnessField = nullptr;
  const std::vector<sim::Vec3> unscored = firstSplitsAwayFromTheBall(plain, 5, crush, 0.0025);
  for (const sim::Vec3& u : unscored)
    EXPECT_GT(std::abs(u.x() - score.point.x()), score.width / 2) << "unscored split at " << u.transpose();
  std::printf("splits away from the ball: scored %zu by 3 ms, all in the band; unscored %zu by 2.5 ms\n", scored.size(),
              unscored.size());
}

}  // namespace
