#pragma once
// The separation tensor of docs/method.md section 5 (paper sec. 4.1-4.2, eqs. 28-32).
//
// Per element, the paper's stress sigma = 2 (S + Sv) (doubled-strain convention, see
// internal_force.hpp) is split by its eigen-decomposition into a tensile part
//   sigma+ = sum_i max(0, v_i) m(n_i)        and a compressive part
//   sigma- = sum_i min(0, v_i) m(n_i),       with m(a) = a a^T / |a| (eq. 28).
// The tensile node forces f+_i come from eq. 27 with sigma+ in place of sigma,
//   f+_i = -(vol/2) F sigma+ beta_i,   and the compressive ones are f-_i = f_i - f+_i.
// Each node gathers {f+} and {f-} from its elements; their sums are F+ and F-, and
//   zeta = 1/2 ( -m(F+) + sum_{f+} m(f+) + m(F-) - sum_{f-} m(f-) )      (eq. 32)
// which ignores the unbalanced load and is frame invariant. zeta lives in the world
// frame (forces are world vectors), in newtons.
#include <array>
#include <vector>

#include "sim/blocked_force_split.hpp"
#include "sim/element_blocks.hpp"
#include "sim/internal_force.hpp"
#include "sim/material.hpp"
#include "sim/separation_bound.hpp"
#include "sim/tet_mesh.hpp"

namespace fracture::sim {

// m(a) = a a^T / |a| for a != 0, else 0 (eq. 28).
Mat3 outerOverNorm(const Vec3& a);

// The paper's stress sigma = 2 (S + Sv), N/m^2, of element e at the mesh's current
// world positions and velocities.
Mat3 paperStress(const TetMesh& mesh, const Materials& m, std::size_t e);

// sigma = sigma+ + sigma-: tensile and compressive parts of a symmetric stress.
struct StressSplit {
  Mat3 tensile;
  Mat3 compressive;
};
StressSplit splitStress(const Mat3& sigma);

// Tensile and compressive node forces of one element (columns: local corners), N.
struct ElementForceSplit {
  Eigen::Matrix<double, 3, 4> tensile;      // f+ (eq. 27 with sigma+)
  Eigen::Matrix<double, 3, 4> compressive;  // f- = f - f+
};
ElementForceSplit elementForceSplit(const TetMesh& mesh, const Materials& m, std::size_t e);

// What the element corners contribute to their nodes' separation tensors: f+ and f-
// (blocked_force_split.hpp), and m(f+) - m(f-) (a corner's share of eq. 32's sums),
// symmetric, so kept as its six entries xx yy zz xy xz yz (entry (i, j) and (j, i) are
// the same product a_i a_j / |a|, bit for bit, so nothing is lost), with |f+|; all from
// the split's lanes.
// Kept between steps so no step allocates.
struct SeparationScratch {
  std::vector<Vec3> tensile, compressive;          // #E*4: f+, f- of element e's corner c at e * 4 + c
  std::vector<CornerOuter> outer;                  // #E*4: m(f+) - m(f-), |f+|
  std::vector<CornerScreen> cornerBound;           // #E*4 (screened pass)
  std::vector<Vec3> boundForce;                    // #E*4: f_i for the screen, unless the force pass's serve
  std::vector<int32_t> elements, byMaterial;       // the elements to split, and grouped by material
  ElementBlocks blocks;                            // for callers without a force pass's blocks
};

// The separation tensor of every node (#N, N), computed in parallel per element and
// gathered per node in the mesh's incidence order: bit-identical for any thread count.
void separationTensors(const TetMesh& mesh, const Materials& m, SeparationScratch& scratch,
                       std::vector<Mat3>& zeta);

// The same, screened: a node's zeta is computed only when a cheap bound on its largest
// eigenvalue exceeds `threshold`, and only elements touching such nodes are decomposed.
// The bound (separation_bound.hpp nodeSeparationBound) is the smallest of three bounds on
// lambda_max(zeta_n): the sum over the node's corners of
//   b_i = (vol/4) |F|_2 (|sigma+ beta_i| + |sigma- beta_i|),
// and two from the node's total internal force F = sum f_i, sum |f+_i| + |F|/2 and
// 1/2 sum |f+_i| + |F|/sqrt 3 (so a compressed body in balance is cleared); each factor
// bounded without an eigen-solve, evaluated blocked and vectorized. The elements at the
// nodes it keeps are decomposed, their corners' outer products formed in the same lanes
// (blocked_force_split.hpp CornerOuter); a second screen with the decomposed forces,
// 1/2 (sum |f+| + |F-|), decides at which of those nodes zeta is summed.
// computed[n] = 1 where zeta[n] was computed (bit-identical to separationTensors());
// elsewhere zeta[n] = 0 and its largest eigenvalue is known to be <= threshold.
// `blocks` is the body's blocked element data (rebuilt here if stale; the force pass
// keeps the same one current). Returns the number of elements decomposed.
std::size_t screenedSeparationTensors(const TetMesh& mesh, const Materials& m, double threshold,
                                      SeparationScratch& scratch, ElementBlocks& blocks, std::vector<Mat3>& zeta,
                                      std::vector<uint8_t>& computed);
// The same with a threshold per node (#N, N; sim/fracture_threshold.hpp), or, when
// `perNodeThreshold` is null, `threshold` at every node.
std::size_t screenedSeparationTensors(const TetMesh& mesh, const Materials& m, const double* perNodeThreshold,
                                      double threshold, SeparationScratch& scratch, ElementBlocks& blocks,
                                      std::vector<Mat3>& zeta, std::vector<uint8_t>& computed);
// The same, with the blocks of the body's force pass (forces.blocks), and evaluating that
// pass ahead with the screen: forces.cornerForce and forces.jacobian are left as
// addInternalForces would compute them at this state, and forces.ahead says for which
// state, so the next step's force pass, when nothing moved in between, reuses them
// (internal_force.hpp ForcesAhead; the screen evaluates F and the stress anyway).
std::size_t screenedSeparationTensors(const TetMesh& mesh, const Materials& m, const double* perNodeThreshold,
                                      double threshold, SeparationScratch& scratch, ForceScratch& forces,
                                      std::vector<Mat3>& zeta, std::vector<uint8_t>& computed);
// The same with blocks of its own (scratch.blocks).
std::size_t screenedSeparationTensors(const TetMesh& mesh, const Materials& m, double threshold,
                                      SeparationScratch& scratch, std::vector<Mat3>& zeta,
                                      std::vector<uint8_t>& computed);

// The separation tensor of one node from its incident elements only (after a local
// remesh). Same arithmetic and order as separationTensors(), so the same bits.
Mat3 nodeSeparationTensor(const TetMesh& mesh, const Materials& m, int32_t node);

// Largest eigenvalue of a symmetric 3x3 tensor and its unit eigenvector.
struct PrincipalValue {
  double value = 0;
  Vec3 direction = Vec3::UnitX();
};
PrincipalValue largestEigenpair(const Mat3& zeta);
// Cheap upper bound on the largest eigenvalue (Gershgorin), to skip most nodes.
double largestEigenvalueBound(const Mat3& zeta);

}  // namespace fracture::sim
