#include "sim/internal_force.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "sim/block_stress.hpp"
#include "sim/blocked_force_kernel.hpp"
#include "sim/task_grain.hpp"

namespace fracture::sim {

namespace {

inline Mat3 gather3x4(const std::vector<Vec3>& x, const Tet& t, const ShapeGradients& g) {
  // sum_i x_i g_i^T: P * beta for P = [x0 x1 x2 x3]
  return x[t[0]] * g.row(0) + x[t[1]] * g.row(1) + x[t[2]] * g.row(2) + x[t[3]] * g.row(3);
}

inline Mat3 isotropic(const Mat3& e, double lam, double twoMu) {
  Mat3 s = twoMu * e;
  s.diagonal().array() += lam * e.trace();
  return s;
}

// Sums element corner contributions into nodes in incidence order (deterministic).
void gatherCorners(const TetMesh& mesh, const std::vector<Vec3>& corner, std::vector<Vec3>& out) {
  const std::size_t nn = mesh.nodeCount();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nn, nodesPerTask()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t n = r.begin(); n < r.end(); ++n) {
      Vec3 sum = Vec3::Zero();
      for (int32_t k = mesh.incidenceStart[n]; k < mesh.incidenceStart[n + 1]; ++k) sum += corner[mesh.incidence[k]];
      out[n] += sum;
    }
  });
}

}  // namespace

Mat3 deformationGradient(const TetMesh& mesh, std::size_t e) {
  return gather3x4(mesh.world, mesh.elements[e], mesh.beta[e]);
}

Mat3 deformationRate(const TetMesh& mesh, std::size_t e) {
  return gather3x4(mesh.velocity, mesh.elements[e], mesh.beta[e]);
}

Mat3 cofactor(const Mat3& F) {
  Mat3 c;
  c.col(0) = F.col(1).cross(F.col(2));
  c.col(1) = F.col(2).cross(F.col(0));
  c.col(2) = F.col(0).cross(F.col(1));
  return c;
}

namespace {
inline Mat3 viscousStress(const Mat3& F, const Mat3& Fdot, const Material& m) {
  const Mat3 ftfd = F.transpose() * Fdot;
  return isotropic(0.5 * (ftfd + ftfd.transpose()), m.phi, 2 * m.psi);
}
inline double neoHookeanLambda(const Material& m) { return m.lambda + m.mu; }
}  // namespace

Mat3 secondPiolaStress(const Mat3& F, const Mat3& Fdot, const Material& m) {
  if (m.model == ElasticModel::StableNeoHookean) {
    // S = F^-1 P with J floored (block_stress.hpp, kStressJacobianFloor).
    const Mat3 c = cofactor(F);
    const double j = F.determinant();
    const double coef = neoHookeanLambda(m) * (j - 1) - m.mu;
    Mat3 s = (coef / std::max(j, kStressJacobianFloor)) * (c.transpose() * c);
    s.diagonal().array() += m.mu;
    return s + viscousStress(F, Fdot, m);
  }
  const Mat3 e = 0.5 * (F.transpose() * F - Mat3::Identity());
  const Mat3 ftfd = F.transpose() * Fdot;
  const Mat3 edot = 0.5 * (ftfd + ftfd.transpose());
  return isotropic(e, m.lambda, 2 * m.mu) + isotropic(edot, m.phi, 2 * m.psi);
}

Mat3 firstPiolaStress(const Mat3& F, const Mat3& Fdot, const Material& m) {
  if (m.model == ElasticModel::StableNeoHookean)
    return m.mu * F + (neoHookeanLambda(m) * (F.determinant() - 1) - m.mu) * cofactor(F) +
           F * viscousStress(F, Fdot, m);
  return F * secondPiolaStress(F, Fdot, m);
}

double elementEnergy(const Mat3& F, double volume, const Material& m) {
  if (m.model == ElasticModel::StableNeoHookean) {
    const double j1 = F.determinant() - 1;
    return volume * (0.5 * m.mu * (F.squaredNorm() - 3) - m.mu * j1 + 0.5 * neoHookeanLambda(m) * j1 * j1);
  }
  const Mat3 e = 0.5 * (F.transpose() * F - Mat3::Identity());
  const double tr = e.trace();
  return volume * (0.5 * m.lambda * tr * tr + m.mu * e.squaredNorm());
}

