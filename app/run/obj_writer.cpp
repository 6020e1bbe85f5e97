#include "app/run/obj_writer.hpp"

#include "app/run/text_number.hpp"

namespace fracture::app {

namespace {

std::string objName(std::string name) {
  for (char& c : name)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') c = '_';
  return name.empty() ? "body" : name;
}

}  // namespace

std::string objBytes(const std::vector<BodySurface>& surfaces, const std::vector<std::string>& names) {
  std::string out = "# fracture surface: per body, group <name>_outer (usemtl outer) and <name>_fracture (usemtl fracture)\n";
  out += "mtllib ";
  out += kObjMaterialFile;
  out += '\n';
  std::size_t base = 1;  // OBJ indices start at 1 and run over the whole file
  for (std::size_t b = 0; b < surfaces.size(); ++b) {
    const BodySurface& s = surfaces[b];
    const std::string name = objName(b < names.size() ? names[b] : "body" + std::to_string(b));
    out += "o " + name + "\n";
    for (const auto& v : s.vertices) {
      out += "v ";
      appendNumber(out, v.x(), ' ');
      appendNumber(out, v.y(), ' ');
      appendNumber(out, v.z(), '\n');
    }
    for (const uint8_t crack : {uint8_t(0), uint8_t(1)}) {
      out += crack ? "g " + name + "_fracture\nusemtl fracture\n" : "g " + name + "_outer\nusemtl outer\n";
      for (std::size_t f = 0; f < s.triangles.size(); ++f) {
        if (s.fracture[f] != crack) continue;
        out += "f ";
        for (int k = 0; k < 3; ++k) appendNumber(out, base + s.triangles[f][k], k == 2 ? '\n' : ' ');
      }
    }
    base += s.vertices.size();
  }
  return out;
}

std::string mtlBytes() {
  // The renderer's two looks, roughly: a light body and a darker crack surface.
  return "# fracture materials\nnewmtl outer\nKd 0.8 0.8 0.78\nKa 0 0 0\nKs 0 0 0\nd 1\nillum 1\n"
         "newmtl fracture\nKd 0.85 0.35 0.2\nKa 0 0 0\nKs 0 0 0\nd 1\nillum 1\n";
}

}  // namespace fracture::app
