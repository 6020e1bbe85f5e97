#pragma once
// The automatic time step: a CFL-type bound from the stiffest element mode, with
// damping taken into account, for each integrator (docs/method.md section 3).
//
// omega_max^2 <= max over elements of lambda_max(K_e) / (rho vol_e / 4), where K_e is
// the element's linearized (rest) stiffness and rho vol/4 its lumped nodal mass: the
// element eigenvalue inequality (Irons) bounds the assembled lumped-mass system's
// highest frequency by the highest element frequency, so this is a guaranteed bound
// at rest, not the heuristic h/c. Stretched elements stiffen under St. Venant-Kirchhoff,
// which the safety factor and the stability monitor cover.
#include "sim/integrator.hpp"
#include "sim/tet_mesh.hpp"

namespace fracture::sim {

struct Material;

// Upper bound on w^2 (1/s^2) of the modes of one element with lumped mass.
double elementOmegaSqBound(const ShapeGradients& beta, double volume, const Material& m);

// A cheaper, looser upper bound on the same (no 12x12 eigen-solve), >= the value above.
// With H = U^T beta the displacement gradient of a nodal displacement U (4x3),
// U^T K U / vol = lambda tr(H)^2 + 2 mu |sym H|^2; on the modes that move the element
// (U = beta X) this reduces, in the eigenbasis of M = beta^T beta (eigenvalues m_a), to
// mu (m_a + m_b) on the shear pairs and to 2 mu diag(m) + lambda s s^T (s_a = sqrt(m_a))
// on the stretches, so lambda_max(K) / vol <= 2 mu m_max + max(lambda, 0) tr M, with
// m_max bounded by tr M / 3 + sqrt(2/3 |dev M|^2). Equal to the exact value for an
// isotropic M (a regular element), and within (2 mu + 3 lambda) / (2 mu + lambda) of it.
double elementOmegaSqCheapBound(const ShapeGradients& beta, double volume, const Material& m);

// Largest step h for which the integrator is stable on the damped oscillator
// x'' = -w^2 x - 2 zeta w x', found by bisection on the spectral radius of its 2x2
// amplification matrix. Returns 0 when no positive step is stable (forward Euler and
// Taylor without damping). Steps below `minUsable` (default 1e-3 / omega: thousands of
// steps per oscillation) count as none, since rounding alone keeps them "stable".
double oscillatorStableStep(Integrator integrator, double omega, double zeta, double minUsable = 0);

// Stable step for a system whose modes reach omega_max, with damping ratio
// w * dampingTime / 2 at frequency w (stiffness-proportional damping). Every mode
// frequency in (0, omega_max] is checked, since for forward Euler the binding mode is
// not always the stiffest one. Returns 0 when no positive step is stable. For Imex,
// dampingTime is the explicitly integrated damping only (the viscous stress is implicit).
double systemStableStep(Integrator integrator, double omegaMax, double dampingTime);

// The same for symplectic Euler and imex in closed form: their step on a mode w with
// damping ratio zeta has trace 2 - a^2 - 2 zeta a and determinant 1 - 2 zeta a (a = w h),
// stable (Jury) while a^2 + 4 zeta a <= 4, i.e. h <= 2 / (w (zeta + sqrt(1 + zeta^2)));
// with zeta = w dampingTime / 2 that falls as w grows, so omegaMax binds. What the search
// finds to its tolerance (tests/sim/time_step_test.cpp), in a few operations instead of
// about a millisecond: the in-reach bound (ContactBound::InReach) asks at every step.
// The search stays the Everywhere bound's (its last bits are in every recorded run).
double symplecticStableStep(double omegaMax, double dampingTime);

// The default safety factor applied to systemStableStep.
inline constexpr double kDefaultSafetyFactor = 0.9;

// Where the contact forces' rows (ExternalForce::addNodeOmegaSq) count in the automatic
// step's bound (World::stableStepBound, node by node). Everywhere: at every node, whether
// it touches anything or not (a wall far from the ball pays for the ball's stiffness).
// InReach: only at the nodes each force can act on at the current positions or near them
// (ExternalForce::markNodesInReach), the step found again after every step. Mass scaling
// decides on the Everywhere bound under both, so the two add the same mass
// (docs/integrators.md, "Contact rows in reach").
enum class ContactBound { Everywhere, InReach };

}  // namespace fracture::sim
