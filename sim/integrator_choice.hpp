#pragma once
// integrator.method: auto, the default: the integrator that reaches a given accuracy
// fastest, chosen once from the world as built (docs/integrators.md, "Which is the
// default"). Both candidates are first order with the same stability region without
// damping (time_step.cpp), so what decides is the step each may take for its cost:
//  - symplectic Euler's bound includes the explicit viscous term (damping time
//    max(phi, psi) / mu), which Table 1's viscosities make the bound;
//  - imex takes the viscous stress implicitly, so its bound is the elastic and contact
//    one alone, but a step costs one conjugate-gradient solve more: measured 1.8x a
//    symplectic step on bowl_3 (1,916 elements) and 7x on the 434-element damped bars;
//    2.8x on bowl_3 after the fracture test's screen got cheaper (docs/integrators.md).
// Imex is chosen when its bound exceeds symplectic Euler's by more than kImexStepGain.
// Measured gains: the bowls 23x, wall 10x and glass 5x pick imex (each faster to any
// accuracy, README "Accuracy"); damped_bar 1.75x and damped_bar_clay 2.3x, where imex
// was the slowest to every accuracy, keep symplectic Euler, as do scenes without
// viscosity (gain 1).
#include "sim/integrator.hpp"

namespace fracture::sim {

class World;

inline constexpr double kImexStepGain = 3;

struct IntegratorChoice {
  Integrator integrator = Integrator::SymplecticEuler;
  double explicitBound = 0;  // s, symplectic Euler's stable-step bound
  double imexBound = 0;      // s, imex's
};

// Compares the two bounds on `world` (bodies and forces in place, before or after
// initialize) and sets world.integrator to the choice; initialize the world after it.
IntegratorChoice chooseIntegrator(World& world);

}  // namespace fracture::sim
