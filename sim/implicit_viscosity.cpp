#include "sim/implicit_viscosity.hpp"
#include "sim/task_grain.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace fracture::sim {

namespace {

// Nodes per reduction chunk. Partial sums are per chunk (each summed in node order) and
// the chunks are added in chunk order: the same bits for any thread count.
constexpr std::size_t kChunk = 1024;

// Nodes that take part in the solve: free ones with mass (a node with no element has none).
inline bool active(const TetMesh& mesh, std::size_t n) { return !mesh.fixed[n] && mesh.mass[n] > 0; }

// Runs fn(begin, end) over each chunk of [0, n) in parallel and returns the sums of the
// K doubles fn returns, each added in chunk order.
template <int K, class Fn>
std::array<double, K> chunkedSums(std::size_t n, std::vector<double>& partial, Fn fn) {
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  partial.assign(K * chunks, 0.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t c = r.begin(); c < r.end(); ++c) {
      const std::array<double, K> p = fn(c * kChunk, std::min(n, (c + 1) * kChunk));
      for (int k = 0; k < K; ++k) partial[K * c + k] = p[k];
    }
  });
  std::array<double, K> sum{};
  for (std::size_t c = 0; c < chunks; ++c)
    for (int k = 0; k < K; ++k) sum[k] += partial[K * c + k];
  return sum;
}

// Caches F for the damping operator and builds the block-Jacobi preconditioner: the
// inverse of each free node's 3x3 diagonal block of M + h D (implicit_viscosity.hpp),
// summed over its elements in incidence order.
void prepareSystem(const TetMesh& mesh, const Materials& mats, double h, const ElementBlocks& blocks,
                   ViscousSolveScratch& ws) {
  const std::size_t ne = mesh.elementCount(), nn = mesh.nodeCount();
  ws.cornerBlock.resize(ne * 4 * 6);
  ws.cornerForce.resize(ne * 4);
  ws.damping.prepare(mesh, mats, blocks, ws.cornerBlock.data());
  ws.blockInverse.resize(nn);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nn, nodesPerTask()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t n = r.begin(); n < r.end(); ++n) {
      if (!active(mesh, n)) {
        ws.blockInverse[n].setZero();
        continue;
      }
      double s[6] = {0, 0, 0, 0, 0, 0};
      for (int32_t k = mesh.incidenceStart[n]; k < mesh.incidenceStart[n + 1]; ++k) {
        const double* b = &ws.cornerBlock[static_cast<std::size_t>(mesh.incidence[k]) * 6];
        for (int i = 0; i < 6; ++i) s[i] += b[i];
      }
      Mat3 block;
      block << s[0], s[3], s[4], s[3], s[1], s[5], s[4], s[5], s[2];
      block *= h;
      block.diagonal().array() += mesh.mass[n];
      ws.blockInverse[n] = block.inverse();  // symmetric positive definite: m_n > 0
    }
  });
}

// q = (M + h D) p on free nodes, 0 on fixed ones; returns p . q. The element pass
// writes -D p per corner; one node pass gathers it in incidence order (as
// addViscousForces does) and forms q and the dot product.
double applySystem(const TetMesh& mesh, double h, const ElementBlocks& blocks, const std::vector<Vec3>& p,
                   ViscousSolveScratch& ws) {
  ws.damping.apply(blocks, p.data(), ws.cornerForce.data());
  return chunkedSums<1>(mesh.nodeCount(), ws.partial, [&](std::size_t b, std::size_t e) {
    double sum = 0;
    for (std::size_t n = b; n < e; ++n) {
      if (!active(mesh, n)) {
        ws.q[n] = Vec3::Zero();
        continue;
      }
      Vec3 f = Vec3::Zero();  // -D p at node n
      for (int32_t k = mesh.incidenceStart[n]; k < mesh.incidenceStart[n + 1]; ++k) f += ws.cornerForce[mesh.incidence[k]];
      ws.q[n] = mesh.mass[n] * p[n] - h * f;
      sum += p[n].dot(ws.q[n]);
    }
    return std::array<double, 1>{sum};
  })[0];
}

