#include "app/run/ply_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <fstream>
#include <sstream>

#include "sim/error.hpp"

namespace fracture::app {

namespace {

// The text one line at a time, with its number for messages.
class Lines {
public:
  Lines(const std::string& text, const std::string& path) : text_(text), path_(path) {}
  std::string_view next(const char* expected) {
    if (at_ >= text_.size()) fail(std::string("the file ends early; expected ") + expected);
    const std::size_t end = std::min(text_.find('\n', at_), text_.size());
    const std::string_view line(text_.data() + at_, end - at_);
    at_ = end + 1;
    ++number_;
    return line;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw inputError(path_ + ":" + std::to_string(number_) + ": " + what +
                     " (not a surface PLY written by fracture run)");
  }

private:
  const std::string& text_;
  const std::string& path_;
  std::size_t at_ = 0;
  int number_ = 0;
};

// The whole header as plyBytes writes it, or as it wrote it before the material index
// (`withMaterial` false); returns the vertex and face counts.
struct Header {
  std::size_t vertices = 0, faces = 0;
  bool withMaterial = true;
};
Header readHeader(Lines& in) {
  Header h;
  const char* comment = "comment fracture surface: body index, fracture flag and material index per face";
  const char* oldComment = "comment fracture surface: body index and fracture flag per face";
  const char* header[] = {"ply", "format ascii 1.0", comment,
                          "element vertex ", "property float x", "property float y", "property float z",
                          "element face ", "property list uchar int vertex_indices", "property int body",
                          "property uchar fracture", "property uchar material", "end_header"};
  for (const char* expected : header) {
    const std::string_view want(expected);
    if (want == "property uchar material" && !h.withMaterial) continue;
    const std::string_view line = in.next(expected);
    if (want.back() == ' ') {  // an element line: its count follows
      std::size_t& n = want[8] == 'v' ? h.vertices : h.faces;
      const char* end = line.data() + line.size();
      if (line.substr(0, want.size()) != want ||
          std::from_chars(line.data() + want.size(), end, n).ptr != end)
        in.fail(std::string("expected '") + expected + "COUNT'");
    } else if (expected == comment && line == oldComment) {
      h.withMaterial = false;
    } else if (line != want) {
      in.fail(std::string("expected '") + expected + "'");
    }
  }
  return h;
}

// The numbers of one line, separated by single spaces.
template <class T, std::size_t N>
void readNumbers(Lines& in, const char* what, std::array<T, N>& out) {
  const std::string_view line = in.next(what);
  const char* p = line.data();
  const char* end = p + line.size();
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0 && (p == end || *p++ != ' ')) in.fail(std::string("expected ") + what);
    const auto r = std::from_chars(p, end, out[i]);
    if (r.ec != std::errc()) in.fail(std::string("expected ") + what);
    p = r.ptr;
  }
  if (p != end) in.fail(std::string("expected ") + what + " and nothing after");
}

}  // namespace

std::vector<BodySurface> parsePly(const std::string& text, const std::string& path, std::size_t bodies) {
  Lines in(text, path);
  const Header header = readHeader(in);
  const std::size_t vertexCount = header.vertices, faceCount = header.faces;
  std::vector<Eigen::Vector3f> vertices(vertexCount);
  for (auto& v : vertices) {
    std::array<float, 3> x;
    readNumbers(in, "a vertex: x y z", x);
    v = Eigen::Vector3f(x[0], x[1], x[2]);
  }
  std::vector<BodySurface> out(bodies);
  // Body b's vertices are [base, end): the first index of its faces must be the end of
  // the bodies before it (faces come in body order).
  std::size_t base = 0, end = 0, body = 0;
  std::vector<std::pair<std::size_t, std::size_t>> range(bodies, {0, 0});
  for (std::size_t f = 0; f < faceCount; ++f) {
    std::array<long long, 7> n{};  // 3 a b c body fracture material
    if (header.withMaterial) {
      readNumbers(in, "a face: 3 a b c body fracture material", n);
    } else {
      std::array<long long, 6> old;
      readNumbers(in, "a face: 3 a b c body fracture", old);
      std::copy(old.begin(), old.end(), n.begin());
    }
    if (n[0] != 3 || n[4] < 0 || std::size_t(n[4]) >= bodies || n[5] < 0 || n[5] > 1 || n[6] < 0 || n[6] > 255)
      in.fail("expected a triangle of one of the run's " + std::to_string(bodies) +
              " bodies with a 0/1 fracture flag and a material index 0 to 255");
    if (std::size_t(n[4]) != body || f == 0) {
      if (f > 0 && std::size_t(n[4]) < body) in.fail("faces out of body order");
      body = std::size_t(n[4]);
      base = end;
    }
    BodySurface& s = out[body];
    std::array<uint32_t, 3> t;
    for (int k = 0; k < 3; ++k) {
      if (n[1 + k] < (long long)base || n[1 + k] >= (long long)vertexCount) in.fail("a vertex index outside its body");
      t[k] = uint32_t(n[1 + k] - (long long)base);
      end = std::max(end, std::size_t(n[1 + k]) + 1);
    }
    s.triangles.push_back(t);
    s.fracture.push_back(uint8_t(n[5]));
    s.material.push_back(uint8_t(n[6]));
    range[body] = {base, end};
  }
  if (end != vertexCount) in.fail(std::to_string(vertexCount - end) + " vertices no face uses");
  for (std::size_t b = 0; b < bodies; ++b)
    out[b].vertices.assign(vertices.begin() + std::ptrdiff_t(range[b].first),
                           vertices.begin() + std::ptrdiff_t(range[b].second));
  return out;
}

std::vector<BodySurface> readPly(const std::string& path, std::size_t bodies) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw inputError(path + ": missing or unreadable (a surface PLY written by fracture run)");
  std::stringstream text;
  text << file.rdbuf();
  return parsePly(text.str(), path, bodies);
}

}  // namespace fracture::app
