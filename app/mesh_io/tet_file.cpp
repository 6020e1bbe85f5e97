#include "app/mesh_io/tet_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "app/mesh_io/gmsh_msh_file.hpp"
#include "app/scene/scalar_number.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace {

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw inputError(path + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

// Whitespace-separated tokens with the line each came from; '#' starts a comment
// when `comments` is set (TetGen). Tokens are views into `text`, which must outlive
// them: a file of one-character tokens costs 24 bytes a token, not a string each.
class Tokens {
public:
  Tokens(std::string_view text, const std::string& path, bool comments) : path_(path) {
    int lineNo = 1;
    bool inComment = false;
    std::size_t i = 0;
    while (i < text.size()) {
      const char c = text[i];
      if (c == '\n') {
        ++lineNo;
        inComment = false;
        ++i;
      } else if (inComment || isSpace(c)) {
        ++i;
      } else if (comments && c == '#') {
        inComment = true;
        ++i;
      } else {
        const std::size_t start = i;
        while (i < text.size() && !isSpace(text[i]) && !(comments && text[i] == '#')) ++i;
        tokens_.push_back({text.substr(start, i - start), lineNo});
      }
    }
    lastLine_ = lineNo;
  }
  bool done() const { return pos_ >= tokens_.size(); }
  std::size_t remaining() const { return tokens_.size() - pos_; }
  std::string_view peek() {
    if (done()) fail("unexpected end of file");
    return tokens_[pos_].text;
  }
  std::string word() {
    peek();
    return std::string(tokens_[pos_++].text);
  }
  double number(const char* what) {
    const std::string t = word();
    double v;
    if (!parseScalarNumber(t, v, false)) failBack(std::string("expected ") + what + " (a finite number), got '" + t + "'");
    return v;
  }
  // A coordinate times the scene's scale, which must stay finite (1e300 x 1e10 does not).
  double coordinate(const char* what, double scale) {
    const double v = number(what) * scale;
    if (!std::isfinite(v)) failBack(std::string(what) + " times the scale " + shortNumber(scale) + " is not finite");
    return v;
  }
  long long integer(const char* what, long long min, long long max) {
    const double v = number(what);
    // Range first: casting a double outside long long's range (1e300) is undefined.
    if (!(v >= static_cast<double>(min) && v <= static_cast<double>(max)) || v != std::floor(v))
      failBack(std::string("expected ") + what + " (a whole number from " + std::to_string(min) + " to " +
               std::to_string(max) + "), got '" + std::string(tokens_[pos_ - 1].text) + "'");
    return static_cast<long long>(v);
  }
  // A count of items that each take at least `tokensEach` tokens: bounded by the file.
  std::size_t count(const char* what, std::size_t tokensEach) {
    return static_cast<std::size_t>(integer(what, 0, static_cast<long long>(remaining() / tokensEach)));
  }
  void expect(const std::string& w) {
    const std::string t = word();
    if (t != w) failBack("expected '" + w + "', got '" + t + "'");
  }
  // Line-structured files (TetGen): the record begun on `line` must have ended on it,
  // and nothing else may follow it there.
  int nextLine() const { return done() ? lastLine_ + 1 : tokens_[pos_].line; }
  void endRecord(int line, const std::string& record) const {
    if (pos_ > 0 && tokens_[pos_ - 1].line != line)
      throw inputError(path_ + ":" + std::to_string(line) + ": " + record + " is not complete on its line (it goes on "
                       "to line " + std::to_string(tokens_[pos_ - 1].line) + "): give each record on one line");
    if (!done() && tokens_[pos_].line == line)
      throw inputError(path_ + ":" + std::to_string(line) + ": an extra value '" + std::string(tokens_[pos_].text) +
                       "' after " + record + ": expected the end of the line");
  }
  [[noreturn]] void fail(const std::string& m) const {
    const int line = done() ? lastLine_ : tokens_[pos_].line;
    throw inputError(path_ + ":" + std::to_string(line) + ": " + m);
  }
  [[noreturn]] void failBack(const std::string& m) const {
    throw inputError(path_ + ":" + std::to_string(tokens_[pos_ - 1].line) + ": " + m);
  }

private:
  struct Token {
    std::string_view text;
    int line;
  };
  std::string path_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int lastLine_ = 0;
};

// The $Nodes section's blocks (after "$Nodes", up to "$EndNodes").
void readMsh4Nodes(Tokens& in, double scale, RawTetMesh& m, std::map<long long, int32_t>& nodeIndex) {
  const std::size_t blocks = in.count("the number of node blocks", 4);
  in.count("the number of nodes", 4);
  in.number("the minimum node tag");
  in.number("the maximum node tag");
  for (std::size_t b = 0; b < blocks; ++b) {
    in.integer("the entity dimension", 0, 3);
    in.number("the entity tag");
    const bool parametric = in.integer("the parametric flag", 0, 1) == 1;
    const std::size_t n = in.count("the number of nodes in the block", 4);
    std::vector<long long> tags(n);
    for (auto& t : tags) {
      t = in.integer("a node tag", 1, 1ll << 53);
      if (nodeIndex.count(t)) in.failBack("node tag " + std::to_string(t) + " appears twice");
    }
    for (long long t : tags) {
      Vec3 x;
      for (int k = 0; k < 3; ++k) x[k] = in.coordinate("a node coordinate", scale);
      if (parametric) in.failBack("parametric node coordinates are not supported");
      nodeIndex[t] = static_cast<int32_t>(m.nodes.size());
      m.nodes.push_back(x);
    }
  }
}

// The $Elements section's blocks: tetrahedra (type 4) kept, other linear types skipped.
void readMsh4Elements(Tokens& in, std::map<long long, int32_t>& nodeIndex,
                      std::vector<std::array<long long, 4>>& tets) {
  const std::size_t blocks = in.count("the number of element blocks", 4);
  in.count("the number of elements", 2);
  in.number("the minimum element tag");
  in.number("the maximum element tag");
  for (std::size_t b = 0; b < blocks; ++b) {
    in.integer("the entity dimension", 0, 3);
    in.number("the entity tag");
    const long long type = in.integer("the element type", 1, 200);
    const std::size_t n = in.count("the number of elements in the block", 2);
    // Nodes per element for the types that can appear beside tetrahedra.
    static const std::map<long long, int> nodesPerType = {{15, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 4}, {5, 8}, {6, 6}, {7, 5}};
    const auto it = nodesPerType.find(type);
    if (it == nodesPerType.end()) in.failBack("element type " + std::to_string(type) + " is not supported (linear elements only)");
    for (std::size_t e = 0; e < n; ++e) {
      in.integer("an element tag", 0, 1ll << 53);
      std::array<long long, 4> t{};
      for (int k = 0; k < it->second; ++k) {
        const long long tag = in.integer("a node tag", 0, 1ll << 53);
        if (type == 4) {
          if (!nodeIndex.count(tag))
            in.failBack("element " + std::to_string(tets.size() + 1) + " refers to node tag " + std::to_string(tag) +
                        ", which the $Nodes section does not define");
          t[k] = nodeIndex[tag];
        }
      }
      if (type == 4) tets.push_back(t);
    }
  }
}

}  // namespace

