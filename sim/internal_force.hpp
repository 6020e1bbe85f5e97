#pragma once
// Elastic and viscous node forces of docs/method.md section 2 (eqs. 24-27).
//
// With Green strain E = (F^T F - I)/2, S = lambda tr(E) I + 2 mu E, strain rate
// Edot = sym(F^T Fdot) and Sv = phi tr(Edot) I + 2 psi Edot, eq. 27 reads
//   f_i = -vol * F (S + Sv) beta_i          (beta_i: row i of beta, as a column)
// which is the negative gradient of the St. Venant-Kirchhoff energy
//   W = vol (lambda/2 tr(E)^2 + mu E:E)
// plus the viscous force. The paper's stress with doubled strain is 2 (S + Sv).
// With `model: stable_neo_hookean` (material.hpp) the elastic part is P beta_i with
//   P = mu F + (lambda' (J - 1) - mu) cof(F),  lambda' = lambda + mu,
// the negative gradient of W = vol (mu/2 (|F|^2 - 3) - mu (J - 1) + lambda'/2 (J - 1)^2);
// the viscous term F Sv is the same for both.
#include <cstdint>
#include <vector>

#include "sim/element_blocks.hpp"
#include "sim/material.hpp"
#include "sim/tet_mesh.hpp"

namespace fracture::sim {

// What cornerForce and jacobian hold when a force pass was evaluated ahead, by the
// fracture screen at the end of a step (separation_tensor.hpp): the kernel's output for
// exactly this mesh version, these positions, velocities (viscous bodies) and material
// constants. addInternalForces at that state gathers it instead of running the kernel
// again; the bits are the same because the screen runs the kernel's own lane code
// (block_stress.hpp laneForcePass). Whatever else writes cornerForce clears it.
//
// After a local change (a split, a node moved) most of that output still holds: an
// element's kernel output depends only on its block lane (nodes, beta, volume, material)
// and its nodes' positions and velocities, lane by lane. staleElements() lists the
// elements for which one of those may differ: those the mesh's change log has rewritten
// since `version` (appended ones included) and those at a node whose position or
// (viscous) velocity is not bitwise the recorded one, or that is new. Rerunning the
// kernel on their blocks gives every element of the mesh the bits of a full pass.
struct ForcesAhead {
  bool valid = false;
  std::uint64_t version = 0;
  std::size_t elements = 0;           // the mesh's element count then
  bool viscous = false;
  std::vector<Vec3> world, velocity;  // the state it was computed at (velocity: viscous only)
  std::vector<double> constants;      // per material: model, lambda, mu, phi, psi
  void record(const TetMesh& mesh, const Materials& m, bool viscous);
  bool matches(const TetMesh& mesh, const Materials& m, bool viscous) const;  // bitwise
  // The stale elements (above), ascending, into `out`; false when they cannot be told
  // apart (nothing recorded, other material constants or viscosity, a mesh change the
  // log does not cover, fewer elements or nodes than recorded) or there are more than
  // `limit`: then the whole pass runs.
  bool staleElements(const TetMesh& mesh, const Materials& m, bool viscous, std::size_t limit,
                     std::vector<int32_t>& out) const;
};

// Per-element results of one force pass, kept between passes so no step allocates.
struct ForceScratch {
  std::vector<Vec3> cornerForce;  // #E*4: force of element e on its local node c
  std::vector<double> jacobian;   // #E det F (volume ratio)
  ElementBlocks blocks;           // the mesh regrouped for the vectorized kernel
  ForcesAhead ahead;              // whether cornerForce and jacobian are a pass done ahead
  long long passesReused = 0;     // force passes answered from `ahead` (a count for tests and profiles)
  long long passesRefreshed = 0;  // answered from `ahead` with its stale elements rerun
  long long elementsRefreshed = 0;  // elements of the blocks those reran
  std::vector<int32_t> stale;     // staleElements() output, kept so no pass allocates
};

struct ForcePassSummary {
  double minJacobian = 1;    // smallest det F
  std::size_t minJacobianElement = 0;
  bool finite = true;  // false if det F came out NaN or infinite (a non-finite position)
};

// Adds each node's internal force (elastic + viscous) to `force` (#N, N), gathering
// per-element contributions in the mesh's fixed incidence order, so the result is
// bit-identical for any number of threads. Runs the blocked, vectorized kernel; the
// viscous terms are skipped when phi = psi = 0. Element e takes m[mesh.elementMaterial(e)].
ForcePassSummary addInternalForces(const TetMesh& mesh, const Materials& m, ForceScratch& scratch,
                                   std::vector<Vec3>& force);
// The same with plain per-element Eigen code: the reference the blocked kernel is
// tested against.
ForcePassSummary addInternalForcesReference(const TetMesh& mesh, const Materials& m, ForceScratch& scratch,
                                            std::vector<Vec3>& force);

// Adds the viscous force alone at velocities v (#N) and the mesh's positions:
// -D(x) v, linear in v (implicit_viscosity.hpp). The blocked kernel with the elastic
// moduli zeroed; uses the blocks `scratch` holds (refreshed here if stale). The
// reference the imex solve's damping operator (damping_operator.hpp) is tested against;
// the solve itself applies that operator, which caches F and does not allocate.
void addViscousForces(const TetMesh& mesh, const Materials& m, const std::vector<Vec3>& v, ForceScratch& scratch,
                      std::vector<Vec3>& force);

// Directional derivative of the internal force: df = (df/dx) dx + (df/dv) dv, added to
// `df` (#N). Used by the Taylor scheme's jerk.
void addInternalForceDifferential(const TetMesh& mesh, const Materials& m, const std::vector<Vec3>& dx,
                                  const std::vector<Vec3>& dv, ForceScratch& scratch, std::vector<Vec3>& df);

// Single-element kernels, for tests and for the fracture stage.
Mat3 deformationGradient(const TetMesh& mesh, std::size_t e);       // F = P beta
Mat3 deformationRate(const TetMesh& mesh, std::size_t e);           // Fdot = V beta
// S + Sv: for St. Venant-Kirchhoff the S above; for the stable Neo-Hookean model
// F^-1 P with J floored at kStressJacobianFloor (block_stress.hpp). What the fracture
// test (separation_tensor.hpp) decomposes.
Mat3 secondPiolaStress(const Mat3& F, const Mat3& Fdot, const Material& m);
// P + F Sv, the stress of eq. 27's forces f_i = -vol P beta_i, for either model.
Mat3 firstPiolaStress(const Mat3& F, const Mat3& Fdot, const Material& m);
Mat3 cofactor(const Mat3& F);  // dJ/dF = det(F) F^-T, defined for any F
// W of the material's model (material.hpp) times the rest volume.
double elementEnergy(const Mat3& F, double volume, const Material& m);

}  // namespace fracture::sim
