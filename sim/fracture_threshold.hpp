#pragma once
// Each node's failure threshold tau_n (N), against which the fracture test compares the
// largest eigenvalue v+ of the node's separation tensor (eq. 32). Derivation, assumptions
// and the mapping of Table 1's tau: docs/toughness.md.
//
// Why per node: v+ is a force. Under a uniform uniaxial stress s along a unit d (Cauchy,
// in the current configuration) every corner force of an interior node, or of a surface
// node on a face parallel to d, is f = -v s (grad phi . d) d, they sum to zero, and eq. 32
// gives v+ = s A_n(d) with
//   A_n(d) = 1/2 sum_e v_e |grad phi_{e,n} . d|,
// the node's cross-section along d (m^2; a third of the shadow of its star). It scales as
// h^2, so the paper's fixed tau is a strength tau / A_n that grows as the mesh is refined.
// Averaged over directions (the mean of |cos| is 1/2) it is
//   A_n = 1/4 sum_e V_e |beta_{e,n}| = 1/12 sum_e (area of e's face opposite n),
// taken with material (rest) positions: it changes only when remeshing changes the node's
// elements, not as the body deforms (the difference is of the order of the strain).
//   strength sigma_c:        tau_n = sigma_c A_n;
//   fracture energy G_c:     tau_n = sigma_n A_n with Griffith's sigma_n = sqrt(E G_c / (pi a_n))
//                            for a crack of half-length a_n = V_n / A_n (V_n = sum_e V_e / 4:
//                            for a ball-shaped star of radius r, a_n = r, the crack one split opens);
//   toughness tau (paper):   tau_n = tau;
// each times the material's toughness field at the node's rest position, if it has one
// (sim/toughness_field.hpp).
// A body of several materials (sim/material.hpp Materials): the equations hold per
// element, and a node whose elements are of different materials takes the smallest of
// the thresholds its elements' materials give it (a crack runs along the weaker side of
// an interface; docs/toughness.md).
#include <cstdint>
#include <vector>

#include "sim/material.hpp"
#include "sim/tet_mesh.hpp"

namespace fracture::sim {

// A_n above, m^2 (summed in incidence order: the same bits however it is called).
double nodeCrossSection(const TetMesh& mesh, int32_t node);
// V_n = sum of a quarter of each incident element's volume, m^3 (lumped mass / rho).
double nodeVolume(const TetMesh& mesh, int32_t node);
// tau_n, N, for a node of cross-section `area` and volume `volume`, before any toughness
// field; infinite for a material that cannot break, and for a node with no elements.
double nodeThreshold(const Material& m, double area, double volume);
// The same for a node of a mesh, with the toughness field; with several materials, the
// smallest over its elements' materials.
double nodeThreshold(const TetMesh& mesh, const Material& m, int32_t node);
double nodeThreshold(const TetMesh& mesh, const Materials& m, int32_t node);
// True when tau_n is the same at every node (the paper's toughness without a field, or
// unbreakable; with several materials, the same such toughness in all).
bool uniformThreshold(const Material& m);
bool uniformThreshold(const Materials& m);

// The numbers that map one way of giving the toughness to the others on a given mesh
// (docs/toughness.md): medians over the nodes that have elements.
struct ThresholdSummary {
  std::size_t nodes = 0;
  double medianArea = 0;         // A_n, m^2
  double medianCrackLength = 0;  // a_n = V_n / A_n, m
  double medianThreshold = 0, minThreshold = 0, maxThreshold = 0;  // tau_n, N
  // A strength and a fracture energy that give the median node the median tau_n:
  // sigma_c = tau / A and G_c = pi a sigma_c^2 / E with the medians A and a.
  double equivalentStrength = 0;        // Pa
  double equivalentFractureEnergy = 0;  // J/m^2
};
ThresholdSummary summarizeThresholds(const TetMesh& mesh, const Materials& m);

// tau_n of every node of one body, kept between steps: rebuilt when the mesh's version
// or the material changed since, and updated node by node after a local remesh (the
// nodes whose elements changed, NodeSplit::touchedNodes / PinchSeparation::touchedNodes).
class NodeThresholds {
public:
  // Makes tau() current for `mesh` and `m` (a full rebuild unless already current).
  void refresh(const TetMesh& mesh, const Materials& m);
  // Recomputes the listed nodes (and sizes for appended ones) after a local change, and
  // marks the result current for the mesh's present version.
  void update(const TetMesh& mesh, const Materials& m, const std::vector<int32_t>& nodes);
  // Threshold of node n, N.
  double operator[](std::size_t n) const { return uniform_ ? uniformValue_ : tau_[n]; }
  // #N thresholds, or null when every node has the same one (uniformValue()).
  const double* perNode() const { return uniform_ ? nullptr : tau_.data(); }
  double uniformValue() const { return uniformValue_; }

private:
  bool current(const TetMesh& mesh, const Materials& m) const;
  std::vector<double> tau_;
  std::uint64_t version_ = ~0ull;
  std::size_t nodes_ = 0;
  // What the thresholds were computed from, per material.
  struct Inputs {
    double toughness, strength, fractureEnergy, youngs;
    std::shared_ptr<const ToughnessField> field;
    bool operator==(const Inputs&) const = default;
  };
  static std::vector<Inputs> inputsOf(const Materials& m);
  std::vector<Inputs> inputs_;
  bool uniform_ = true;
  double uniformValue_ = 0;
};

}  // namespace fracture::sim
