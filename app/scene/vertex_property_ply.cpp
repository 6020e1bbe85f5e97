#include "app/scene/vertex_property_ply.hpp"

#include <fstream>
#include <sstream>

#include "app/scene/scalar_number.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace {

struct Property {
  std::string name;
  bool list = false;
};

struct Element {
  std::string name;
  long long count = 0;
  std::vector<Property> properties;
  int line = 0;  // of its header line
};

class Lines {
public:
  Lines(const std::string& text, const std::string& path) : in_(text), path_(path) {}
  // The next line's words; false at the end of the file.
  bool next(std::vector<std::string>& words) {
    std::string line;
    if (!std::getline(in_, line)) return false;
    ++line_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    words.clear();
    for (std::string w; ls >> w;) words.push_back(w);
    return true;
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw inputError(path_ + ":" + std::to_string(line_) + ": " + message);
  }
  int line() const { return line_; }

private:
  std::istringstream in_;
  const std::string& path_;
  int line_ = 0;
};

std::vector<Element> readHeader(Lines& lines) {
  std::vector<std::string> w;
  if (!lines.next(w) || w.size() != 1 || w[0] != "ply") lines.fail("expected 'ply' (not a PLY file)");
  std::vector<Element> elements;
  bool format = false;
  while (true) {
    if (!lines.next(w)) lines.fail("the header has no 'end_header'");
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() < 2 || w[1] != "ascii")
        lines.fail("expected 'format ascii 1.0': binary PLY is not read (save the file as ASCII)");
      format = true;
    } else if (w[0] == "element") {
      long long count = -1;
      if (w.size() == 3) try {
          count = std::stoll(w[2]);
        } catch (const std::exception&) {
        }
      if (count < 0) lines.fail("expected 'element NAME COUNT' with a whole count");
      elements.push_back({w[1], count, {}, lines.line()});
    } else if (w[0] == "property") {
      if (elements.empty()) lines.fail("a property before any element");
      const bool list = w.size() == 5 && w[1] == "list";
      if (!list && w.size() != 3) lines.fail("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      elements.back().properties.push_back({w.back(), list});
    } else {
      lines.fail("unexpected '" + w[0] + "' in the header");
    }
  }
  if (!format) lines.fail("the header has no 'format ascii 1.0' line");
  return elements;
}

int propertyIndex(const Element& e, const std::string& name) {
  for (std::size_t i = 0; i < e.properties.size(); ++i)
    if (!e.properties[i].list && e.properties[i].name == name) return static_cast<int>(i);
  return -1;
}

// The numbers of one element's line, property by property (a list: its count, then items).
std::vector<std::vector<double>> readRecord(Lines& lines, const Element& e) {
  std::vector<std::string> w;
  if (!lines.next(w)) lines.fail("the file ends inside element '" + e.name + "'");
  std::vector<std::vector<double>> values;
  std::size_t k = 0;
  const auto number = [&]() {
    double v;
    if (k >= w.size()) lines.fail("too few numbers for element '" + e.name + "'");
    if (!parseScalarNumber(w[k], v, false)) lines.fail("expected a finite number, got '" + w[k] + "'");
    ++k;
    return v;
  };
  for (const Property& p : e.properties) {
    if (!p.list) {
      values.push_back({number()});
      continue;
    }
    const double n = number();
    if (!(n >= 0 && n == static_cast<long long>(n))) lines.fail("a list's count must be a whole number");
    std::vector<double> items;
    for (long long i = 0; i < static_cast<long long>(n); ++i) items.push_back(number());
    values.push_back(std::move(items));
  }
  if (k != w.size()) lines.fail("more numbers than element '" + e.name + "' has properties");
  return values;
}

void addFace(Lines& lines, PropertySurface& out, const std::vector<double>& corners) {
  if (corners.size() < 3) lines.fail("a face needs at least 3 vertices");
  std::vector<int32_t> v;
  for (const double c : corners) {
    if (!(c >= 0 && c < static_cast<double>(out.values.size()) && c == static_cast<int32_t>(c)))
      lines.fail("vertex index " + shortNumber(c) + " is not one of the " + std::to_string(out.values.size()) +
                 " vertices");
    v.push_back(static_cast<int32_t>(c));
  }
  const auto& x = out.surface.vertices;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    if (!((x[v[i]] - x[v[0]]).cross(x[v[i + 1]] - x[v[0]]).norm() > 0))
      lines.fail("the face is degenerate (no area): its nearest points are undefined");
    out.surface.triangles.push_back({v[0], v[i], v[i + 1]});
  }
}

}  // namespace

PropertySurface parseVertexPropertyPly(const std::string& text, const std::string& path, const std::string& property,
                                       double scale) {
  Lines lines(text, path);
  const std::vector<Element> elements = readHeader(lines);
  PropertySurface out;
  bool sawVertex = false, sawFace = false;
  for (const Element& e : elements) {
    if (e.name == "vertex") {
      sawVertex = true;
      const int ix = propertyIndex(e, "x"), iy = propertyIndex(e, "y"), iz = propertyIndex(e, "z");
      const int ip = propertyIndex(e, property);
      std::string names;
      for (const Property& p : e.properties) names += (names.empty() ? "" : ", ") + p.name;
      const std::string at = path + ":" + std::to_string(e.line) + ": ";
      if (ix < 0 || iy < 0 || iz < 0) throw inputError(at + "the vertex element has no x, y and z (it has " + names + ")");
      if (ip < 0) throw inputError(at + "the vertex element has no property '" + property + "' (it has " + names + ")");
      for (long long i = 0; i < e.count; ++i) {
        const auto r = readRecord(lines, e);
        out.surface.vertices.push_back(sim::Vec3(r[ix][0], r[iy][0], r[iz][0]) * scale);
        out.values.push_back(r[ip][0]);
        out.valueLine.push_back(lines.line());
      }
    } else if (e.name == "face") {
      sawFace = true;
      if (!sawVertex) throw inputError(path + ": the face element comes before the vertex element");
      int il = -1;
      for (std::size_t i = 0; i < e.properties.size(); ++i)
        if (e.properties[i].list && (e.properties[i].name == "vertex_indices" || e.properties[i].name == "vertex_index"))
          il = static_cast<int>(i);
      if (il < 0) throw inputError(path + ": the face element has no list property vertex_indices");
      for (long long i = 0; i < e.count; ++i) addFace(lines, out, readRecord(lines, e)[il]);
    } else {
      for (long long i = 0; i < e.count; ++i) readRecord(lines, e);
    }
  }
  if (!sawVertex || !sawFace || out.surface.triangles.empty())
    throw inputError(path + ": expected a vertex and a face element with at least one face");
  return out;
}

PropertySurface readVertexPropertyPly(const std::string& path, const std::string& property, double scale) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw inputError(path + ": cannot open the file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parseVertexPropertyPly(text, path, property, scale);
}

}  // namespace fracture::app
