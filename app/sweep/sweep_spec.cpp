#include "app/sweep/sweep_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "app/run/atomic_file.hpp"
#include "app/scene/scene.hpp"
#include "app/scene/yaml_reader.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace fs = std::filesystem;

namespace {

// One varied key: its dotted path, its values, and where the sweep file names it.
struct Parameter {
  std::string key;
  std::vector<YAML::Node> values;
  YAML::Node keyNode;
  std::string section;  // "list" or "grid"
};

std::string flowText(const YAML::Node& value) {
  YAML::Emitter e;
  e << YAML::Flow << value;
  return e.c_str();
}

std::vector<std::string> splitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t at = 0;
  while (true) {
    const std::size_t dot = key.find('.', at);
    parts.push_back(key.substr(at, dot - at));
    if (dot == std::string::npos) return parts;
    at = dot + 1;
  }
}

bool isIndex(const std::string& s) {
  return !s.empty() && s.size() < 9 && s.find_first_not_of("0123456789") == std::string::npos;
}

// Sets `p.key` to `value` in `scene`, or fails at the key's line saying which part of
// the path the base scene does not have.
void setKey(YAML::Node scene, const Parameter& p, const YAML::Node& value, const std::string& file) {
  const std::vector<std::string> parts = splitKey(p.key);
  const std::string where = p.section + "." + p.key;
  YAML::Node node;
  node.reset(scene);
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    if (part.empty()) failAt(file, p.keyNode, where + ": an empty part in the key path");
    if (node.IsSequence()) {
      if (!isIndex(part) || std::stoul(part) >= node.size())
        failAt(file, p.keyNode, where + ": '" + walked + "' is a list of " + std::to_string(node.size()) +
                                    " in the base scene: the next part must be an index from 0 to " +
                                    std::to_string(node.size() - 1) + ", got '" + part + "'");
      if (last) {
        node[std::stoul(part)] = YAML::Clone(value);
        return;
      }
      YAML::Node next = node[std::stoul(part)];
      node.reset(next);
    } else if (node.IsMap()) {
      const YAML::Node& constNode = node;
      if (last) {
        node[part] = YAML::Clone(value);
        return;
      }
      // A top-level section the base leaves out (limits, fracture, ...) is added; below
      // the top, every part but the last must be in the base scene.
      if (!constNode[part].IsDefined() && i == 0) node[part] = YAML::Node(YAML::NodeType::Map);
      if (!constNode[part].IsDefined())
        failAt(file, p.keyNode, where + ": the base scene has no key '" + (walked.empty() ? "" : walked + ".") +
                                    part + "' (below the top level, every part of a key path but the last must be "
                                           "in the base scene)");
      YAML::Node next = node[part];
      node.reset(next);
    } else {
      failAt(file, p.keyNode, where + ": '" + walked + "' is " + describe(node) +
                                  " in the base scene, not a mapping or a list, so it has no '" + part + "'");
    }
    walked += (walked.empty() ? "" : ".") + part;
  }
}

// Relative mesh paths in the base scene are relative to its folder; the variants live
// elsewhere, so they get the absolute path.
void anchorPaths(YAML::Node node, const fs::path& baseDir) {
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == "path" && it->second.IsScalar() &&
          fs::path(it->second.Scalar()).is_relative())
        it->second = (baseDir / it->second.Scalar()).lexically_normal().string();
      else
        anchorPaths(it->second, baseDir);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) anchorPaths(node[i], baseDir);
  }
}

YAML::Node readYamlFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw inputError(path + ": cannot open the " + what);
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return YAML::Load(text.str());
  } catch (const YAML::ParserException& e) {
    throw inputError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": YAML syntax error: " + e.msg);
  }
}