RawTetMesh readGmshMsh4(const std::string& path, double scale) {
  return parseGmshMsh4(readWholeFile(path), path, scale);
}

RawTetMesh parseGmshMsh4(std::string_view text, const std::string& path, double scale) {
  Tokens in(text, path, false);
  RawTetMesh m;
  std::map<long long, int32_t> nodeIndex;  // gmsh node tag -> index
  std::vector<std::array<long long, 4>> tets;
  bool sawFormat = false, sawNodes = false;
  while (!in.done()) {
    const std::string section = in.word();
    if (section == "$MeshFormat") {
      const double version = in.number("the format version");
      if (version < 4 || version >= 5) in.failBack("only gmsh format 4 is read, got version " + shortNumber(version));
      if (in.integer("the file type", 0, 1) != 0) in.failBack("only ASCII .msh files are read (file type 0), got binary");
      in.integer("the data size", 4, 16);
      in.expect("$EndMeshFormat");
      sawFormat = true;
    } else if (section == "$Nodes") {
      if (!sawFormat) in.failBack("$Nodes before $MeshFormat");
      readMsh4Nodes(in, scale, m, nodeIndex);
      in.expect("$EndNodes");
      sawNodes = true;
    } else if (section == "$Elements") {
      if (!sawNodes) in.failBack("$Elements before $Nodes");
      readMsh4Elements(in, nodeIndex, tets);
      in.expect("$EndElements");
    } else if (!section.empty() && section[0] == '$') {
      // Skip a section we do not need ($Entities, $PhysicalNames, ...).
      const std::string end = "$End" + section.substr(1);
      while (in.word() != end) {
      }
    } else {
      in.failBack("expected a section such as $MeshFormat, got '" + section + "'");
    }
  }
  if (!sawNodes) throw inputError(path + ": no $Nodes section");
  for (const auto& t : tets)
    m.elements.push_back({int32_t(t[0]), int32_t(t[1]), int32_t(t[2]), int32_t(t[3])});
  if (m.elements.empty()) throw inputError(path + ": no tetrahedra (element type 4) in the file");
  return m;
}

