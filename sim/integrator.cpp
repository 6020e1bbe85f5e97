#include "sim/integrator.hpp"

#include <iterator>

namespace fracture::sim {

namespace {
constexpr Integrator kIntegrators[] = {Integrator::SymplecticEuler, Integrator::ForwardEuler, Integrator::Taylor2,
                                       Integrator::Imex};
}  // namespace

std::string_view integratorName(Integrator i) {
  switch (i) {
    case Integrator::SymplecticEuler: return "symplectic_euler";
    case Integrator::ForwardEuler: return "forward_euler";
    case Integrator::Taylor2: return "taylor2";
    case Integrator::Imex: return "imex";
  }
  return "?";
}

bool parseIntegrator(std::string_view name, Integrator& out) {
  for (Integrator i : kIntegrators)
    if (integratorName(i) == name) {
      out = i;
      return true;
    }
  return false;
}

std::string integratorNames() {
  std::string s;
  for (std::size_t k = 0; k < std::size(kIntegrators); ++k)
    s += (k == 0 ? "" : k + 1 == std::size(kIntegrators) ? " or " : ", ") + std::string(integratorName(kIntegrators[k]));
  return s;
}

}  // namespace fracture::sim
