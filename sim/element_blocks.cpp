#include "sim/element_blocks.hpp"

namespace fracture::sim {

void ElementBlocks::build(const TetMesh& mesh) {
  elements = mesh.elementCount();
  blocks = (elements + kBlock - 1) / kBlock;
  node.assign(blocks * 4 * kBlock, 0);
  grad.assign(blocks * 12 * kBlock, 0.0);
  volume.assign(blocks * kBlock, 0.0);
  for (std::size_t e = 0; e < elements; ++e) {
    const std::size_t b = e / kBlock, l = e % kBlock;
    volume[b * kBlock + l] = mesh.volume[e];
    for (int c = 0; c < 4; ++c) {
      node[(b * 4 + c) * kBlock + l] = mesh.elements[e][c];
      for (int a = 0; a < 3; ++a) grad[((b * 4 + c) * 3 + a) * kBlock + l] = mesh.beta[e](c, a);
    }
  }
  version = mesh.version;
}

}  // namespace fracture::sim
