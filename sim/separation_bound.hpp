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
// Per corner, |sigma+ beta_i| is bounded more tightly still through q = b^T sigma b
// (t+- = |sigma+-|_2; P the part of |b|^2 on sigma's positive eigenspace): b^T sigma+ b <= t+ P
// and b^T sigma- b >= -t- (|b|^2 - P) give b^T sigma+ b <= t+ (q + t- |b|^2) / (t+ + t-), so
// |sigma+ b|^2 <= t+ b^T sigma+ b <= t+^2 (q + t- |b|^2) / (t+ + t-), and likewise
// |sigma- b|^2 <= t-^2 (t+ |b|^2 - q) / (t+ + t-), each also <= t+-^2 |b|^2. So
//   b_i = (vol/4) |F|_2 (|sigma+ beta_i| + |sigma- beta_i|) bounded that way,
//   lambda_max(zeta_n) <= sum b_i,
// which is exact per corner, up to |F|_2, where no compression is possible (t- = 0),
// e.g. a uniaxial tension along a world axis.
//
// Under compression sum |f-_i| is large while the node's total internal force
// F = sum f_i = F+ + F- is not (a body at rest, or pressed, balances it). Two bounds use
// F, with |f+_i| <= (vol/2) |F|_2 |sigma+ beta_i| bounded as above and f_i computed here:
// - F- = F - F+, so |F-| <= |F| + sum |f+_i| and lambda_max(zeta_n) <= sum |f+_i| + 1/2 |F|;
// - m is even, so m(F-) - m(F+) = m(F-) - m(-F+), and |m(a) - m(b)|_2 <= (2/sqrt 3) |a - b|
//   (in the plane of a, b with lengths r, s and cos c the eigenvalues are
//   (r - s +- sqrt((r - s)^2 + 4 r s (1 - c^2))) / 2; the ratio to |a - b| peaks at
//   2/sqrt 3 when |a - b| = sqrt 3 |r - s|, a, b nearly parallel and long); with Weyl's
//   inequality and -sum m(f-) <= 0:  lambda_max(zeta_n) <= 1/2 sum |f+_i| + |F| / sqrt 3.
// The node bound is the smallest of the three.
//
// Rounding: the decomposition (blocked_force_split.hpp) computes f+ with a Jacobi
// eigen-solve (backward stable: within about 1e-15 of |sigma| of the exact split,
// tests/sim/blocked_force_split_test.cpp) and f by this kernel's operations; each
// corner's tensile bound is widened by kSplitError of its largest possible force,
// (vol/2) |F|_2 (t+ + t-) |beta_i|, per term that may carry such an error (a margin kept
// from the closed-form solver used before, whose error reached 1e-9 of |sigma|).
#include <cstdint>

#include "sim/element_blocks.hpp"
#include "sim/material.hpp"
#include "sim/tet_mesh.hpp"

namespace fracture::sim {

// 1e-6: three orders above the closed-form solver's worst error seen (2e-9), nine above
// the Jacobi split's.
inline constexpr double kSplitError = 1e-6;

// One element corner's screen data (its force f_i is kept apart: boundForce below).
struct CornerScreen {
  double bound;     // b_i >= 1/2 (|f+_i| + |f-_i|), N
  double tensile;   // >= |f+_i| (with the rounding slack), N
};

// Writes corner[e * 4 + c] and boundForce[e * 4 + c] = f_i = -(vol/2) F sigma beta_i
// (the decomposition's corner force, N) for the real elements of blocks [begin, end).
// `viscous` false skips the viscous terms (phi = psi = 0). With passForce (#E*4) and
// passJacobian (#E) not null, also writes there what blockedElementForces
// (blocked_force_kernel.hpp) would write at this state, bit for bit (the same lane code,
// block_stress.hpp laneForcePass): the next step's force pass, evaluated with the screen.
// Under St. Venant-Kirchhoff the two forces are the same numbers (P = F S by the same
// operations), so boundForce may be passForce: each corner's force is then written once,
// and the screen writes 16 bytes a corner of its own instead of 40 (since 2026-12-25).
void blockedSeparationBound(bool viscous, const ElementBlocks& eb, std::size_t begin, std::size_t end, const Vec3* x,
                            const Vec3* v, const Materials& m, CornerScreen* corner,  // per element its material
                            Vec3* boundForce, Vec3* passForce = nullptr, double* passJacobian = nullptr);

// True when every material is St. Venant-Kirchhoff: blockedSeparationBound's boundForce
// may then be its passForce.
bool boundForceIsPassForce(const Materials& m);

// The bound on node n's largest separation eigenvalue from its corners' screen data and
// forces, in incidence order: min(sum b_i, sum |f+_i| + 1/2 |F|, 1/2 sum |f+_i| + |F| /
// sqrt 3), N, with F = sum f_i.
double nodeSeparationBound(const TetMesh& mesh, const CornerScreen* corner, const Vec3* boundForce, std::size_t n);

}  // namespace fracture::sim
