#pragma once
// Linear tetrahedral mesh of one body as structure of arrays (docs/method.md sec. 1).
#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "sim/material.hpp"

namespace fracture::sim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Tet = std::array<int32_t, 4>;
// beta(:, 0:3) of eq. 16: row i is the gradient of node i's shape function in
// material space (1/m), so F = P * beta for P = [p0 p1 p2 p3] (3x4).
using ShapeGradients = Eigen::Matrix<double, 4, 3>;

// Local face f is the one opposite local node f; these orders make every face's
// normal point out of a positively oriented element.
inline constexpr std::array<std::array<int, 3>, 4> kTetFaces = {{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}};

struct TetMesh {
  // Per node (#N):
  std::vector<Vec3> material;   // material (rest) positions u, m
  std::vector<Vec3> world;      // world positions x, m
  std::vector<Vec3> velocity;   // m/s
  std::vector<double> mass;     // lumped mass, kg (eq. 25: rho vol / 4 from each element)
  std::vector<uint8_t> fixed;   // 1: pinned in place (not integrated)

  // Per element (#E):
  std::vector<Tet> elements;            // node indices, positive material volume
  std::vector<ShapeGradients> beta;     // cached, recomputed when material positions change
  std::vector<double> volume;           // material volume, m^3 (eq. 25)
  std::vector<double> omegaSqBound;     // upper bound on the element's modal w^2 (1/s^2)
  // Selective mass scaling (sim/mass_scaling.hpp): the element's mass is rho vol times
  // this factor (>= 1), split over its corners like eq. 25. Empty: every factor is 1,
  // the paper's masses. Children of a remeshed element inherit their parent's factor.
  std::vector<double> massScale;
  // The element's material, an index into its body's Materials (sim/material.hpp). Empty:
  // every element has material 0. Elements made by a split or a local remesh inherit
  // their parent's index; checkpoints and mesh reordering carry it.
  std::vector<uint8_t> materialIndex;
  // Bit f set: local face f lies on the body's original (meshed) surface. Boundary
  // faces without the bit are fracture surface.
  std::vector<uint8_t> originalFaces;

  // Node -> (element * 4 + corner) incidence, sorted by element: the fixed order in
  // which per-element contributions are gathered at a node, for any thread count.
  std::vector<int32_t> incidenceStart;  // #N + 1
  std::vector<int32_t> incidence;

  // Bumped by every change to elements or their cached data (updateElement,
  // buildIncidence), so caches derived from them know when to rebuild.
  std::uint64_t version = 0;
  // Elements rewritten between versions changeLogStart and changeLogEnd, each with the
  // version its change made, in ascending order: a cache built at a version in that range
  // updates just those (ElementBlocks::refresh) instead of rebuilding. Derived state, valid
  // only while changeLogEnd == version: anything that sets `version` from outside (a
  // copy, a loaded checkpoint) without the log makes caches rebuild. buildIncidence()
  // empties it, and so does its growing past the element count, which keeps it short.
  std::vector<std::pair<std::uint64_t, int32_t>> changeLog;
  std::uint64_t changeLogStart = 0, changeLogEnd = 0;
  // True when the log holds every element change from version `since` to now.
  bool changeLogCovers(std::uint64_t since) const {
    return changeLogEnd == version && changeLogStart <= since && since <= version;
  }

  std::size_t nodeCount() const { return material.size(); }
  double elementMassScale(std::size_t e) const { return massScale.empty() ? 1.0 : massScale[e]; }
  std::size_t elementMaterial(std::size_t e) const { return materialIndex.empty() ? 0 : materialIndex[e]; }
  // Mass added by scaling, sum over elements of (factor - 1) rho_e vol, kg.
  double addedMass(const Materials& m) const;
  std::size_t elementCount() const { return elements.size(); }

  // Adds a node at rest (world = material, zero velocity); returns its index.
  int32_t addNode(const Vec3& materialPosition);

  // Recomputes beta, volume and the frequency bound of element e (after its nodes
  // or material positions changed). Does not touch masses.
  void updateElement(std::size_t e, const Materials& m);
  // Records that element e was rewritten (its nodes, or what updateElement caches).
  void noteElementChanged(std::size_t e);
  // As updateElement, but with the cheap frequency bound (time_step.hpp), which skips
  // the 12x12 eigen-solve; settleOmegaSqBounds() must follow before the step is taken.
  void updateElementCheaply(std::size_t e, const Materials& m);
  // Replaces the largest stored frequency bounds by exact ones until the largest is
  // exact. Every stored bound is at least its exact value, so max(omegaSqBound), which
  // sets the time step, is then the same number as if every bound were exact.
  // Returns the number of exact bounds computed.
  int settleOmegaSqBounds(const Materials& m);
  // Everything cached, from scratch: beta, volumes, bounds, masses, incidence,
  // and originalFaces from the current boundary.
  void initialize(const Materials& m);
  void recomputeMasses(const Materials& m);
  // One node's lumped mass (eq. 25: rho_e vol / 4 from each of its elements, times the
  // element's mass scale), summed in
  // incidence (element) order like recomputeMasses(), for nodes a local change touched.
  double lumpedMass(int32_t node, const Materials& m) const;
  void buildIncidence();
  // The same result as buildIncidence() after the elements in `changed` (sorted,
  // unique: every element whose nodes differ from the last incidence build, including
  // appended ones) were rewritten and nodes appended, at O(#changed nodes' degrees) work
  // plus a copy of the unchanged runs: a local remesh no longer pays a full rebuild.
  // `oldNodes` lists the nodes those elements had before (appended elements had none).
  void updateIncidence(const std::vector<int32_t>& changed, const std::vector<int32_t>& oldNodes);
  // Marks every boundary face (a face no other element shares) as original surface.
  void markBoundaryAsOriginal();

  double totalVolume() const;
  double totalMass() const;
};

// Signed volume of the tetrahedron (a, b, c, d): det[b-a, c-a, d-a] / 6.
double signedVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
// Shape-function gradients of the element with material corners m (eq. 16).
ShapeGradients shapeGradients(const std::array<Vec3, 4>& m);
// Smallest distance from a vertex to the plane of its opposite face, m.
double minimumAltitude(const std::array<Vec3, 4>& m);
// Mean over the mesh's elements of minimumAltitude, material frame, m (0 without elements):
// the length the contact margins, the automatic penalty stiffness and the in-reach step's
// distance are measured in.
double meanMinimumAltitude(const TetMesh& mesh);

}  // namespace fracture::sim
