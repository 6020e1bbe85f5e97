#include "app/study/study.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace fracture::app {

double logLogSlope(const std::vector<double>& x, const std::vector<double>& y, int* used) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(y[i] > 0) || !(x[i] > 0) || !std::isfinite(y[i])) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly, ++n;
  }
  if (used) *used = n;
  if (n < 2) return NAN;
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

namespace {

double relativeDifference(double a, double ref) {
  if (!std::isfinite(a) || !std::isfinite(ref)) return NAN;
  return ref == 0 ? std::abs(a) : std::abs(a - ref) / std::abs(ref);
}

const StudyRun* find(const std::vector<StudyRun>& runs, sim::Integrator i, double factor, double mesh) {
  for (const StudyRun& r : runs)
    if (r.integrator == i && r.stepFactor == factor && r.meshSize == mesh) return &r;
  return nullptr;
}

}  // namespace

Study runStudy(const Scene& scene, const std::vector<sim::Integrator>& integrators, const std::vector<double>& factors,
               const std::vector<double>& meshSizes, bool quiet, const ProbeSettings& base, double referenceFactor) {
  Study study;
  study.scene = scene.name;
  if (referenceFactor > 0)
    for (double mesh : meshSizes) {
      ProbeSettings s = base;
      s.integrator = sim::Integrator::SymplecticEuler;
      s.stepFactor = referenceFactor;
      s.meshSize = mesh;
      study.references.push_back({sim::Integrator::SymplecticEuler, referenceFactor, mesh, runProbe(scene, s), {}});
      if (!quiet)
        std::cerr << "study " << scene.name << ": reference symplectic_euler factor " << referenceFactor << " mesh "
                  << mesh << ": " << study.references.back().result.steps << " steps\n";
    }
  for (sim::Integrator integrator : integrators)
    for (double mesh : meshSizes)
      for (double factor : factors) {
        ProbeSettings s = base;
        s.integrator = integrator;
        s.stepFactor = factor;
        s.meshSize = mesh;
        StudyRun run{integrator, factor, mesh, runProbe(scene, s), {}};
        if (!quiet) {
          std::cerr << "study " << scene.name << ": " << sim::integratorName(integrator) << " factor " << factor
                    << " mesh " << mesh << ": " << run.result.steps << " steps in " << run.result.seconds << " s";
          for (const Quantity& q : run.result.quantities) std::cerr << ", " << q.name << " " << q.measured;
          if (!run.result.failure.empty()) std::cerr << " (stopped: unstable)";
          std::cerr << "\n";
        }
        study.runs.push_back(std::move(run));
      }
  const double finestFactor = *std::min_element(factors.begin(), factors.end());
  const double finestMesh = *std::min_element(meshSizes.begin(), meshSizes.end());
  // Errors: against the exact answer, else against the finest run of the integrator.
  for (StudyRun& run : study.runs) {
    const StudyRun* finest = find(study.runs, run.integrator, finestFactor, finestMesh);
    const StudyRun* reference = find(study.references, sim::Integrator::SymplecticEuler, referenceFactor, run.meshSize);
    for (std::size_t q = 0; q < run.result.quantities.size(); ++q) {
      const Quantity& quantity = run.result.quantities[q];
      if (reference && !reference->result.unstable && !run.result.unstable && q < reference->result.quantities.size())
        run.errors.push_back(relativeDifference(quantity.measured, reference->result.quantities[q].measured));
      else if (std::isfinite(quantity.exact) && !run.result.unstable)
        run.errors.push_back(quantity.error());
      else if (finest && finest != &run && !run.result.unstable && q < finest->result.quantities.size())
        run.errors.push_back(relativeDifference(quantity.measured, finest->result.quantities[q].measured));
      else
        run.errors.push_back(NAN);
    }
  }
  for (sim::Integrator integrator : integrators) {
    const StudyRun* any = find(study.runs, integrator, finestFactor, finestMesh);
    if (!any) continue;
    for (std::size_t q = 0; q < any->result.quantities.size(); ++q) {
      const std::string name = any->result.quantities[q].name;
      // Time: self-convergence at the finest mesh.
      std::vector<double> x, y;
      for (double f : factors) {
        const StudyRun* r = find(study.runs, integrator, f, finestMesh);
        if (f == finestFactor || !r || r->result.unstable || q >= r->result.quantities.size()) continue;
        x.push_back(f);
        y.push_back(relativeDifference(r->result.quantities[q].measured, any->result.quantities[q].measured));
      }
      StudyOrder time{integrator, name, "time"};
      time.order = logLogSlope(x, y, &time.points);
      study.orders.push_back(time);
      // Space: at the smallest factor, against exact (or the finest mesh).
      x.clear(), y.clear();
      const bool exact = std::isfinite(any->result.quantities[q].exact);
      for (double m : meshSizes) {
        const StudyRun* r = find(study.runs, integrator, finestFactor, m);
        if (!r || r->result.unstable || q >= r->result.quantities.size() || (!exact && m == finestMesh)) continue;
        x.push_back(m);
        y.push_back(exact ? r->result.quantities[q].error()
                          : relativeDifference(r->result.quantities[q].measured, any->result.quantities[q].measured));
      }
      StudyOrder space{integrator, name, "space"};
      space.order = logLogSlope(x, y, &space.points);
      study.orders.push_back(space);
    }
  }
  return study;
}

StableStep measureStableStep(const Scene& scene, sim::Integrator integrator, double meshSize, long long steps,
                             const ProbeSettings& base) {
  StableStep out;
  out.integrator = integrator;
  out.meshSize = meshSize;
  out.steps = steps;
  auto stable = [&](double factor) {
    ProbeSettings s = base;
    s.integrator = integrator;
    s.stepFactor = factor;
    s.meshSize = meshSize;
    s.maxSteps = steps;
    s.seedAllModes = true;
    const ProbeResult r = runProbe(scene, s);
    if (r.stableBound > 0) out.bound = r.stableBound;
    return !r.unstable;
  };
  // Bracket [lo stable, hi unstable], then bisect to 0.2%.
  double lo = 0, hi = 1;
  if (stable(1)) {
    lo = 1;
    for (hi = 1.25; hi < 16 && stable(hi); hi *= 1.25) lo = hi;
    if (hi >= 16) {
      out.note = "stable up to 16x the bound";
      out.measuredFactor = lo;
      return out;
    }
  } else {
    for (lo = 0.8; lo > 0.01 && !stable(lo); lo *= 0.8) hi = lo;
    if (lo <= 0.01) {
      out.note = out.bound > 0 ? "unstable at every factor down to 0.01" : "no stable step (the integrator needs damping)";
      return out;
    }
  }
  while (hi - lo > 0.002 * lo) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  out.measuredFactor = lo;
  return out;
}

}  // namespace fracture::app
