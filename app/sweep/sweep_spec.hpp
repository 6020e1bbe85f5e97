#pragma once
// A sweep file (`fracture sweep SWEEP.yaml`): a base scene and the scene keys to vary,
// expanded into one scene per variant.
//
//   name: bowls_sweep            # default: the file's stem; the sweep's folder out/<name>
//   base: bowl_1.yaml            # the scene every variant starts from (relative to this file)
//   output: out/bowls_sweep      # default out/<name>
//   list:                        # variant i takes the i-th value of every key (same lengths)
//     materials.clay.toughness: [52.9, 39.6, 33.1, 13.2]
//   grid:                        # every combination of these, for each list variant
//     bodies.0.mesh_size: [0.015, 0.01]
//   names: [bowl_1, bowl_2, bowl_3, bowl_4]   # optional, one per variant
//
// A key is a dotted path into the scene: mapping keys by name, sequence items by index
// (bodies.0.velocity). Every part but the last must exist in the base scene, except a
// top-level section it leaves out (limits, fracture, ...); the last may be new in a
// mapping (a default the base leaves out). Each variant is checked as a scene;
// anything wrong is an Error(Input) naming the sweep file, line and key.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace fracture::app {

// Variants a sweep may have: one Slurm job array of the default MaxArraySize (1001)
// holds them, and a contact sheet of that many rows is already unreadable.
inline constexpr std::size_t kMaxSweepVariants = 1000;

struct SweepVariant {
  std::string name;  // scene name and folder under the sweep's output
  std::vector<std::pair<std::string, std::string>> values;  // key path, value as YAML flow text
  std::string sceneText;  // the variant's scene file
};

struct SweepSpec {
  std::string file;    // the sweep file
  std::string name;
  std::string base;    // the base scene, resolved against the sweep file's folder
  std::string output;  // the sweep's folder (absolute, normalised)
  std::vector<std::string> keys;  // varied keys: the list's, then the grid's
  std::vector<SweepVariant> variants;

  std::string scenePath(const SweepVariant& v) const;   // output/variants/<name>.yaml
  std::string runFolder(const SweepVariant& v) const;   // output/<name>
};

// Reads, validates and expands a sweep file; `output` (non-empty) overrides its output.
SweepSpec loadSweep(const std::string& path, const std::string& output = "");

// Writes each variant's scene file (atomically; the same bytes for the same sweep, so a
// checkpoint taken from an earlier expansion still matches it). Throws Error(Output).
void writeVariantScenes(const SweepSpec& sweep);

}  // namespace fracture::app