// The warm start: the velocity change of a step is mostly a smooth function of time,
// sampled every step (a rigid part's is exactly h g; the rest changes over many steps at
// the stable step), so the polynomial through the last steps' answers, each divided by
// its own step and taken at the next, starts conjugate gradients far closer than 0.
// With the last k answers dv_j (j = 1 the latest) it is
//   dv_0 ~ h sum_j (-1)^(j+1) C(k, j) dv_j / h_j,
// exact for a dv / h that is a polynomial of degree k - 1 in the step count.
//
// Not every node's answer is smooth. A node that a contact's damper or friction holds at
// its cap can chatter at the step's own frequency, its dv changing sign every step; the
// quadratic through answers +a, -a, +a (the latest last) gives 7a where -a comes, and
// one such node of a 0.25 g chip made the whole guess worse than 0 on almost every step
// of glass_slab.yaml's second half (then CG starts from 0: 42 iterations where 6 did
// before). So each node takes, of three predictions, the one that would have foreseen
// its latest answer best from the answers before it:
//  - smooth: the polynomial through the older answers (one degree lower), taken at the
//    latest step; ahead, the polynomial through all of them, as above;
//  - alternating: the answer two steps back (dv_1 ~ dv_3 h_1 / h_3); ahead, dv_2 h / h_2;
//  - zero.
// A smooth node keeps the polynomial (where it predicted the latest answer better than
// both others). Nodes added since (splits append them) start from fewer answers (with
// one, the polynomial; with two, smooth or zero), new ones at 0. The answer is the same
// to the tolerance whatever the start; only the iterations differ (measured in
// docs/integrators.md, "Imex", the warm start).
bool warmStart(const TetMesh& mesh, double h, const ViscousSolveScratch& ws, std::vector<Vec3>& dv) {
  const std::size_t k = ws.history.size();
  if (k == 0 || ws.history[0].dv.size() > mesh.nodeCount()) return false;
  // [answers used][j]: ahead, the polynomial through `used` answers taken at h; back,
  // through answers 2..used + 1 taken at the latest answer's step.
  std::array<std::array<double, kWarmStartDepth>, kWarmStartDepth + 1> ahead{}, back{};
  for (std::size_t used = 1; used <= k; ++used) {
    double binomial = 1;  // C(used, j)
    for (std::size_t j = 1; j <= used; ++j) {
      binomial = binomial * double(used - j + 1) / double(j);
      const double sign = j % 2 ? 1.0 : -1.0;
      ahead[used][j - 1] = sign * binomial * h / ws.history[j - 1].h;
      if (used < k) back[used][j - 1] = sign * binomial * ws.history[0].h / ws.history[j].h;
    }
  }
  // The alternating prediction's step ratios: back (dv_3 taken at the latest step) and ahead.
  const double alternateBack = k >= 3 ? ws.history[0].h / ws.history[2].h : 0.0;
  const double alternateAhead = k >= 2 ? h / ws.history[1].h : 0.0;
  const std::size_t kept = ws.history[0].dv.size();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, kept, 2048), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t n = r.begin(); n < r.end(); ++n) {
      dv[n] = Vec3::Zero();
      if (!active(mesh, n)) continue;
      std::size_t used = 0;  // answers that know node n: the history only grows in nodes
      while (used < k && n < ws.history[used].dv.size()) ++used;
      if (used >= 2) {
        const Vec3& latest = ws.history[0].dv[n];
        Vec3 foreseen = Vec3::Zero();
        for (std::size_t j = 0; j + 1 < used; ++j) foreseen += back[used - 1][j] * ws.history[j + 1].dv[n];
        const double smooth = (latest - foreseen).squaredNorm(), zero = latest.squaredNorm();
        const double alternating = used >= 3 ? (latest - alternateBack * ws.history[2].dv[n]).squaredNorm()
                                             : std::numeric_limits<double>::infinity();
        if (!(smooth < zero && smooth <= alternating)) {
          if (alternating < zero) dv[n] = alternateAhead * ws.history[1].dv[n];
          continue;  // else zero
        }
      }
      for (std::size_t j = 0; j < used; ++j) dv[n] += ahead[used][j] * ws.history[j].dv[n];
    }
  });
  return true;
}

// Keeps this step's answer for the next steps' warm start (latest first).
void remember(const TetMesh& mesh, double h, const std::vector<Vec3>& dv, ViscousSolveScratch& ws) {
  if (ws.history.size() < kWarmStartDepth) ws.history.emplace_back();
  std::rotate(ws.history.rbegin(), ws.history.rbegin() + 1, ws.history.rend());  // the oldest comes first
  ws.history[0].dv.assign(dv.begin(), dv.begin() + static_cast<std::ptrdiff_t>(mesh.nodeCount()));
  ws.history[0].h = h;
}

}  // namespace

