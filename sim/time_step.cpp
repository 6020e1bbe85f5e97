#include "sim/time_step.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "sim/material.hpp"

namespace fracture::sim {

double elementOmegaSqBound(const ShapeGradients& g, double volume, const Material& m) {
  // Linear isotropic element stiffness: K[(i,a),(j,b)] =
  //   vol (lambda g_ia g_jb + mu g_ib g_ja + mu delta_ab g_i . g_j).
  Eigen::Matrix<double, 12, 12> k;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double gg = g.row(i).dot(g.row(j));
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          k(3 * i + a, 3 * j + b) =
              volume * (m.lambda * g(i, a) * g(j, b) + m.mu * g(i, b) * g(j, a) + (a == b ? m.mu * gg : 0.0));
    }
  const double lambdaMax = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>>(k, Eigen::EigenvaluesOnly)
                               .eigenvalues()
                               .maxCoeff();
  return lambdaMax / (m.density * volume / 4.0);
}

double elementOmegaSqCheapBound(const ShapeGradients& g, double volume, const Material& m) {
  const Mat3 M = g.transpose() * g;
  const double tr = M.trace();
  const double p = tr / 3;
  const double d0 = M(0, 0) - p, d1 = M(1, 1) - p, d2 = M(2, 2) - p;
  const double dev2 = d0 * d0 + d1 * d1 + d2 * d2 + 2 * (M(0, 1) * M(0, 1) + M(0, 2) * M(0, 2) + M(1, 2) * M(1, 2));
  const double mMax = std::min(tr, p + std::sqrt((2.0 / 3.0) * dev2));
  const double perVolume = 2 * m.mu * mMax + std::max(m.lambda, 0.0) * tr;
  // 1e-9 relative covers this and the eigen-solver's rounding, so the bound stays above
  // elementOmegaSqBound's value, not just above the exact eigenvalue.
  return (1 + 1e-9) * perVolume / (m.density / 4.0);
}

namespace {

using Mat2 = Eigen::Matrix2d;

// One step of the integrator on x'' = -w^2 x - 2 zeta w x', as a matrix on (x, v).
Mat2 amplification(Integrator integrator, double w, double zeta, double h) {
  const double k = w * w, c = 2 * zeta * w;
  Mat2 a;  // acceleration as a row: acc = a_x x + a_v v
  const double ax = -k, av = -c;
  switch (integrator) {
    // Imex: the damping here is the explicit part only (contact dampers, World::
    // stableStepBound); the implicit viscous term leaves the bound, since with it the
    // step is v' = (v - h w^2 x) / (1 + h c), x' = x + h v', stable for h^2 w^2 < 4 + 2 h c.
    case Integrator::Imex:
    case Integrator::SymplecticEuler: {
      // v' = v + h (ax x + av v); x' = x + h v'
      const double vx = h * ax, vv = 1 + h * av;
      a << 1 + h * vx, h * vv, vx, vv;
      return a;
    }
    case Integrator::ForwardEuler:
      a << 1, h, h * ax, 1 + h * av;
      return a;
    case Integrator::Taylor2: {
      // acc = ax x + av v; jerk = ax v + av acc
      const double jx = av * ax, jv = ax + av * av;
      a << 1 + h * h / 2 * ax, h + h * h / 2 * av, h * ax + h * h / 2 * jx, 1 + h * av + h * h / 2 * jv;
      return a;
    }
  }
  return Mat2::Identity();
}

bool stable(Integrator integrator, double w, double zeta, double h) {
  const auto eig = Eigen::EigenSolver<Mat2>(amplification(integrator, w, zeta, h), false).eigenvalues();
  // Symplectic Euler has |eigenvalue| = 1 exactly when undamped: allow rounding, but
  // little enough that the slow growth of undamped Taylor (1 + (w h)^4 / 8 per step)
  // counts as unstable for any usable step.
  return std::max(std::abs(eig[0]), std::abs(eig[1])) <= 1 + 1e-13;
}

}  // namespace

double oscillatorStableStep(Integrator integrator, double omega, double zeta, double minUsable) {
  if (omega <= 0) return std::numeric_limits<double>::infinity();
  // Search in units of 1/omega: every scheme here is unstable beyond w h = 4.
  double lo = 0, hi = 4.0 / omega;
  if (stable(integrator, omega, zeta, hi)) return hi;
  // A step below 1e-3 / w (thousands of steps per oscillation) is no usable step:
  // forward Euler and Taylor without damping are only "stable" below it by rounding.
  lo = minUsable > 0 ? std::min(minUsable, hi) : 1e-3 / omega;
  if (!stable(integrator, omega, zeta, lo)) return 0;
  for (int it = 0; it < 100 && hi - lo > 1e-14 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (stable(integrator, omega, zeta, mid) ? lo : hi) = mid;
  }
  return lo;
}

double symplecticStableStep(double omegaMax, double dampingTime) {
  if (omegaMax <= 0) return std::numeric_limits<double>::infinity();
  const double zeta = omegaMax * dampingTime / 2;
  return 2 / (omegaMax * (zeta + std::sqrt(1 + zeta * zeta)));
}

namespace {
double searchSystemStableStep(Integrator integrator, double omegaMax, double dampingTime);
}  // namespace

double systemStableStep(Integrator integrator, double omegaMax, double dampingTime) {
  // The search below takes about a millisecond (61 bisections of 2x2 eigenvalue
  // problems), and every step that remeshes asks again, almost always with the same
  // omegaMax (new elements are seldom the stiffest): remember the last few answers. A
  // pure function of its arguments, so a hit returns the same bits.
  struct Entry {
    Integrator integrator;
    double omega, dampingTime, step;
  };
  constexpr int kEntries = 4;
  thread_local Entry cache[kEntries];
  thread_local int filled = 0, next = 0;
  for (int i = 0; i < filled; ++i)
    if (cache[i].integrator == integrator && cache[i].omega == omegaMax && cache[i].dampingTime == dampingTime)
      return cache[i].step;
  const double step = searchSystemStableStep(integrator, omegaMax, dampingTime);
  cache[next] = {integrator, omegaMax, dampingTime, step};
  next = (next + 1) % kEntries;
  filled = std::min(filled + 1, kEntries);
  return step;
}

namespace {

double searchSystemStableStep(Integrator integrator, double omegaMax, double dampingTime) {
  if (omegaMax <= 0) return std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  // Modes from omega_max down six decades: below that the binding constraint of
  // forward Euler (h <= 2 zeta / w = dampingTime) no longer changes.
  for (int i = 0; i <= 60; ++i) {
    const double w = omegaMax * std::pow(10.0, -i / 10.0);
    // "Usable" is measured against the stiffest mode: with stiffness-proportional
    // damping forward Euler needs h <= dampingTime at every underdamped mode, which
    // for the slow modes is far below 1e-3 of their own period yet a fine step for
    // the system (it was reported as no step at all before).
    best = std::min(best, oscillatorStableStep(integrator, w, w * dampingTime / 2, 1e-3 / omegaMax));
    if (best == 0) break;
  }
  return best;
}

}  // namespace

}  // namespace fracture::sim
