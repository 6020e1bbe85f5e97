// scenes/scored_pane_bent.yaml (issue 17, the toughness field's polylines): the glass pane
// of scored_pane.yaml with a zigzag score of four segments (a weak polyline, 0.3 of the
// strength) instead of a straight weak plane. Away from the crushed patch under the ball,
// the pane splits along the zigzag: nearly every split node is one the polyline weakens.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/run/world_builder.hpp"
#include "app/scene/scene.hpp"
#include "sim/toughness_field.hpp"

namespace {

using namespace fracture;

TEST(ScoredPaneBent, BreaksAlongItsBentScore) {
  const app::Scene scene = app::loadScene(std::string(FRACTURE_SOURCE_DIR) + "/scenes/scored_pane_bent.yaml");
  const sim::Material& glass = scene.materials.at("glass");
  ASSERT_NE(glass.toughnessField, nullptr);
  ASSERT_EQ(glass.toughnessField->settings().weakPolylines.size(), 1u);
  const sim::WeakPolyline score = glass.toughnessField->settings().weakPolylines[0];
  ASSERT_GE(score.points.size(), 4u);  // bent: three segments or more
  ASSERT_EQ(scene.obstacles.back().rigid.name, "ball");
  const sim::Vec3 impact = scene.obstacles.back().rigid.motion.initial.position;
  // The crushed patch: within two ball radii of the point under it (scored_pane_test.cpp).
  const double crush = 2 * scene.obstacles.back().rigid.shape.radius;
  // A node is weakened when its rest position lies within width / 2 of the polyline: the
  // same test the field makes, so no tolerance beyond rounding.
  const auto inBand = [&](const sim::Vec3& u) {
    return sim::ToughnessField::polylineDistance(score, u) <= score.width / 2 + 1e-12;
  };
  app::BuiltWorld built = app::buildWorld(scene);
  sim::World& world = built.world;
  ASSERT_NE(built.parts.fracture, nullptr);
  std::size_t bandNodes = 0;
  const std::size_t nodes = world.bodies[0].mesh.nodeCount();
  for (std::size_t n = 0; n < nodes; ++n) bandNodes += inBand(world.bodies[0].mesh.material[n]);
  int in = 0, out = 0;
  double farthest = 0;  // of the splits outside the band, from the polyline, m
  // 3 ms: by 4 ms the run has split the pane into its two pieces (scene header).
  while (world.time < 0.003) {
    world.step();
    for (const sim::FractureEvent& e : built.parts.fracture->takeFrame().events) {
      const sim::Vec3 u = world.bodies[e.body].mesh.material[e.node];
      if (std::hypot(u.x() - impact.x(), u.y() - impact.y()) <= crush) continue;
      (inBand(u) ? in : out) += 1;
      if (!inBand(u)) farthest = std::max(farthest, sim::ToughnessField::polylineDistance(score, u));
    }
  }
  std::printf("splits away from the ball by 3 ms: %d in the band, %d outside (the farthest %.4f m from the score); the "
              "band holds %zu of %zu nodes\n",
              in, out, farthest, bandNodes, nodes);
  // Measured (2026-12-24, after the ball's remesh offsets, collide/rigid_contact.hpp):
  // 137 in the band and 8 outside (148 and 8 before them), the band holding 35 of the
  // 802 nodes (4.4%), so a crack placed without regard to the score would put about 95%
  // of its splits outside. Asserted with room for changes in contact and fracture that
  // move a few splits: at least 100 in the band, at most a tenth of those outside, and
  // those beside it, within one element (mesh_size 0.015) of the band's edge (measured:
  // 0.0230 m from the polyline, 0.014 past the edge at width / 2 = 0.009; 0.0169 before). Unscored, the same pane and
  // ball split nowhere away from the ball but at x = -0.002 by 2.5 ms
  // (scored_pane_test.cpp), far from this score (x >= 0.04).
  EXPECT_GE(in, 100);
  EXPECT_LE(out, in / 10);
  EXPECT_LE(farthest, score.width / 2 + scene.bodies[0].meshSize);
}

}  // namespace
