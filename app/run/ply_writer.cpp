#include "app/run/ply_writer.hpp"

#include <cstring>

#include "app/run/atomic_file.hpp"

namespace fracture::app {

namespace {
template <class T>
void put(std::string& out, T value) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));  // x86-64 and aarch64 are little-endian
  out.append(b, sizeof(T));
}
}  // namespace

std::string plyBytes(const std::vector<BodySurface>& surfaces) {
  std::size_t nv = 0, nf = 0;
  for (const auto& s : surfaces) {
    nv += s.vertices.size();
    nf += s.triangles.size();
  }
  std::string out =
      "ply\nformat binary_little_endian 1.0\ncomment fracture surface: body index and fracture flag per face\n"
      "element vertex " + std::to_string(nv) +
      "\nproperty float x\nproperty float y\nproperty float z\n"
      "element face " + std::to_string(nf) +
      "\nproperty list uchar int vertex_indices\nproperty int body\nproperty uchar fracture\nend_header\n";
  out.reserve(out.size() + nv * 12 + nf * 18);
  for (const auto& s : surfaces)
    for (const auto& v : s.vertices) {
      put(out, v.x());
      put(out, v.y());
      put(out, v.z());
    }
  int32_t base = 0;
  for (std::size_t b = 0; b < surfaces.size(); ++b) {
    const auto& s = surfaces[b];
    for (std::size_t f = 0; f < s.triangles.size(); ++f) {
      put(out, uint8_t(3));
      for (uint32_t i : s.triangles[f]) put(out, int32_t(base + int32_t(i)));
      put(out, int32_t(b));
      put(out, s.fracture[f]);
    }
    base += static_cast<int32_t>(s.vertices.size());
  }
  return out;
}

void writePly(const std::string& path, const std::vector<BodySurface>& surfaces) {
  writeFileAtomically(path, plyBytes(surfaces));
}

}  // namespace fracture::app
