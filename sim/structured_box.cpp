#include "sim/structured_box.hpp"

namespace fracture::sim {

TetMesh structuredBox(int nx, int ny, int nz, const Vec3& size) {
  TetMesh mesh;
  auto id = [&](int i, int j, int k) { return int32_t((k * (ny + 1) + j) * (nx + 1) + i); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) mesh.addNode(Vec3(size.x() * i / nx, size.y() * j / ny, size.z() * k / nz));
  // Corner c of a cube: bit 0 -> +x, bit 1 -> +y, bit 2 -> +z. The six paths from
  // corner 0 to corner 7 along the axes give the six tetrahedra.
  const int paths[6][2] = {{1, 3}, {1, 5}, {2, 3}, {2, 6}, {4, 5}, {4, 6}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        auto corner = [&](int c) { return id(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1)); };
        for (const auto& p : paths) {
          Tet t = {corner(0), corner(p[0]), corner(p[1]), corner(7)};
          const auto& x = mesh.material;
          if (signedVolume(x[t[0]], x[t[1]], x[t[2]], x[t[3]]) < 0) std::swap(t[1], t[2]);
          mesh.elements.push_back(t);
        }
      }
  return mesh;
}

}  // namespace fracture::sim
