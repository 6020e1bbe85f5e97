#pragma once
// The time integrators: the explicit ones of docs/method.md section 3 and an
// implicit-explicit one (docs/integrators.md).
#include <string>
#include <string_view>

namespace fracture::sim {

enum class Integrator {
  SymplecticEuler,  // v' = v + h a(x, v); x' = x + h v'  (default: stable without damping)
  ForwardEuler,     // x' = x + h v; v' = v + h a(x, v)    (paper; needs damping)
  Taylor2,          // x' = x + h v + h^2/2 a; v' = v + h a + h^2/2 j  (paper; needs damping)
  Imex,             // (M + h D) (v' - v) = h f(x, v); x' = x + h v'  (viscous stress implicit,
                    // sim/implicit_viscosity.hpp; the step no longer depends on it)
};

std::string_view integratorName(Integrator i);
// Parses "symplectic_euler", "forward_euler", "taylor2" or "imex"; returns false if unknown.
bool parseIntegrator(std::string_view name, Integrator& out);
// The accepted names, for error messages: "symplectic_euler, forward_euler, taylor2 or imex".
std::string integratorNames();

}  // namespace fracture::sim
