#include "sim/separation_tensor.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <limits>
#include <cmath>
#include <functional>

#include "sim/blocked_force_split.hpp"
#include "sim/internal_force.hpp"
#include "sim/separation_bound.hpp"
#include "sim/task_grain.hpp"

namespace fracture::sim {

namespace {

constexpr int kRow[6] = {0, 1, 2, 0, 0, 1}, kCol[6] = {0, 1, 2, 1, 2, 2};

// m(t) - m(c) entry by entry, the same operations as outerOverNorm(t) - outerOverNorm(c).
void outerDifference(const Vec3& t, const Vec3& c, double* out) {
  const double nt = t.norm(), nc = c.norm();
  for (int k = 0; k < 6; ++k) {
    const int i = kRow[k], j = kCol[k];
    const double a = nt > 0 ? (t[i] * t[j]) / nt : 0.0;
    const double b = nc > 0 ? (c[i] * c[j]) / nc : 0.0;
    out[k] = a - b;
  }
}

// Splits the elements in scratch.elements (ids, ascending) into scratch.tensile and
// scratch.compressive, each material's elements with their material (the one kernel every
// pass shares, blocked_force_split.hpp); in parallel chunks when `parallel`. An element's
// result does not depend on its lane or chunk, so any thread count gives the same bits.
void splitElements(const TetMesh& mesh, const Materials& m, SeparationScratch& s, bool parallel) {
  const bool viscous = m.anyViscous();
  const std::size_t ne = mesh.elementCount();
  s.tensile.resize(ne * 4);
  s.compressive.resize(ne * 4);
  s.outer.resize(ne * 4);
  constexpr std::size_t kChunk = 256;  // elements a call of the split takes
  auto run = [&](const Material& mat, const int32_t* list, std::size_t count) {
    if (!parallel || count <= kChunk) {
      blockedForceSplit(mesh, mat, viscous, list, count, true, s.tensile.data(), s.compressive.data(), s.outer.data());
      return;
    }
    const std::size_t chunksPerTask = std::max<std::size_t>(1, elementsPerTask() / kChunk);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, (count + kChunk - 1) / kChunk, chunksPerTask), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t chunk = r.begin(); chunk < r.end(); ++chunk) {
        const std::size_t from = chunk * kChunk;
        blockedForceSplit(mesh, mat, viscous, list + from, std::min<std::size_t>(kChunk, count - from), true,
                          s.tensile.data(), s.compressive.data(), s.outer.data());
      }
    });
  };
  if (m.single()) {
    run(m[0], s.elements.data(), s.elements.size());
    return;
  }
  // Several materials: each one's elements in a run of their own, in ascending order.
  for (std::size_t k = 0; k < m.size(); ++k) {
    s.byMaterial.clear();
    for (int32_t e : s.elements)
      if (mesh.elementMaterial(e) == k) s.byMaterial.push_back(e);
    run(m[k], s.byMaterial.data(), s.byMaterial.size());
  }
}

// Per-node sums of the corner contributions, in incidence order.
struct NodeSums {
  Vec3 tensile = Vec3::Zero(), compressive = Vec3::Zero();
  double outer[6] = {0, 0, 0, 0, 0, 0};
  void add(const SeparationScratch& s, std::size_t k) {
    tensile += s.tensile[k];
    compressive += s.compressive[k];
    for (int i = 0; i < 6; ++i) outer[i] += s.outer[k].entry[i];
  }
};

// eq. 32 from the gathered sums; one function so every pass rounds alike.
Mat3 finishSeparation(const NodeSums& s) {
  Mat3 outerSum;
  for (int k = 0; k < 6; ++k) outerSum(kRow[k], kCol[k]) = outerSum(kCol[k], kRow[k]) = s.outer[k];
  return 0.5 * (outerSum - outerOverNorm(s.tensile) + outerOverNorm(s.compressive));
}

}  // namespace

Mat3 outerOverNorm(const Vec3& a) {
  const double n = a.norm();
  if (!(n > 0)) return Mat3::Zero();
  return (a * a.transpose()) / n;
}

Mat3 paperStress(const TetMesh& mesh, const Materials& m, std::size_t e) {
  // sigma = 2 (S + Sv): the paper's strain has no 1/2 (docs/method.md sec. 2).
  return 2.0 * secondPiolaStress(deformationGradient(mesh, e), deformationRate(mesh, e), m[mesh.elementMaterial(e)]);
}

