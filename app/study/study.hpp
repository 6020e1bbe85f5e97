#pragma once
// The accuracy study behind `fracture study`: a sweep of integrators x time-step
// factors x mesh sizes over one benchmark scene, the error of each run against the
// exact answer (or, without one, against the finest run), the measured convergence
// orders, and the largest stable step of each integrator found by bisection.
#include <string>
#include <vector>

#include "app/study/probe_run.hpp"

namespace fracture::app {

struct StudyRun {
  sim::Integrator integrator;
  double stepFactor = 0;  // fraction of the stable bound
  double meshSize = 0;    // m (0: the scene's)
  ProbeResult result;
  std::vector<double> errors;  // per quantity: against exact, or against the finest run
};

struct StudyOrder {
  sim::Integrator integrator;
  std::string quantity;
  std::string kind;      // "time" (at the finest mesh) or "space" (at the smallest factor)
  double order = NAN;    // least-squares slope of log error against log factor / mesh size
  int points = 0;
};

// Time orders use self-convergence: the error of each factor against the smallest
// factor's run at the same mesh, since the spatial error (which no step reduces)
// would otherwise swamp the temporal one. Space orders use the exact answer when
// there is one, else the finest mesh at the same factor.
struct Study {
  std::string scene;
  std::vector<StudyRun> runs;
  // With a reference factor: one symplectic Euler run per mesh size at that fraction of
  // its stable bound, and every run's error is against it (the time-stepping error
  // alone: the spatial error, common to both, cancels).
  std::vector<StudyRun> references;
  std::vector<StudyOrder> orders;
};

Study runStudy(const Scene& scene, const std::vector<sim::Integrator>& integrators, const std::vector<double>& factors,
               const std::vector<double>& meshSizes, bool quiet, const ProbeSettings& base = {},
               double referenceFactor = 0);

struct StableStep {
  sim::Integrator integrator;
  double meshSize = 0;
  double measuredFactor = 0;  // largest stable step / World::stableStepBound(); 0: none found
  double bound = 0;           // World::stableStepBound().step, s
  long long steps = 0;        // steps each trial ran
  std::string note;
};

// Bisection on the step factor: a trial is stable when `steps` steps (all modes
// seeded above rounding) end without the stability monitor stopping them.
StableStep measureStableStep(const Scene& scene, sim::Integrator integrator, double meshSize, long long steps,
                             const ProbeSettings& base = {});

// Least-squares slope of log(y) against log(x) over the points with y > 0.
double logLogSlope(const std::vector<double>& x, const std::vector<double>& y, int* used = nullptr);

}  // namespace fracture::app
