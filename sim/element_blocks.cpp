#include "sim/element_blocks.hpp"

#include <algorithm>

namespace fracture::sim {

namespace {
void writeLane(ElementBlocks& eb, const TetMesh& mesh, std::size_t e) {
  const std::size_t b = e / kBlock, l = e % kBlock;
  eb.volume[b * kBlock + l] = mesh.volume[e];
  eb.material[b * kBlock + l] = static_cast<uint8_t>(mesh.elementMaterial(e));
  for (int c = 0; c < 4; ++c) {
    eb.node[(b * 4 + c) * kBlock + l] = mesh.elements[e][c];
    for (int a = 0; a < 3; ++a) eb.grad[((b * 4 + c) * 3 + a) * kBlock + l] = mesh.beta[e](c, a);
  }
}
}  // namespace

void ElementBlocks::build(const TetMesh& mesh) {
  elements = mesh.elementCount();
  blocks = (elements + kBlock - 1) / kBlock;
  node.assign(blocks * 4 * kBlock, 0);
  grad.assign(blocks * 12 * kBlock, 0.0);
  volume.assign(blocks * kBlock, 0.0);
  material.assign(blocks * kBlock, 0);
  for (std::size_t e = 0; e < elements; ++e) writeLane(*this, mesh, e);
  version = mesh.version;
}

void ElementBlocks::refresh(const TetMesh& mesh) {
  if (current(mesh)) return;
  const bool logCovers = version != ~0ull && mesh.changeLogCovers(version) && mesh.elementCount() >= elements;
  if (!logCovers) {
    build(mesh);
    return;
  }
  // Appended elements take padding lanes or new blocks (zeroed: padding stays inert);
  // every appended element is in the log, so it is written below.
  elements = mesh.elementCount();
  blocks = (elements + kBlock - 1) / kBlock;
  node.resize(blocks * 4 * kBlock, 0);
  grad.resize(blocks * 12 * kBlock, 0.0);
  volume.resize(blocks * kBlock, 0.0);
  material.resize(blocks * kBlock, 0);
  const auto& log = mesh.changeLog;
  auto it = std::upper_bound(log.begin(), log.end(), version,
                             [](std::uint64_t v, const std::pair<std::uint64_t, int32_t>& x) { return v < x.first; });
  for (; it != log.end(); ++it) writeLane(*this, mesh, static_cast<std::size_t>(it->second));
  version = mesh.version;
}

}  // namespace fracture::sim