ViscousSolve solveViscousStep(const TetMesh& mesh, const Materials& m, double h, const std::vector<Vec3>& hf,
                              ForceScratch& scratch, ViscousSolveScratch& ws, std::vector<Vec3>& dv, double tolerance,
                              int maxIterations) {
  const std::size_t nn = mesh.nodeCount();
  ViscousSolve out;
  dv.assign(nn, Vec3::Zero());
  ws.r.resize(nn), ws.z.resize(nn), ws.p.resize(nn), ws.q.resize(nn);
  scratch.blocks.refresh(mesh);  // current after the step's force pass: a version check
  prepareSystem(mesh, m, h, scratch.blocks, ws);
  // |b|_{M^-1}^2, b = h f on free nodes: the scale the tolerance is relative to.
  const double bNormSq = chunkedSums<1>(nn, ws.partial, [&](std::size_t b, std::size_t e) {
    double norm = 0;
    for (std::size_t n = b; n < e; ++n)
      if (active(mesh, n)) norm += hf[n].squaredNorm() / mesh.mass[n];
    return std::array<double, 1>{norm};
  })[0];
  if (!(bNormSq > 0)) {
    out.converged = std::isfinite(bNormSq);
    remember(mesh, h, dv, ws);
    return out;
  }
  const double bNorm = std::sqrt(bNormSq);
  // The start: the last answers extrapolated (warmStart), else 0. r = b - A dv.
  const bool warm = warmStart(mesh, h, ws, dv);
  if (warm) applySystem(mesh, h, scratch.blocks, dv, ws);
  auto residualFrom = [&](bool fromGuess) {
    return chunkedSums<2>(nn, ws.partial, [&](std::size_t b, std::size_t e) {
      double norm = 0, dotRZ = 0;
      for (std::size_t n = b; n < e; ++n) {
        ws.r[n] = !active(mesh, n) ? Vec3::Zero() : fromGuess ? Vec3(hf[n] - ws.q[n]) : hf[n];
        ws.z[n] = ws.blockInverse[n] * ws.r[n];
        ws.p[n] = ws.z[n];
        if (active(mesh, n)) norm += ws.r[n].squaredNorm() / mesh.mass[n];
        dotRZ += ws.r[n].dot(ws.z[n]);
      }
      return std::array<double, 2>{norm, dotRZ};
    });
  };
  std::array<double, 2> start = residualFrom(warm);  // |r|_{M^-1}^2, r . z
  if (warm && !(start[0] < bNormSq)) {  // the guess is no better than 0: start from 0
    dv.assign(nn, Vec3::Zero());
    start = residualFrom(false);
  }
  out.residual = std::sqrt(start[0]) / bNorm;
  if (out.residual <= tolerance) {  // the guess already solves it
    remember(mesh, h, dv, ws);
    return out;
  }
  double rz = start[1];
  out.converged = false;
  for (int it = 1; it <= maxIterations; ++it) {
    const double pq = applySystem(mesh, h, scratch.blocks, ws.p, ws);
    if (!(pq > 0)) break;  // A is positive definite: only a non-finite state gets here
    const double alpha = rz / pq;
    // dv += alpha p, r -= alpha q, z = P r; sums r . z and |r|_{M^-1}^2.
    const auto [rzNew, rNormSq] = chunkedSums<2>(nn, ws.partial, [&](std::size_t b, std::size_t e) {
      double dotRZ = 0, norm = 0;
      for (std::size_t n = b; n < e; ++n) {
        dv[n] += alpha * ws.p[n];
        ws.r[n] -= alpha * ws.q[n];
        ws.z[n] = ws.blockInverse[n] * ws.r[n];
        dotRZ += ws.r[n].dot(ws.z[n]);
        if (active(mesh, n)) norm += ws.r[n].squaredNorm() / mesh.mass[n];
      }
      return std::array<double, 2>{dotRZ, norm};
    });
    out.iterations = it;
    out.residual = std::sqrt(rNormSq) / bNorm;
    if (out.residual <= tolerance) {
      out.converged = true;
      break;
    }
    if (!std::isfinite(out.residual)) break;
    const double beta = rzNew / rz;
    rz = rzNew;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nn, 2048), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t n = r.begin(); n < r.end(); ++n) ws.p[n] = ws.z[n] + beta * ws.p[n];
    });
  }
  remember(mesh, h, dv, ws);
  return out;
}

}  // namespace fracture::sim