// The keys of `list:` or `grid:`, each with a non-empty list of values.
std::vector<Parameter> readParameters(MapReader& r, const std::string& section) {
  std::vector<Parameter> out;
  if (!r.has(section)) {
    r.allow(section);
    return out;
  }
  const YAML::Node map = r.get(section);
  if (!map.IsMap() || map.size() == 0)
    failAt(r.file(), map, section + " must be a mapping of scene key paths to lists of values, got " + describe(map));
  for (auto it = map.begin(); it != map.end(); ++it) {
    Parameter p{it->first.IsScalar() ? it->first.Scalar() : "", {}, it->first, section};
    if (p.key.empty()) failAt(r.file(), it->first, section + ": a key must be a dotted scene key path");
    if (p.key == "name" || p.key == "output")
      failAt(r.file(), it->first, section + "." + p.key + ": the sweep sets each variant's " + p.key +
                                      " (its folder under the sweep's output); vary other keys");
    if (!it->second.IsSequence() || it->second.size() == 0)
      failAt(r.file(), it->second, section + "." + p.key + " must be a non-empty list of values, got " +
                                       (it->second.IsSequence() ? std::string("an empty list") : describe(it->second)));
    const YAML::Node values = it->second;
    for (const YAML::Node& v : values) p.values.push_back(v);
    out.push_back(std::move(p));
  }
  return out;
}

// The value indices of every variant: the list's index, then each grid key's (the
// last grid key varies fastest). Fails past kMaxSweepVariants.
std::vector<std::vector<std::size_t>> combinations(const std::vector<Parameter>& list,
                                                   const std::vector<Parameter>& grid, MapReader& r) {
  std::size_t listCount = list.empty() ? 1 : list.front().values.size();
  for (const Parameter& p : list)
    if (p.values.size() != listCount)
      failAt(r.file(), p.keyNode, "list." + p.key + " has " + std::to_string(p.values.size()) + " values, list." +
                                      list.front().key + " " + std::to_string(listCount) +
                                      ": every key of list: needs as many (use grid: for combinations)");
  std::size_t total = listCount;
  for (const Parameter& p : grid) {
    total *= p.values.size();
    if (total > kMaxSweepVariants)
      failAt(r.file(), p.keyNode, "grid." + p.key + ": the sweep would have more than " +
                                      std::to_string(kMaxSweepVariants) +
                                      " variants (the bound: one Slurm job array of the default MaxArraySize)");
  }
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t n = 0; n < total; ++n) {
    std::vector<std::size_t> index(1 + grid.size());
    std::size_t rest = n;
    for (std::size_t g = grid.size(); g-- > 0;) {
      index[1 + g] = rest % grid[g].values.size();
      rest /= grid[g].values.size();
    }
    index[0] = rest;
    out.push_back(std::move(index));
  }
  return out;
}

bool plainName(const std::string& s) {
  return !s.empty() && s != "." && s != ".." && s.find_first_of(std::string("/\\\0", 3)) == std::string::npos;
}

// `names:` when given (one per variant, plain folder names, no two alike), else
// <sweep name>_<index> with the index zero-padded.
std::vector<std::string> variantNames(MapReader& r, const std::string& sweepName, std::size_t count) {
  std::vector<std::string> names;
  if (r.has("names")) {
    const YAML::Node node = r.get("names");
    const std::vector<YAML::Node> items = r.sequence("names");
    if (items.size() != count)
      failAt(r.file(), node, "names has " + std::to_string(items.size()) + " names for " + std::to_string(count) +
                                 " variants");
    std::set<std::string> seen;
    for (const YAML::Node& n : items) {
      const std::string name = n.IsScalar() ? n.Scalar() : "";
      if (!plainName(name)) failAt(r.file(), n, "names: each must be a plain folder name, got " + describe(n));
      if (!seen.insert(name).second) failAt(r.file(), n, "names: '" + name + "' is given twice");
      names.push_back(name);
    }
    return names;
  }
  r.allow("names");
  const std::size_t width = std::to_string(count - 1).size();
  for (std::size_t i = 0; i < count; ++i) {
    std::string digits = std::to_string(i);
    names.push_back(sweepName + "_" + std::string(width - digits.size(), '0') + digits);
  }
  return names;
}

