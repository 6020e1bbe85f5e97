#include "sim/integrator_choice.hpp"

#include "sim/world.hpp"

namespace fracture::sim {

IntegratorChoice chooseIntegrator(World& world) {
  IntegratorChoice c;
  world.integrator = Integrator::SymplecticEuler;
  c.explicitBound = world.stableStepBound().step;
  world.integrator = Integrator::Imex;
  c.imexBound = world.stableStepBound().step;
  // Written so that no bound (0, infinite or NaN, a mesh the world's own checks refuse
  // next) keeps symplectic Euler, the integrator that needs no solve.
  c.integrator = c.imexBound > kImexStepGain * c.explicitBound ? Integrator::Imex : Integrator::SymplecticEuler;
  world.integrator = c.integrator;
  return c;
}

}  // namespace fracture::sim