RawTetMesh readTetGen(const std::string& path, double scale) {
  namespace fs = std::filesystem;
  fs::path nodePath = path, elePath = path;
  nodePath.replace_extension(".node");
  elePath.replace_extension(".ele");
  const std::string nodeText = readWholeFile(nodePath.string());
  const std::string eleText = readWholeFile(elePath.string());
  return parseTetGen(nodeText, nodePath.string(), eleText, elePath.string(), scale);
}

RawTetMesh parseTetGen(std::string_view nodeText, const std::string& nodePath, std::string_view eleText,
                       const std::string& elePath, double scale) {
  RawTetMesh m;
  Tokens nodes(nodeText, nodePath, true);
  int line = nodes.nextLine();
  const std::size_t count = nodes.count("the number of points", 4);
  if (nodes.integer("the dimension", 3, 3) != 3) nodes.failBack("the dimension must be 3");
  const long long attributes = nodes.integer("the number of attributes", 0, 1000);
  const long long markers = nodes.integer("the boundary-marker flag", 0, 1);
  nodes.endRecord(line, "the header (points, dimension, attributes, boundary-marker flag)");
  long long first = 0;
  for (std::size_t i = 0; i < count; ++i) {
    line = nodes.nextLine();
    const long long id = nodes.integer("a point index", 0, 1ll << 53);
    if (i == 0) first = id;
    if (id != first + static_cast<long long>(i))
      nodes.failBack("point indices must run consecutively from " + std::to_string(first) + "; expected " +
                     std::to_string(first + static_cast<long long>(i)));
    Vec3 x;
    for (int k = 0; k < 3; ++k) x[k] = nodes.coordinate("a point coordinate", scale);
    for (long long a = 0; a < attributes + markers; ++a) nodes.number("a point attribute or marker");
    nodes.endRecord(line, "point " + std::to_string(id) + " (index, x, y, z, " + std::to_string(attributes + markers) +
                              " attributes and markers)");
    m.nodes.push_back(x);
  }
  Tokens ele(eleText, elePath, true);
  line = ele.nextLine();
  const std::size_t tets = ele.count("the number of tetrahedra", 5);
  const long long perTet = ele.integer("the nodes per tetrahedron", 4, 10);
  if (perTet != 4 && perTet != 10) ele.failBack("nodes per tetrahedron must be 4 or 10");
  const long long eattr = ele.integer("the number of region attributes", 0, 1000);
  ele.endRecord(line, "the header (tetrahedra, nodes per tetrahedron, region attributes)");
  for (std::size_t e = 0; e < tets; ++e) {
    line = ele.nextLine();
    const long long id = ele.integer("a tetrahedron index", 0, 1ll << 53);
    sim::Tet t;
    for (long long k = 0; k < perTet; ++k) {
      const long long n = ele.integer("a point index", -(1ll << 53), 1ll << 53) - first;
      if (n < 0 || n >= static_cast<long long>(count))
        ele.failBack("tetrahedron " + std::to_string(id) + " refers to point " + std::to_string(n + first) +
                     ", outside the " + std::to_string(count) + " points of " + nodePath);
      if (k < 4) t[k] = static_cast<int32_t>(n);
    }
    for (long long a = 0; a < eattr; ++a) ele.number("a region attribute");
    ele.endRecord(line, "tetrahedron " + std::to_string(id) + " (index, " + std::to_string(perTet) + " point indices, " +
                            std::to_string(eattr) + " region attributes)");
    m.elements.push_back(t);
  }
  // TetGen orders tetrahedra with the fourth point on the negative side; validateTetMesh
  // flips a consistently negative mesh, so both conventions load.
  return m;
}

namespace {
// True unless the header names another version or binary: "$MeshFormat 4.1 0 8". A file
// that does not start so goes to the hand parser, which says what is wrong with it.
bool asciiMsh4(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string tag;
  double version = 0;
  int type = -1;
  in >> tag >> version >> type;
  return !in || tag != "$MeshFormat" || (version >= 4 && version < 5 && type == 0);
}
}  // namespace

RawTetMesh readTetFile(const std::string& path, double scale) {
  const std::string ext = std::filesystem::path(path).extension().string();
  // ASCII format 4 by hand (errors with line numbers, bounded allocation, fuzzed);
  // format 2 and binary files through gmsh's own reader.
  if (ext == ".msh") return asciiMsh4(path) ? readGmshMsh4(path, scale) : readMshThroughGmsh(path, scale);
  return readTetGen(path, scale);
}

}  // namespace fracture::app