namespace {
ForcePassSummary summarize(const std::vector<double>& jacobian, std::size_t ne) {
  // The first smallest det F, and the first non-finite one, per chunk of elements in
  // parallel; the chunks are then met in order, so the answer is the serial scan's on
  // any number of threads. A NaN never takes part in a comparison (`j < min` is false
  // for it), so a non-finite element cannot hide the ones after it, or they it.
  constexpr std::size_t kChunk = 4096;
  const std::size_t chunks = (ne + kChunk - 1) / kChunk;
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  struct Part {
    double min = 1;
    std::size_t minElement = 0, nonFinite = kNone;
  };
  std::vector<Part> part(chunks);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t c = r.begin(); c < r.end(); ++c) {
      Part p;
      for (std::size_t e = c * kChunk, end = std::min(ne, e + kChunk); e < end; ++e) {
        const double j = jacobian[e];
        if (!std::isfinite(j)) {
          if (p.nonFinite == kNone) p.nonFinite = e;
        } else if (j < p.min) {
          p.min = j, p.minElement = e;
        }
      }
      part[c] = p;
    }
  });
  ForcePassSummary sum;
  std::size_t nonFinite = kNone;
  for (const Part& p : part) {
    if (p.min < sum.minJacobian) sum.minJacobian = p.min, sum.minJacobianElement = p.minElement;
    if (nonFinite == kNone) nonFinite = p.nonFinite;
  }
  if (nonFinite != kNone) {  // reported as the smallest: the monitor stops on it first
    sum.finite = false;
    sum.minJacobian = jacobian[nonFinite];
    sum.minJacobianElement = nonFinite;
  }
  return sum;
}

}  // namespace

namespace {
constexpr std::size_t kConstants = 5;
std::array<double, kConstants> materialConstants(const Material& m) {
  return {double(int(m.model)), m.lambda, m.mu, m.phi, m.psi};
}
template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
}  // namespace

void ForcesAhead::record(const TetMesh& mesh, const Materials& m, bool isViscous) {
  version = mesh.version;
  elements = mesh.elementCount();
  viscous = isViscous;
  world = mesh.world;
  if (viscous) velocity = mesh.velocity;
  else velocity.clear();
  constants.clear();
  for (std::size_t i = 0; i < m.size(); ++i) {
    const auto c = materialConstants(m[i]);
    constants.insert(constants.end(), c.begin(), c.end());
  }
  valid = true;
}

bool ForcesAhead::matches(const TetMesh& mesh, const Materials& m, bool isViscous) const {
  if (!valid || version != mesh.version || viscous != isViscous || !sameBits(world, mesh.world)) return false;
  if (viscous && !sameBits(velocity, mesh.velocity)) return false;
  if (constants.size() != kConstants * m.size()) return false;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const auto c = materialConstants(m[i]);
    if (std::memcmp(c.data(), &constants[kConstants * i], sizeof c) != 0) return false;
  }
  return true;
}

bool ForcesAhead::staleElements(const TetMesh& mesh, const Materials& m, bool isViscous, std::size_t limit,
                                std::vector<int32_t>& out) const {
  out.clear();
  if (!valid || viscous != isViscous || constants.size() != kConstants * m.size()) return false;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const auto c = materialConstants(m[i]);
    if (std::memcmp(c.data(), &constants[kConstants * i], sizeof c) != 0) return false;
  }
  const std::size_t ne = mesh.elementCount(), nn = mesh.nodeCount();
  if (ne < elements || nn < world.size()) return false;
  if (version != mesh.version) {
    if (!mesh.changeLogCovers(version)) return false;
    const auto& log = mesh.changeLog;
    auto it = std::upper_bound(log.begin(), log.end(), version,
                               [](std::uint64_t v, const std::pair<std::uint64_t, int32_t>& x) { return v < x.first; });
    for (; it != log.end(); ++it) out.push_back(it->second);
  }
  for (std::size_t e = elements; e < ne; ++e) out.push_back(static_cast<int32_t>(e));  // appended (also logged)
  for (std::size_t n = 0; n < nn; ++n) {
    const bool moved = n >= world.size() || std::memcmp(&world[n], &mesh.world[n], sizeof(Vec3)) != 0 ||
                       (viscous && std::memcmp(&velocity[n], &mesh.velocity[n], sizeof(Vec3)) != 0);
    if (!moved) continue;
    for (int32_t k = mesh.incidenceStart[n]; k < mesh.incidenceStart[n + 1]; ++k) out.push_back(mesh.incidence[k] / 4);
    if (out.size() > 4 * limit + 64) return false;  // before sorting: a cap on the work
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out.size() <= limit;
}

