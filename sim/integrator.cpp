#include "sim/integrator.hpp"

namespace fracture::sim {

std::string_view integratorName(Integrator i) {
  switch (i) {
    case Integrator::SymplecticEuler: return "symplectic_euler";
    case Integrator::ForwardEuler: return "forward_euler";
    case Integrator::Taylor2: return "taylor2";
  }
  return "?";
}

bool parseIntegrator(std::string_view name, Integrator& out) {
  for (Integrator i : {Integrator::SymplecticEuler, Integrator::ForwardEuler, Integrator::Taylor2})
    if (integratorName(i) == name) {
      out = i;
      return true;
    }
  return false;
}

}  // namespace fracture::sim
