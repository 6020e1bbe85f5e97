#pragma once
// The implicit half of the implicit-explicit (imex) integrator: the velocity change of
// one step with the viscous stress taken at the end of the step,
//   (M + h D(x)) dv = h f(x, v),
// where f is the whole force at the start (elastic, viscous, gravity, contact) and
// D(x) the viscous damping matrix: the viscous force of eq. 27 is linear in the
// velocity at a given deformation, f_visc = -D(x) v, with
//   v^T D v = sum_e vol_e (phi tr(Edot)^2 + 2 psi Edot : Edot) >= 0,
// the Rayleigh dissipation (Edot = sym(F^T Fdot)), so D is symmetric positive
// semidefinite and M + h D positive definite: conjugate gradients apply. Then
// v+ = v + dv = v + h M^-1 (f_explicit(x, v) - D v+), the symplectic-Euler step with the
// viscous force implicit (docs/integrators.md).
//
// D is applied matrix-free, element by element, with F cached once per solve
// (damping_operator.hpp; the same bits as internal_force.hpp's addViscousForces, the
// force kernel with the elastic moduli set to zero). The preconditioner is
// block Jacobi: each node's 3x3 diagonal block of M + h D,
//   m_n I + h sum_e vol_e ((phi + psi) w w^T + psi |g|^2 F F^T),  w = F g,
// g the node's shape gradient in element e. It starts from the last steps' answers
// extrapolated (the warm start, implicit_viscosity.cpp). Fixed nodes keep dv = 0 (their
// rows and columns leave the system). Every reduction sums fixed node chunks in a fixed order,
// so the result is bit-identical for any number of threads.
#include <vector>

#include "sim/damping_operator.hpp"
#include "sim/internal_force.hpp"

namespace fracture::sim {

struct ViscousSolve {
  int iterations = 0;
  double residual = 0;   // final |r|_{M^-1} / |h f|_{M^-1} (0 when h f = 0)
  bool converged = true;
};

// How many earlier answers the warm start extrapolates from (implicit_viscosity.cpp).
inline constexpr std::size_t kWarmStartDepth = 3;

// Scratch kept between steps, so no step allocates once sizes settle.
struct ViscousSolveScratch {
  std::vector<Vec3> r, z, p, q;
  DampingOperator damping;           // F of the step, per element block
  std::vector<Vec3> cornerForce;     // #E*4: -D p per element corner
  std::vector<Mat3> blockInverse;    // per node: inverse of the 3x3 diagonal block (0 for fixed)
  std::vector<double> cornerBlock;   // #E*4*6: the elements' diagonal-block contributions
  std::vector<double> partial;       // per node chunk, for fixed-order reductions
  struct Answer {
    std::vector<Vec3> dv;
    double h = 0;
  };
  std::vector<Answer> history;       // the last solves' dv and step, latest first (warm start)
};

// Relative tolerance on the residual, in the M^-1 norm: |r|_{M^-1} <= tol |h f|_{M^-1}.
// What it bounds, with A = M + h D >= M and e = dv - dv* the velocity-change error:
//  - the velocity:  |e|_A = |r|_{A^-1} <= |r|_{M^-1} <= tol |h M^-1 f|_M, i.e. tol of
//    the step's explicit velocity change in the kinetic-energy norm;
//  - the energy: the step's E' - E gains exactly -v'.r over the exact solve (v' the
//    end-of-step velocity; the docs' energy balance with M dv = h f - h D v' - r), so
//    |dE| <= tol |v'|_M |h M^-1 f|_M per step, tol of the step's work bound.
// The step's own error is about three orders larger: it is first order, the elastic
// force taken at the start, so its velocity change is off by about h w / 2 of itself in
// a mode of frequency w (> 1e-3 for every w > 2e-3 / h, 430 / s at the bowls' 4.7e-6 s),
// and it dissipates 1/2 |dv|_M^2 per step. In near-rigid motion (free fall), where D does
// nothing, the solve's error adds up to tol of the velocity gravity gave. Measured
// (docs/integrators.md): the clay bar's tip moves by 8.3e-4 of its step-halving
// difference (tested); on bowl_3 for 0.03 s the total energy per frame moves by < 9e-8 J
// from 1e-9 to 1e-6, against 5e-5 to 3.7e-4 J from halving the step (3e-4 to 1.3e-3 of
// it). 1e-9, the earlier value, cost 1.5x the iterations (13.9 against 9.3 per step).
inline constexpr double kViscousSolveTolerance = 1e-6;
inline constexpr int kViscousSolveMaxIterations = 1000;

// Solves (M + h D(mesh.world)) dv = hf for dv (#N), dv = 0 at fixed nodes (hf there is
// ignored). `scratch` must hold the blocks of the step's force pass (a fresh
// addInternalForces on this mesh). Reports convergence; does not throw.
ViscousSolve solveViscousStep(const TetMesh& mesh, const Materials& m, double h, const std::vector<Vec3>& hf,
                              ForceScratch& scratch, ViscousSolveScratch& ws, std::vector<Vec3>& dv,
                              double tolerance = kViscousSolveTolerance,
                              int maxIterations = kViscousSolveMaxIterations);

}  // namespace fracture::sim
