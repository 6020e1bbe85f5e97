#include "app/run/ply_writer.hpp"

#include "app/run/atomic_file.hpp"
#include "app/run/text_number.hpp"

namespace fracture::app {

std::string plyBytes(const std::vector<BodySurface>& surfaces) {
  std::size_t nv = 0, nf = 0;
  for (const auto& s : surfaces) {
    nv += s.vertices.size();
    nf += s.triangles.size();
  }
  std::string out =
      "ply\nformat ascii 1.0\ncomment fracture surface: body index, fracture flag and material index per face\n"
      "element vertex " + std::to_string(nv) +
      "\nproperty float x\nproperty float y\nproperty float z\n"
      "element face " + std::to_string(nf) +
      "\nproperty list uchar int vertex_indices\nproperty int body\nproperty uchar fracture\nproperty uchar material\nend_header\n";
  out.reserve(out.size() + nv * 36 + nf * 26);
  for (const auto& s : surfaces)
    for (const auto& v : s.vertices) {
      appendNumber(out, v.x(), ' ');
      appendNumber(out, v.y(), ' ');
      appendNumber(out, v.z(), '\n');
    }
  int32_t base = 0;
  for (std::size_t b = 0; b < surfaces.size(); ++b) {
    const auto& s = surfaces[b];
    for (std::size_t f = 0; f < s.triangles.size(); ++f) {
      out += "3 ";
      for (uint32_t i : s.triangles[f]) appendNumber(out, int32_t(base + int32_t(i)), ' ');
      appendNumber(out, int32_t(b), ' ');
      appendNumber(out, int(s.fracture[f]), ' ');
      appendNumber(out, s.material.empty() ? 0 : int(s.material[f]), '\n');
    }
    base += static_cast<int32_t>(s.vertices.size());
  }
  return out;
}

void writePly(const std::string& path, const std::vector<BodySurface>& surfaces) {
  writeFileAtomically(path, plyBytes(surfaces));
}

}  // namespace fracture::app