StressSplit splitStress(const Mat3& sigma) {
  // A repeated eigenvalue gets an orthonormal basis of its space from the solver;
  // the split is the same for any such basis since both parts are spectral functions.
  // The closed-form 3x3 solver: 1.6x faster than the iterative one on the whole check,
  // at a relative error of about 1e-9 when eigenvalues coincide (see the tests).
  Eigen::SelfAdjointEigenSolver<Mat3> es;
  es.computeDirect(sigma);
  const Vec3 v = es.eigenvalues();
  const Mat3& n = es.eigenvectors();  // unit columns, so m(n_i) = n_i n_i^T
  StressSplit out{Mat3::Zero(), Mat3::Zero()};
  for (int i = 0; i < 3; ++i) {
    const Mat3 nn = n.col(i) * n.col(i).transpose();
    if (v[i] > 0)
      out.tensile += v[i] * nn;
    else
      out.compressive += v[i] * nn;
  }
  return out;
}

ElementForceSplit elementForceSplit(const TetMesh& mesh, const Materials& m, std::size_t e) {
  // The blocked split for one element: the bits every pass gives it.
  const int32_t id = static_cast<int32_t>(e);
  Vec3 tensile[4], compressive[4];
  blockedForceSplit(mesh, m[mesh.elementMaterial(e)], m.anyViscous(), &id, 1, false, tensile, compressive);
  ElementForceSplit out;
  for (int c = 0; c < 4; ++c) out.tensile.col(c) = tensile[c], out.compressive.col(c) = compressive[c];
  return out;
}

void separationTensors(const TetMesh& mesh, const Materials& m, SeparationScratch& scratch,
                       std::vector<Mat3>& zeta) {
  const std::size_t ne = mesh.elementCount();
  const std::size_t nn = mesh.nodeCount();
  zeta.resize(nn);
  scratch.elements.resize(ne);
  for (std::size_t e = 0; e < ne; ++e) scratch.elements[e] = static_cast<int32_t>(e);
  splitElements(mesh, m, scratch, true);
  // Gather in incidence order (sorted by element): the same sums for any thread count.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nn, nodesPerTask()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t n = r.begin(); n < r.end(); ++n) {
      NodeSums sums;
      for (int32_t k = mesh.incidenceStart[n]; k < mesh.incidenceStart[n + 1]; ++k) sums.add(scratch, mesh.incidence[k]);
      zeta[n] = finishSeparation(sums);
    }
  });
}

std::size_t screenedSeparationTensors(const TetMesh& mesh, const Materials& m, double threshold,
                                      SeparationScratch& scratch, std::vector<Mat3>& zeta,
                                      std::vector<uint8_t>& computed) {
  return screenedSeparationTensors(mesh, m, threshold, scratch, scratch.blocks, zeta, computed);
}

std::size_t screenedSeparationTensors(const TetMesh& mesh, const Materials& m, double threshold,
                                      SeparationScratch& scratch, ElementBlocks& blocks, std::vector<Mat3>& zeta,
                                      std::vector<uint8_t>& computed) {
  return screenedSeparationTensors(mesh, m, nullptr, threshold, scratch, blocks, zeta, computed);
}

namespace {
std::size_t screened(const TetMesh& mesh, const Materials& m, const double* perNodeThreshold, double threshold,
                     SeparationScratch& scratch, ElementBlocks& blocks, ForceScratch* forces, std::vector<Mat3>& zeta,
                     std::vector<uint8_t>& computed);
}  // namespace

std::size_t screenedSeparationTensors(const TetMesh& mesh, const Materials& m, const double* perNodeThreshold,
                                      double threshold, SeparationScratch& scratch, ElementBlocks& blocks,
                                      std::vector<Mat3>& zeta, std::vector<uint8_t>& computed) {
  return screened(mesh, m, perNodeThreshold, threshold, scratch, blocks, nullptr, zeta, computed);
}

std::size_t screenedSeparationTensors(const TetMesh& mesh, const Materials& m, const double* perNodeThreshold,
                                      double threshold, SeparationScratch& scratch, ForceScratch& forces,
                                      std::vector<Mat3>& zeta, std::vector<uint8_t>& computed) {
  return screened(mesh, m, perNodeThreshold, threshold, scratch, forces.blocks, &forces, zeta, computed);
}

