#pragma once
// Irregular tetrahedral test meshes built in code: a grid of cubes, each split into six
// tetrahedra around its main diagonal (conforming across cubes), interior nodes
// jittered, the whole rotated and shifted to an arbitrary placement.
#include <Eigen/Geometry>
#include <functional>
#include <random>
#include <stdexcept>

#include "sim/material.hpp"
#include "sim/tet_mesh.hpp"
#include "support/test_material.hpp"

namespace fracture::sim::testing {

struct GridSpec {
  int nx = 1, ny = 1, nz = 1;  // cubes per axis
  double h = 0.05;             // cube edge, m
  double jitter = 0.0;         // interior node jitter, fraction of h (uniform in +-jitter h)
  unsigned seed = 1;
  std::function<bool(int, int, int)> keepCube;  // default: every cube
  Mat3 rotation = Mat3::Identity();              // world_from_grid
  Vec3 offset = Vec3::Zero();
};

// Grid frame position of grid node (i, j, k) before jitter, m.
inline Vec3 gridPoint(const GridSpec& g, int i, int j, int k) { return g.h * Vec3(i, j, k); }

inline Mat3 arbitraryRotation() {
  return Eigen::AngleAxisd(1.1, Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
}

using fracture::test::testMaterial;  // tests/support/test_material.hpp

// Builds and initializes the mesh (material = world = rotation * grid + offset).
// gridPositions, if given, receives each node's (jittered) grid-frame position.
inline TetMesh buildGridMesh(const GridSpec& g, const Material& m, std::vector<Vec3>* gridPositions = nullptr) {
  const int sx = g.nx + 1, sy = g.ny + 1, sz = g.nz + 1;
  auto id = [&](int i, int j, int k) { return (k * sy + j) * sx + i; };
  std::vector<Vec3> p(sx * sy * sz);
  std::mt19937 rng(g.seed);
  std::uniform_real_distribution<double> u(-g.jitter * g.h, g.jitter * g.h);
  for (int k = 0; k < sz; ++k)
    for (int j = 0; j < sy; ++j)
      for (int i = 0; i < sx; ++i) {
        Vec3 q = gridPoint(g, i, j, k);
        const Vec3 d(u(rng), u(rng), u(rng));
        // Jitter only along axes where the node is not on the bounding box.
        if (i > 0 && i < g.nx) q.x() += d.x();
        if (j > 0 && j < g.ny) q.y() += d.y();
        if (k > 0 && k < g.nz) q.z() += d.z();
        p[id(i, j, k)] = q;
      }
  // Six tetrahedra around the diagonal (0,0,0)-(1,1,1), one per axis permutation.
  static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::vector<Tet> tets;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        if (g.keepCube && !g.keepCube(i, j, k)) continue;
        for (const auto& pm : perms) {
          int c[3] = {i, j, k};
          Tet t;
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[pm[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          if (signedVolume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) < 0) std::swap(t[1], t[2]);
          if (!(signedVolume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) > 0))
            throw std::runtime_error("jitter too large: inverted test element");
          tets.push_back(t);
        }
      }
  // Compact away nodes no kept cube uses.
  std::vector<int32_t> remap(p.size(), -1);
  TetMesh mesh;
  std::vector<Vec3> grid;
  for (Tet& t : tets)
    for (int32_t& v : t) {
      if (remap[v] < 0) {
        remap[v] = static_cast<int32_t>(grid.size());
        grid.push_back(p[v]);
      }
      v = remap[v];
    }
  for (const Vec3& q : grid) mesh.addNode(g.rotation * q + g.offset);
  mesh.elements = tets;
  mesh.initialize(m);
  if (gridPositions) *gridPositions = grid;
  return mesh;
}

}  // namespace fracture::sim::testing
