#pragma once
// Fragments: connected components of a body's mesh, elements being connected when they
// share a node (a crack separates two pieces only once no node joins them).
#include <span>
#include <vector>

#include "sim/body.hpp"
#include "sim/tet_mesh.hpp"

namespace fracture::sim {

struct Fragment {
  std::size_t elements = 0;
  std::size_t nodes = 0;
  double volume = 0;  // material volume, m^3
  double mass = 0;    // kg (sum of its nodes' lumped masses)
};

// Components ordered by their smallest element index; componentOf (#E), if given,
// receives each element's fragment index.
std::vector<Fragment> fragments(const TetMesh& mesh, std::vector<int32_t>* componentOf = nullptr);

// Per-frame summary over all bodies, for the run log.
struct FragmentSummary {
  std::size_t count = 0;          // fragments over all bodies
  double largestVolume = 0;       // m^3
  double smallestVolume = 0;      // m^3 (0 when there are none)
  std::vector<std::size_t> perBody;
};
FragmentSummary summarizeFragments(std::span<const Body> bodies);

}  // namespace fracture::sim