// Variant `n`: the base scene with the values `index` picks (the list's index for
// the list keys, then one per grid key), its name and folder, checked as a scene.
SweepVariant expandVariant(const SweepSpec& s, const YAML::Node& baseScene, std::size_t listKeys,
                           const std::vector<Parameter>& all, const std::vector<std::size_t>& index,
                           const std::string& name, std::size_t n) {
  SweepVariant v;
  v.name = name;
  YAML::Node scene = YAML::Clone(baseScene);
  anchorPaths(scene, fs::absolute(s.base).parent_path());
  std::string header = "# Written by fracture sweep from " + fs::absolute(s.file).lexically_normal().string() +
                       " (variant " + std::to_string(n) + ", base " +
                       fs::absolute(s.base).lexically_normal().string() + "):\n";
  std::string values;
  for (std::size_t k = 0; k < all.size(); ++k) {
    const YAML::Node& value = all[k].values[k < listKeys ? index[0] : index[1 + k - listKeys]];
    setKey(scene, all[k], value, s.file);
    v.values.push_back({all[k].key, flowText(value)});
    header += "#   " + all[k].key + ": " + v.values.back().second + "\n";
    values += (values.empty() ? "" : ", ") + all[k].key + ": " + v.values.back().second;
  }
  scene["name"] = v.name;
  scene["output"] = s.runFolder(v);
  YAML::Emitter e;
  e << scene;
  v.sceneText = header + e.c_str() + "\n";
  try {
    parseScene(v.sceneText, s.scenePath(v));
  } catch (const Error& error) {
    failAt(s.file, all.front().keyNode,
           "variant " + v.name + " (" + values + ") is not a valid scene: " + error.what());
  }
  return v;
}

}  // namespace

std::string SweepSpec::scenePath(const SweepVariant& v) const {
  return (fs::path(output) / "variants" / (v.name + ".yaml")).string();
}

std::string SweepSpec::runFolder(const SweepVariant& v) const { return (fs::path(output) / v.name).string(); }

SweepSpec loadSweep(const std::string& path, const std::string& output) {
  SweepSpec s;
  s.file = path;
  const YAML::Node root = readYamlFile(path, "sweep file");
  if (!root.IsMap()) failAt(path, root, "a sweep file is a mapping (name, base, list, grid, names, output)");
  MapReader r(path, root, "");
  s.name = r.string("name", fs::path(path).stem().string());
  if (!plainName(s.name)) r.fail("name", "must be a plain folder name, got '" + s.name + "'");
  const std::string base = r.string("base");
  s.base = (fs::path(base).is_absolute() ? fs::path(base) : fs::path(path).parent_path() / base).string();
  if (!fs::is_regular_file(s.base)) r.fail("base", "names no scene file: " + s.base);
  s.output = fs::absolute(output.empty() ? r.string("output", (fs::path("out") / s.name).string()) : output)
                 .lexically_normal()
                 .string();
  if (!output.empty()) r.allow("output");
  const std::vector<Parameter> list = readParameters(r, "list"), grid = readParameters(r, "grid");
  if (list.empty() && grid.empty()) {
    r.allow("names");
    r.finish();  // a misspelt section is named first
    failAt(path, root, "a sweep needs list: or grid: (the scene keys to vary)");
  }
  std::vector<Parameter> all = list;
  all.insert(all.end(), grid.begin(), grid.end());
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (all[i].key == all[j].key)
        failAt(path, all[i].keyNode, all[i].section + "." + all[i].key + ": the key is varied twice");
  const auto combos = combinations(list, grid, r);
  const std::vector<std::string> names = variantNames(r, s.name, combos.size());
  r.finish();

  const YAML::Node baseScene = readYamlFile(s.base, "base scene");
  if (!baseScene.IsMap()) failAt(s.base, baseScene, "the base scene is not a mapping");
  for (const Parameter& p : all) s.keys.push_back(p.key);
  for (std::size_t n = 0; n < combos.size(); ++n)
    s.variants.push_back(expandVariant(s, baseScene, list.size(), all, combos[n], names[n], n));
  return s;
}

void writeVariantScenes(const SweepSpec& sweep) {
  ensureDirectory((fs::path(sweep.output) / "variants").string());
  for (const SweepVariant& v : sweep.variants) {
    const std::string path = sweep.scenePath(v);
    std::ifstream in(path, std::ios::binary);
    std::ostringstream old;
    if (in) old << in.rdbuf();
    if (!in || old.str() != v.sceneText) writeFileAtomically(path, v.sceneText);
  }
}

}  // namespace fracture::app