ForcePassSummary addInternalForces(const TetMesh& mesh, const Materials& m, ForceScratch& s,
                                   std::vector<Vec3>& force) {
  const std::size_t ne = mesh.elementCount();
  const bool viscous = m.anyViscous();
  s.blocks.refresh(mesh);
  const bool aheadFits = s.cornerForce.size() == s.ahead.elements * 4 && s.jacobian.size() == s.ahead.elements;
  const bool reuse = aheadFits && s.ahead.matches(mesh, m, viscous) && s.ahead.elements == ne;
  // A local change since (a split): rerun only the blocks of the elements it reached,
  // when they are at most an eighth of the mesh (beyond that the parallel full pass wins).
  const bool refresh = !reuse && aheadFits && s.ahead.staleElements(mesh, m, viscous, ne / 8, s.stale);
  s.ahead.valid = false;  // answered once; the arrays hold this pass's output either way
  if (reuse) {
    ++s.passesReused;
  } else if (refresh) {
    s.cornerForce.resize(ne * 4);
    s.jacobian.resize(ne);
    // Runs of consecutive blocks holding a stale element; the other lanes of a block are
    // rewritten with the bits they hold (the kernel works lane by lane).
    const std::vector<int32_t>& stale = s.stale;
    for (std::size_t i = 0; i < stale.size();) {
      const std::size_t first = std::size_t(stale[i]) / kBlock;
      std::size_t last = first;
      while (i < stale.size() && std::size_t(stale[i]) / kBlock <= last + 1) last = std::size_t(stale[i++]) / kBlock;
      blockedElementForces(viscous, s.blocks, first, last + 1, mesh.world.data(), mesh.velocity.data(), m,
                           s.cornerForce.data(), s.jacobian.data());
      s.elementsRefreshed += static_cast<long long>(std::min(ne, (last + 1) * kBlock) - first * kBlock);
    }
    ++s.passesRefreshed;
  } else {
    s.cornerForce.resize(ne * 4);
    s.jacobian.resize(ne);
    // blocksPerTask() blocks a task at most (sim/task_grain.hpp).
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, s.blocks.blocks, blocksPerTask()),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        blockedElementForces(viscous, s.blocks, r.begin(), r.end(), mesh.world.data(),
                                             mesh.velocity.data(), m, s.cornerForce.data(), s.jacobian.data());
                      });
  }
  gatherCorners(mesh, s.cornerForce, force);
  return summarize(s.jacobian, ne);
}

void addViscousForces(const TetMesh& mesh, const Materials& m, const std::vector<Vec3>& v, ForceScratch& s,
                      std::vector<Vec3>& force) {
  s.ahead.valid = false;  // cornerForce is rewritten below
  const std::size_t ne = mesh.elementCount();
  s.cornerForce.resize(ne * 4);
  s.jacobian.resize(ne);  // rewritten with the same det F values
  s.blocks.refresh(mesh);
  std::vector<Material> viscous;
  for (std::size_t i = 0; i < m.size(); ++i) {
    viscous.push_back(m[i]);
    viscous.back().lambda = viscous.back().mu = 0;
  }
  const std::vector<Material> rest(viscous.begin() + 1, viscous.end());
  const Materials view(viscous[0], rest);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, s.blocks.blocks, blocksPerTask()), [&](const tbb::blocked_range<std::size_t>& r) {
    blockedElementForces(true, s.blocks, r.begin(), r.end(), mesh.world.data(), v.data(), view, s.cornerForce.data(),
                         s.jacobian.data());
  });
  gatherCorners(mesh, s.cornerForce, force);
}