namespace {
std::size_t screened(const TetMesh& mesh, const Materials& m, const double* perNodeThreshold, double threshold,
                     SeparationScratch& scratch, ElementBlocks& blocks, ForceScratch* forces, std::vector<Mat3>& zeta,
                     std::vector<uint8_t>& computed) {
  const std::size_t ne = mesh.elementCount();
  const std::size_t nn = mesh.nodeCount();
  scratch.cornerBound.resize(ne * 4);
  zeta.resize(nn);
  computed.resize(nn);
  blocks.refresh(mesh);
  const bool viscous = m.anyViscous();
  Vec3* passForce = nullptr;
  double* passJacobian = nullptr;
  if (forces) {  // the next force pass, evaluated here (ForcesAhead)
    forces->ahead.valid = false;
    forces->cornerForce.resize(ne * 4);
    forces->jacobian.resize(ne);
    passForce = forces->cornerForce.data();
    passJacobian = forces->jacobian.data();
  }
  // The screen's corner forces: the force pass's own when they are the same numbers
  // (St. Venant-Kirchhoff), else an array of their own.
  Vec3* boundForce = passForce;
  if (!passForce || !boundForceIsPassForce(m)) {
    scratch.boundForce.resize(ne * 4);
    boundForce = scratch.boundForce.data();
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks.blocks, blocksPerTask()), [&](const tbb::blocked_range<std::size_t>& r) {
    blockedSeparationBound(viscous, blocks, r.begin(), r.end(), mesh.world.data(), mesh.velocity.data(), m,
                           scratch.cornerBound.data(), boundForce, passForce, passJacobian);
  });
  if (forces) forces->ahead.record(mesh, m, viscous);
  // A relative margin far above rounding keeps the screen conservative.
  auto screen = [&](std::size_t n) { return (perNodeThreshold ? perNodeThreshold[n] : threshold) * (1 - 1e-9); };
  // Zeta is zeroed here at every node the screen clears (in parallel, so a quiet body
  // pays no serial pass); and whether any node is kept (an OR: the same for any threads).
  std::atomic<bool> anyKept{false};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nn, nodesPerTask()), [&](const tbb::blocked_range<std::size_t>& r) {
    bool kept = false;
    for (std::size_t n = r.begin(); n < r.end(); ++n) {
      computed[n] = nodeSeparationBound(mesh, scratch.cornerBound.data(), boundForce, n) > screen(n);
      kept = kept || computed[n];
      if (!computed[n]) zeta[n] = Mat3::Zero();
    }
    if (kept) anyKept.store(true, std::memory_order_relaxed);
  });
  if (!anyKept.load()) return 0;
  // The elements at a kept node, ascending (a serial scan of bytes: cheap next to the bound).
  scratch.elements.clear();
  for (std::size_t e = 0; e < ne; ++e) {
    const Tet& t = mesh.elements[e];
    if (computed[t[0]] | computed[t[1]] | computed[t[2]] | computed[t[3]])
      scratch.elements.push_back(static_cast<int32_t>(e));
  }
  const std::size_t decomposed = scratch.elements.size();
  splitElements(mesh, m, scratch, true);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nn, nodesPerTask()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t n = r.begin(); n < r.end(); ++n) {
      if (computed[n]) {
        // A second screen with the exact forces: lambda_max(zeta) <= 1/2 (sum |f+| + |F-|)
        // (eq. 32 without its negative semidefinite terms). Only nodes it cannot clear get
        // the outer products and their sums.
        double tensileNorms = 0;
        Vec3 compressiveSum = Vec3::Zero();
        for (int32_t k = mesh.incidenceStart[n]; k < mesh.incidenceStart[n + 1]; ++k) {
          tensileNorms += scratch.outer[mesh.incidence[k]].tensileNorm;  // |f+|, Eigen's norm's bits
          compressiveSum += scratch.compressive[mesh.incidence[k]];
        }
        if (!(0.5 * (tensileNorms + compressiveSum.norm()) > screen(n))) computed[n] = 0;
      }
      if (!computed[n]) {
        zeta[n] = Mat3::Zero();
        continue;
      }
      NodeSums sums;
      for (int32_t k = mesh.incidenceStart[n]; k < mesh.incidenceStart[n + 1]; ++k) sums.add(scratch, mesh.incidence[k]);
      zeta[n] = finishSeparation(sums);
    }
  });
  return decomposed;
}

}  // namespace

Mat3 nodeSeparationTensor(const TetMesh& mesh, const Materials& m, int32_t node) {
  NodeSums sums;
  for (int32_t k = mesh.incidenceStart[node]; k < mesh.incidenceStart[node + 1]; ++k) {
    const int32_t ec = mesh.incidence[k];
    const ElementForceSplit split = elementForceSplit(mesh, m, ec / 4);  // the bits every pass gives it
    const Vec3 t = split.tensile.col(ec % 4), c = split.compressive.col(ec % 4);
    sums.tensile += t;
    sums.compressive += c;
    double outer[6];
    outerDifference(t, c, outer);
    for (int i = 0; i < 6; ++i) sums.outer[i] += outer[i];
  }
  return finishSeparation(sums);
}

PrincipalValue largestEigenpair(const Mat3& zeta) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(zeta);
  PrincipalValue p;
  p.value = es.eigenvalues()[2];  // ascending order
  p.direction = es.eigenvectors().col(2).normalized();
  return p;
}

double largestEigenvalueBound(const Mat3& zeta) {
  double bound = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    double r = zeta(i, i);
    for (int j = 0; j < 3; ++j)
      if (j != i) r += std::abs(zeta(i, j));
    bound = std::max(bound, r);
  }
  return bound;
}

}  // namespace fracture::sim
