#include "app/mesh_io/surface_file.hpp"

#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "app/scene/scalar_number.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace {

struct Welder {
  TriangleSurface& s;
  std::map<std::array<double, 3>, int32_t> index;
  int32_t add(const sim::Vec3& v) {
    auto [it, inserted] = index.emplace(std::array<double, 3>{v.x(), v.y(), v.z()}, int32_t(s.vertices.size()));
    if (inserted) s.vertices.push_back(v);
    return it->second;
  }
};

void addTriangle(TriangleSurface& s, const std::array<int32_t, 3>& t) {
  if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) s.triangles.push_back(t);
}

TriangleSurface readStl(const std::string& path, double scale) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw inputError(path + ": cannot open the file");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TriangleSurface s;
  Welder w{s, {}};
  // Binary STL: 80-byte header, uint32 count, 50 bytes per triangle; its size says so.
  if (data.size() >= 84) {
    uint32_t count;
    std::memcpy(&count, data.data() + 80, 4);
    if (data.size() == 84 + 50ull * count) {
      for (uint32_t i = 0; i < count; ++i) {
        const char* p = data.data() + 84 + 50ull * i + 12;
        std::array<int32_t, 3> t;
        for (int k = 0; k < 3; ++k) {
          float f[3];
          std::memcpy(f, p + 12 * k, 12);
          const sim::Vec3 v(f[0] * scale, f[1] * scale, f[2] * scale);
          if (!v.allFinite()) throw inputError(path + ": triangle " + std::to_string(i + 1) + " has a non-finite vertex");
          t[k] = w.add(v);
        }
        addTriangle(s, t);
      }
      return s;
    }
  }
  std::istringstream text(data);
  std::string line;
  int lineNo = 0, corner = 0;
  std::array<int32_t, 3> t{};
  while (std::getline(text, line)) {
    ++lineNo;
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word != "vertex") continue;
    std::string xs, ys, zs;
    double c[3];
    ls >> xs >> ys >> zs;
    if (!parseScalarNumber(xs, c[0], false) || !parseScalarNumber(ys, c[1], false) || !parseScalarNumber(zs, c[2], false))
      throw inputError(path + ":" + std::to_string(lineNo) + ": expected 'vertex x y z' with three finite numbers");
    t[corner++] = w.add(sim::Vec3(c[0], c[1], c[2]) * scale);
    if (corner == 3) {
      addTriangle(s, t);
      corner = 0;
    }
  }
  if (s.triangles.empty()) throw inputError(path + ": no triangles found (not an STL file?)");
  return s;
}

TriangleSurface readObj(const std::string& path, double scale) {
  std::ifstream in(path);
  if (!in) throw inputError(path + ": cannot open the file");
  TriangleSurface s;
  std::vector<int32_t> vertexIndex;  // OBJ index -> welded index
  Welder w{s, {}};
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    const std::string where = path + ":" + std::to_string(lineNo);
    if (word == "v") {
      std::string xs, ys, zs;
      double c[3];
      ls >> xs >> ys >> zs;
      if (!parseScalarNumber(xs, c[0], false) || !parseScalarNumber(ys, c[1], false) ||
          !parseScalarNumber(zs, c[2], false))
        throw inputError(where + ": expected 'v x y z' with three finite numbers");
      vertexIndex.push_back(w.add(sim::Vec3(c[0], c[1], c[2]) * scale));
    } else if (word == "f") {
      std::vector<int32_t> poly;
      std::string item;
      while (ls >> item) {
        const std::string head = item.substr(0, item.find('/'));
        double v;
        if (!parseScalarNumber(head, v, false) || v != static_cast<long>(v))
          throw inputError(where + ": face index '" + item + "' is not a whole number");
        long i = static_cast<long>(v);
        if (i < 0) i += static_cast<long>(vertexIndex.size()) + 1;
        if (i < 1 || i > static_cast<long>(vertexIndex.size()))
          throw inputError(where + ": face refers to vertex " + head + ", but only " +
                           std::to_string(vertexIndex.size()) + " are defined");
        poly.push_back(vertexIndex[i - 1]);
      }
      if (poly.size() < 3) throw inputError(where + ": a face needs at least three vertices");
      for (std::size_t k = 1; k + 1 < poly.size(); ++k) addTriangle(s, {poly[0], poly[k], poly[k + 1]});
    }
  }
  if (s.triangles.empty()) throw inputError(path + ": no faces found");
  return s;
}

}  // namespace

TriangleSurface readSurfaceFile(const std::string& path, double scale) {
  const std::string ext = path.substr(path.find_last_of('.') + 1);
  if (ext == "obj" || ext == "OBJ") return readObj(path, scale);
  return readStl(path, scale);
}

double signedVolume(const TriangleSurface& s) {
  double v = 0;
  for (const auto& t : s.triangles) v += s.vertices[t[0]].dot(s.vertices[t[1]].cross(s.vertices[t[2]]));
  return v / 6;
}

void requireOutwardSurface(const TriangleSurface& s, const std::string& path) {
  const double v = signedVolume(s);
  if (v > 0) return;
  std::ostringstream m;
  m << path << ": the surface is inside out: its signed volume is " << v
    << " m^3 (its triangles wind clockwise seen from outside, so their normals point in); reverse the order of "
       "the vertices of every face";
  throw inputError(m.str());
}

void requireClosedSurface(const TriangleSurface& s, const std::string& path) {
  std::map<std::pair<int32_t, int32_t>, int> directed;
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    const int opposite = back == directed.end() ? 0 : back->second;
    if (count != 1 || opposite != 1) {
      const sim::Vec3 &a = s.vertices[edge.first], &b = s.vertices[edge.second];
      std::ostringstream m;
      m << path << ": the surface is not closed and consistently oriented: the edge from (" << a.transpose()
        << ") to (" << b.transpose() << ") has " << count << " triangle(s) one way and " << opposite
        << " the other (each edge needs exactly one of each)";
      throw inputError(m.str());
    }
  }
}

}  // namespace fracture::app
