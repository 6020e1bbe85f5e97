#pragma once
// The explicit time integrators of docs/method.md section 3.
#include <string>
#include <string_view>

namespace fracture::sim {

enum class Integrator {
  SymplecticEuler,  // v' = v + h a(x, v); x' = x + h v'  (default: stable without damping)
  ForwardEuler,     // x' = x + h v; v' = v + h a(x, v)    (paper; needs damping)
  Taylor2,          // x' = x + h v + h^2/2 a; v' = v + h a + h^2/2 j  (paper; needs damping)
};

std::string_view integratorName(Integrator i);
// Parses "symplectic_euler", "forward_euler" or "taylor2"; returns false if unknown.
bool parseIntegrator(std::string_view name, Integrator& out);

}  // namespace fracture::sim
