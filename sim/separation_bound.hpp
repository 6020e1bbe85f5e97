#pragma once
// A cheap upper bound on each element corner's share of its node's separation-tensor
// eigenvalue (eq. 32), so the fracture check decomposes stress only where a node could
// reach its toughness. Blocked like the force kernel (element_blocks.hpp), so it
// vectorizes.
//
// Why it bounds: -m(F+) and -sum m(f-) in eq. 32 are negative semidefinite and
// lambda_max(m(a)) = |a|, so lambda_max(zeta) <= 1/2 (sum |f+| + |F-|)
// <= 1/2 sum (|f+_i| + |f-_i|) over the node's corners. With f+-_i = -(vol/2) F sigma+- beta_i,
//   |f+-_i| <= (vol/2) |F|_2 |sigma+-|_2 |beta_i|,
// where |sigma+|_2 = max(0, v_max(sigma)) and |sigma-|_2 = max(0, -v_min(sigma)). The
// eigenvalues of a symmetric 3x3 A lie within p +- sqrt(2/3) |dev A|_F (p = tr A / 3; the
// extreme is two equal deviations against one) and within its Gershgorin discs; both
// bounds are taken, the tighter wins. |F|_2^2 = v_max(F^T F) = 1 + 2 v_max(E) likewise.
// Per corner, |sigma+ beta_i| is bounded more tightly still through the Loewner order
// 0 <= sigma+ <= sigma + t- I (t+- = |sigma+-|_2): |sigma+ b|^2 <= t+ (b^T sigma b + t- |b|^2),
// and |sigma- b|^2 <= t- (t+ |b|^2 - b^T sigma b), each also <= t+-^2 |b|^2. So
//   b_i = (vol/4) |F|_2 (|sigma+ beta_i| + |sigma- beta_i|) bounded that way,
//   lambda_max(zeta_n) <= sum b_i,
// which is exact per corner, up to |F|_2, where no compression is possible (t- = 0),
// e.g. a uniaxial tension along a world axis.
#include "sim/element_blocks.hpp"
#include "sim/material.hpp"

namespace fracture::sim {

// Writes cornerBound[e * 4 + c] (N) for the real elements of blocks [begin, end).
// `viscous` false skips the viscous terms (phi = psi = 0).
void blockedSeparationBound(bool viscous, const ElementBlocks& eb, std::size_t begin, std::size_t end, const Vec3* x,
                            const Vec3* v, const Materials& m, double* cornerBound);  // per element its material

}  // namespace fracture::sim
