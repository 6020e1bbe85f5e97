#pragma once
// The viscous damping matrix D(x) of the imex solve (implicit_viscosity.hpp), applied
// matrix-free with the deformation fixed: F is computed once per solve, so each CG
// iteration evaluates only the rate term of eq. 27,
//   Fdot = sum_c p_c beta_c^T,  Edot = sym(F^T Fdot),  Sv = phi tr(Edot) I + 2 psi Edot,
//   f_c = -vol F Sv beta_c = -(D p)_c
// (internal_force.hpp's convention: the paper's stress with doubled strain is 2 Sv).
// The lanes are the force pass's blocks (element_blocks.hpp) and each lane runs the
// viscous part of laneStress (block_stress.hpp) in the same order of operations, so
// apply() gives the bits of addViscousForces (the full kernel with the elastic moduli
// zeroed) without recomputing F and the elastic stress and with no allocation
// (bench/bench_viscous_solve: 24 us against 35 us of CPU per apply on 2,058 elements).
#include <vector>

#include "sim/element_blocks.hpp"
#include "sim/material.hpp"
#include "sim/tet_mesh.hpp"

namespace fracture::sim {

struct DampingOperator {
  // Per block, lanes contiguous: F [9][lane] (row-major entries), and the lane's phi
  // and 2 psi (its element's material; 0 in padding lanes).
  std::vector<double> F, phi, twoPsi;

  // Caches F at mesh.world and the moduli from the (current) blocks, and writes each
  // corner's diagonal block of D, vol ((phi + psi) w w^T + psi |g|^2 F F^T) with
  // w = F g, as six entries (xx, yy, zz, xy, xz, yz) at cornerBlock[(e * 4 + c) * 6]
  // (the block-Jacobi preconditioner's parts). cornerBlock holds #E * 4 * 6 doubles.
  void prepare(const TetMesh& mesh, const Materials& m, const ElementBlocks& blocks, double* cornerBlock);
  // cornerForce[e * 4 + c] = -(D p) of element e at its corner c, for velocities p (#N).
  void apply(const ElementBlocks& blocks, const Vec3* p, Vec3* cornerForce) const;
};

}  // namespace fracture::sim
