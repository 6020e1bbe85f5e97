// Every frame's surface (app/run/frame_surface.hpp) is closed 2-manifolds
// (sim/surface.hpp, whose constructed case is tests/sim/surface_test.cpp): on the
// tearing slab the extracted surface has every edge in exactly two faces, once in each
// direction, and the faces around every vertex form one closed fan, in every frame as it
// tears.
#include <gtest/gtest.h>

#include <map>

#include "app/run/frame_surface.hpp"
#include "app/run/world_builder.hpp"
#include "app/scene/scene.hpp"
#include "sim/surface.hpp"

using namespace fracture;

namespace {

struct EdgeCounts {
  int nonManifoldEdges = 0;  // undirected edges in more than two faces
  int unpairedEdges = 0;     // directed edges without their reverse exactly once
  int pinchedVertices = 0;   // vertices whose faces form more than one fan
};

// Edges of triangles over vertex ids.
EdgeCounts countEdges(const std::vector<std::array<uint32_t, 3>>& triangles) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed, undirected;
  std::map<uint32_t, std::map<uint32_t, uint32_t>> fan;  // vertex -> (next -> following) around it
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      ++directed[{a, b}];
      ++undirected[{std::min(a, b), std::max(a, b)}];
      fan[a][b] = c;
    }
  EdgeCounts out;
  for (const auto& [e, n] : undirected) out.nonManifoldEdges += n > 2;
  for (const auto& [e, n] : directed) {
    const auto reverse = directed.find({e.second, e.first});
    out.unpairedEdges += n != 1 || reverse == directed.end() || reverse->second != 1;
  }
  // Around a vertex, following next -> following from any face must visit all its faces.
  for (const auto& [v, ring] : fan) {
    std::size_t steps = 0;
    uint32_t at = ring.begin()->first;
    do {
      const auto it = ring.find(at);
      if (it == ring.end()) break;
      at = it->second;
      ++steps;
    } while (at != ring.begin()->first && steps <= ring.size());
    out.pinchedVertices += steps != ring.size() || at != ring.begin()->first;
  }
  return out;
}

// The frames 0..lastFrame of a scene's run; returns the edges of more than two faces and
// the pinched nodes the mesh's own boundary (by node) had over those frames.
int checkFrames(const std::string& scenePath, int lastFrame) {
  app::Scene scene = app::loadScene(scenePath);
  app::BuiltWorld built = app::buildWorld(scene);
  sim::World& world = built.world;
  int crackFaces = 0, touching = 0;
  for (int frame = 0; frame <= lastFrame; ++frame) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    if (frame > 0) world.advanceTo(frame / scene.frameRate);
    const sim::TetMesh& mesh = world.bodies[0].mesh;
    // The mesh's boundary by node, as it was written before vertices were duplicated.
    std::vector<std::array<uint32_t, 3>> byNode;
    for (const sim::BoundaryFace& f : sim::boundaryFaces(mesh)) {
      byNode.push_back({uint32_t(f.nodes[0]), uint32_t(f.nodes[1]), uint32_t(f.nodes[2])});
      crackFaces += f.fracture;
    }
    const EdgeCounts before = countEdges(byNode);
    touching += before.nonManifoldEdges + before.pinchedVertices;
    const std::vector<app::BodySurface> surfaces = app::extractSurfaces(world);
    EXPECT_EQ(surfaces.size(), 1u);
    EXPECT_EQ(surfaces[0].triangles.size(), byNode.size());
    const EdgeCounts c = countEdges(surfaces[0].triangles);
    EXPECT_EQ(c.nonManifoldEdges, 0);
    EXPECT_EQ(c.unpairedEdges, 0);
    EXPECT_EQ(c.pinchedVertices, 0);
  }
  EXPECT_GT(crackFaces, 0);  // it tore
  return touching;
}

}  // namespace

TEST(SurfaceManifold, EveryFrameOfTheTearIsClosedTwoManifolds) {
  checkFrames(FRACTURE_SOURCE_DIR "/scenes/regression/tear_small.yaml", 6);
}

// slab_pull's crack leaves wedges of solid touching along edges (measured: 3 edges of
// four faces and 9 pinched nodes in its mesh boundary from frame 2 on); its surface is
// closed 2-manifolds all the same.
TEST(SurfaceManifold, SlabPullCrackWhereWedgesTouchIsClosedTwoManifolds) {
  EXPECT_GT(checkFrames(FRACTURE_SOURCE_DIR "/scenes/slab_pull.yaml", 2), 0);
}
