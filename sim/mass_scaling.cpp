#include "sim/mass_scaling.hpp"

#include <algorithm>
#include <cmath>

#include "sim/material.hpp"
#include "sim/time_step.hpp"

namespace fracture::sim {

double omegaSqForStep(Integrator integrator, double dampingTime, double safety, double hTarget) {
  if (!(hTarget > 0) || !(safety > 0)) return 0;
  auto reaches = [&](double w) { return safety * systemStableStep(integrator, w, dampingTime) >= hTarget; };
  // Every integrator here is unstable beyond w h = 4 (time_step.cpp), so the own step at
  // w = 8 / hTarget is below hTarget / 2.
  const double hi0 = 8.0 / hTarget;
  double lo = hi0, hi = hi0;
  while (!reaches(lo)) {
    hi = lo;
    lo /= 2;
    if (lo < hi0 * 1e-6) return 0;  // forward Euler: the step is capped by the damping time
  }
  // Geometric bisection to 1e-9 of w: the own step is non-increasing in w.
  for (int it = 0; it < 64 && hi > lo * (1 + 1e-9); ++it) {
    const double mid = std::sqrt(lo * hi);
    (reaches(mid) ? lo : hi) = mid;
  }
  return lo * lo;
}

MassScalingResult scaleMasses(TetMesh& mesh, const Materials& m, double omegaSqCap, double budget,
                              AddedMassVelocity velocity) {
  MassScalingResult result;
  if (!(omegaSqCap > 0)) return result;
  // Candidates with their exact unscaled bound lambda_max(K_e) / (rho vol / 4): stored
  // bounds may be the cheap ones (above the exact), which would overscale.
  struct Candidate {
    int32_t element;
    double unscaled;
  };
  std::vector<Candidate> candidates;
  for (std::size_t e = 0; e < mesh.elementCount(); ++e) {
    if (!(mesh.omegaSqBound[e] > omegaSqCap)) continue;
    const double unscaled = elementOmegaSqBound(mesh.beta[e], mesh.volume[e], m[mesh.elementMaterial(e)]);
    if (!std::isfinite(unscaled)) continue;  // a degenerate element: the monitor reports it
    mesh.omegaSqBound[e] = unscaled / mesh.elementMassScale(e);  // exact now, as settleOmegaSqBounds
    if (mesh.omegaSqBound[e] > omegaSqCap) candidates.push_back({static_cast<int32_t>(e), unscaled});
  }
  if (candidates.empty()) return result;

  // Mass needed to bring every candidate down to `cap`: the factor s' = unscaled / cap.
  auto needed = [&](double cap) {
    double sum = 0;
    for (const Candidate& c : candidates) {
      const double s = mesh.elementMassScale(c.element), scaled = c.unscaled / cap;
      if (scaled > s) sum += (scaled - s) * m[mesh.elementMaterial(c.element)].density * mesh.volume[c.element];
    }
    return sum;
  };
  double cap = omegaSqCap;
  if (needed(cap) > budget) {
    // Not enough budget for all: the lowest common cap that fits (needed() falls with the
    // cap and is zero at the largest candidate bound).
    result.budgetExhausted = true;
    double lo = cap, hi = 0;
    for (const Candidate& c : candidates) hi = std::max(hi, mesh.omegaSqBound[c.element]);
    for (int it = 0; it < 200 && hi > lo * (1 + 1e-12); ++it) {
      const double mid = std::sqrt(lo * hi);
      (needed(mid) > budget ? lo : hi) = mid;
    }
    cap = hi;
  }

  if (mesh.massScale.empty()) mesh.massScale.assign(mesh.elementCount(), 1.0);
  std::vector<int32_t> nodes;
  for (const Candidate& c : candidates) {
    const double s = mesh.massScale[c.element], scaled = c.unscaled / cap;
    if (!(scaled > s)) continue;
    result.addedMass += (scaled - s) * m[mesh.elementMaterial(c.element)].density * mesh.volume[c.element];
    mesh.massScale[c.element] = scaled;
    mesh.omegaSqBound[c.element] = c.unscaled / scaled;  // = cap, to rounding
    ++result.elementsScaled;
    for (int32_t n : mesh.elements[c.element]) nodes.push_back(n);
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  for (int32_t n : nodes) {
    const double before = mesh.mass[n];
    mesh.mass[n] = mesh.lumpedMass(n, m);
    // m v = (m + dm) v': momentum kept, kinetic energy scaled by m / (m + dm) < 1.
    if (velocity == AddedMassVelocity::KeepMomentum && !mesh.fixed[n] && mesh.mass[n] > 0)
      mesh.velocity[n] *= before / mesh.mass[n];
  }
  return result;
}

}  // namespace fracture::sim
