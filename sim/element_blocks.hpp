#pragma once
// The force pass's element data regrouped in blocks of kBlock elements, structure of
// arrays within each block ([corner][axis][lane]), so the per-element math runs on
// contiguous lanes and the compiler vectorizes it (docs/method.md sec. 2; the
// performance issue's blocked form). Rebuilt when TetMesh::version changes.
#include <cstdint>
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::sim {

inline constexpr int kBlock = 8;

struct ElementBlocks {
  std::uint64_t version = ~0ull;  // TetMesh::version this was built from
  std::size_t elements = 0, blocks = 0;
  std::vector<int32_t> node;      // [block][corner 4][lane]
  std::vector<double> grad;       // [block][corner 4][axis 3][lane]: beta rows
  std::vector<double> volume;     // [block][lane]; 0 in padding lanes
  std::vector<uint8_t> material;  // [block][lane]: TetMesh::elementMaterial; 0 in padding

  // Padding lanes point at node 0 with zero gradients and volume: zero force.
  void build(const TetMesh& mesh);
  bool current(const TetMesh& mesh) const { return version == mesh.version && elements == mesh.elementCount(); }
  // Brings the blocks up to date: only the elements in the mesh's change log since
  // `version` when the log reaches back that far (a local remesh), else build().
  void refresh(const TetMesh& mesh);
};

}  // namespace fracture::sim
