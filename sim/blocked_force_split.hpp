#pragma once
// The tensile and compressive node forces of eqs. 27-28 (docs/method.md section 5) for a
// list of elements, eight at a time in the lanes of one loop so it vectorizes: per element
// F and S + Sv by the force kernel's lane code (block_stress.hpp), the paper's stress
// sigma = 2 (S + Sv) split by a cyclic Jacobi eigen-decomposition done once per element,
//   sigma+ = sum_i max(0, v_i) n_i n_i^T,   f+_c = -(vol/2) F sigma+ beta_c,
// the total f_c = -vol F S beta_c by the screen's operations (separation_bound.cpp), and
// f-_c = f_c - f+_c.
//
// Jacobi rather than the closed form: it needs only +, *, / and square roots (no acos or
// cos, which would not vectorize), and it is backward stable, so sigma+ is within a few
// ulp of |sigma| of the exact split even where eigenvalues coincide (the closed form loses
// half the digits there). A rotation is skipped, exactly (a select, not a multiply by
// c = 1, s = 0), when its off-diagonal entry is at most kJacobiTolerance |sigma|_F; the
// sweeps stop when no lane has one above it. So each element's result depends on its own
// data only, not on which elements share its lanes: the screened pass, the full pass and
// the one-node recompute after a split give the same bits.
#include <cstdint>

#include "sim/material.hpp"
#include "sim/tet_mesh.hpp"

namespace fracture::sim {

// Off-diagonal entries at or below this fraction of |sigma|_F end the rotations; the
// eigenvalue error this leaves is at most that much of |sigma|_F.
inline constexpr double kJacobiTolerance = 1e-15;
// Sweeps at most (3x3 cyclic Jacobi converges quadratically: 4 to 6 in practice).
inline constexpr int kJacobiMaxSweeps = 12;

// A corner's share of eq. 32's sums, m(f+) - m(f-) with m(a) = a a^T / |a| (0 for a = 0),
// as its six entries xx yy zz xy xz yz, and |f+|; by the operations of
// separation_tensor.cpp outerDifference (|a| = sqrt((a0 a0 + a1 a1) + a2 a2), Eigen's
// norm; a_i a_j / |a|), so the same bits.
struct CornerOuter {
  double entry[6];
  double tensileNorm;  // |f+|, N
};

// For each k < count, element e = elements[k] (every one of them of this material):
// tensile[i * 4 + c] = f+ and compressive[i * 4 + c] = f- of its corner c, N, with i = e
// when `byElement`, else k; and, when `outer` is not null, outer[i * 4 + c] from them
// (computed in the same lanes). `viscous`: the body has viscosity (the force pass's choice).
void blockedForceSplit(const TetMesh& mesh, const Material& material, bool viscous, const int32_t* elements,
                       std::size_t count, bool byElement, Vec3* tensile, Vec3* compressive,
                       CornerOuter* outer = nullptr);

// The symmetric eigen-decomposition the split uses, for one matrix (tests): eigenvalues
// (unsorted) and unit eigenvectors (columns), by the same lane code.
void jacobiEigen(const Mat3& a, Vec3& values, Mat3& vectors, int& sweeps);

}  // namespace fracture::sim