ForcePassSummary addInternalForcesReference(const TetMesh& mesh, const Materials& mats, ForceScratch& s,
                                            std::vector<Vec3>& force) {
  s.ahead.valid = false;  // cornerForce is rewritten below
  const std::size_t ne = mesh.elementCount();
  s.cornerForce.resize(ne * 4);
  s.jacobian.resize(ne);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, ne, elementsPerTask()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t e = r.begin(); e < r.end(); ++e) {
      const Tet& t = mesh.elements[e];
      const ShapeGradients& g = mesh.beta[e];
      const Mat3 F = gather3x4(mesh.world, t, g);
      const Mat3 Fdot = gather3x4(mesh.velocity, t, g);
      // eq. 27: f_i = -vol P beta_i, P = F S for St. Venant-Kirchhoff.
      const Eigen::Matrix<double, 3, 4> f =
          -mesh.volume[e] * firstPiolaStress(F, Fdot, mats[mesh.elementMaterial(e)]) * g.transpose();
      for (int c = 0; c < 4; ++c) s.cornerForce[e * 4 + c] = f.col(c);
      s.jacobian[e] = F.determinant();
    }
  });
  gatherCorners(mesh, s.cornerForce, force);
  return summarize(s.jacobian, ne);
}

void addInternalForceDifferential(const TetMesh& mesh, const Materials& mats, const std::vector<Vec3>& dx,
                                  const std::vector<Vec3>& dv, ForceScratch& s, std::vector<Vec3>& df) {
  s.ahead.valid = false;  // cornerForce is rewritten below
  const std::size_t ne = mesh.elementCount();
  s.cornerForce.resize(ne * 4);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, ne, elementsPerTask()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t e = r.begin(); e < r.end(); ++e) {
      const Tet& t = mesh.elements[e];
      const ShapeGradients& g = mesh.beta[e];
      const Mat3 F = gather3x4(mesh.world, t, g);
      const Mat3 Fdot = gather3x4(mesh.velocity, t, g);
      const Mat3 dF = gather3x4(dx, t, g);
      const Mat3 dFdot = gather3x4(dv, t, g);
      const Material& m = mats[mesh.elementMaterial(e)];
      if (m.model == ElasticModel::StableNeoHookean) {
        // dP = mu dF + lambda' (cof : dF) cof + coef dcof + d(F Sv); cof is quadratic in
        // F, so (cof(F + dF) - cof(F - dF)) / 2 is its differential exactly.
        const Mat3 c = cofactor(F);
        const Mat3 dc = 0.5 * (cofactor(F + dF) - cofactor(F - dF));
        const double coef = neoHookeanLambda(m) * (F.determinant() - 1) - m.mu;
        const Mat3 dRate = dF.transpose() * Fdot + F.transpose() * dFdot;
        const Mat3 dSv = isotropic(0.5 * (dRate + dRate.transpose()), m.phi, 2 * m.psi);
        const Mat3 dP = m.mu * dF + neoHookeanLambda(m) * c.cwiseProduct(dF).sum() * c + coef * dc +
                        dF * viscousStress(F, Fdot, m) + F * dSv;
        const Eigen::Matrix<double, 3, 4> f = -mesh.volume[e] * dP * g.transpose();
        for (int c4 = 0; c4 < 4; ++c4) s.cornerForce[e * 4 + c4] = f.col(c4);
        continue;
      }
      const Mat3 ftfd = F.transpose() * Fdot;
      const Mat3 S = isotropic(0.5 * (F.transpose() * F - Mat3::Identity()), m.lambda, 2 * m.mu) +
                     isotropic(0.5 * (ftfd + ftfd.transpose()), m.phi, 2 * m.psi);
      const Mat3 ftdf = F.transpose() * dF;
      const Mat3 dE = 0.5 * (ftdf + ftdf.transpose());
      const Mat3 dRate = dF.transpose() * Fdot + F.transpose() * dFdot;  // d(F^T Fdot)
      const Mat3 dEdot = 0.5 * (dRate + dRate.transpose());
      const Mat3 dS = isotropic(dE, m.lambda, 2 * m.mu) + isotropic(dEdot, m.phi, 2 * m.psi);
      const Eigen::Matrix<double, 3, 4> f = -mesh.volume[e] * (dF * S + F * dS) * g.transpose();
      for (int c = 0; c < 4; ++c) s.cornerForce[e * 4 + c] = f.col(c);
    }
  });
  gatherCorners(mesh, s.cornerForce, df);
}

}  // namespace fracture::sim
