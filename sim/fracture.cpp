#include "sim/fracture.hpp"

#include "sim/crack_front.hpp"
#include "sim/pinched_nodes.hpp"
#include "sim/task_grain.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <limits>

namespace fracture::sim {

namespace {

void accumulate(FractureStatistics& into, const FractureStatistics& add) {
  into.steps += add.steps;
  into.elementsScreened += add.elementsScreened;
  into.elementsChecked += add.elementsChecked;
  into.nodesFailed += add.nodesFailed;
  into.nodesSplit += add.nodesSplit;
  into.splitsRejected += add.splitsRejected;
  into.elementsAdded += add.elementsAdded;
  into.nodesAdded += add.nodesAdded;
  into.pinchesSeparated += add.pinchesSeparated;
  into.peakSeparationRatio = std::max(into.peakSeparationRatio, add.peakSeparationRatio);
  into.remeshSeconds += add.remeshSeconds;
}

// Deterministic order: largest eigenvalue first, node id breaking ties (docs/method.md sec. 6).
bool largestFirst(const FractureCandidate& a, const FractureCandidate& b) {
  return a.value != b.value ? a.value > b.value : a.node < b.node;
}

// One pass of splits over s.candidates (sorted), each tested against its threshold
// first: tau_n, or initiationFactor tau_n off the crack fronts of a cracked body.
bool splitPass(Body& body, std::size_t bodyIndex, double time, const FractureSettings& settings,
               FractureScratch& s, FractureStatistics& stats, std::vector<FractureEvent>& events, int& splits) {
  TetMesh& mesh = body.mesh;
  const Materials mat = body.materials();
  NodeThresholds& tau = s.thresholds;
  bool changed = false;
  for (const FractureCandidate& c : s.candidates) {
    if (settings.maxSplitsPerStep > 0 && splits >= settings.maxSplitsPerStep) break;
    PrincipalValue p = s.principal[c.node];
    if (s.dirty[c.node]) {  // its elements changed: recompute zeta before testing it
      const Mat3 zeta = nodeSeparationTensor(mesh, mat, c.node);
      stats.elementsChecked += mesh.incidenceStart[c.node + 1] - mesh.incidenceStart[c.node];
      p = largestEigenpair(zeta);
      if (!(p.value > tau[c.node])) continue;
    }
    // A new crack in a cracked body needs the higher initiation threshold.
    if (settings.initiationFactor > 1 && s.hasCrack && !(p.value > settings.initiationFactor * tau[c.node]) &&
        !onCrackFront(mesh, c.node))
      continue;
    ++stats.nodesFailed;
    const std::size_t elementsBefore = mesh.elementCount();
    const auto remeshStart = std::chrono::steady_clock::now();
    const NodeSplit split = splitNode(mesh, mat, c.node, p.direction, settings.remesh);
    stats.remeshSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - remeshStart).count();
    if (!split.split) {
      ++stats.splitsRejected;
      continue;
    }
    changed = true;
    // Kept equal to hasCrack(mesh), so a resumed run (which finds it from the mesh) agrees.
    if (settings.initiationFactor > 1 && !s.hasCrack) s.hasCrack = hasFractureFace(mesh, split.touchedElements);
    ++splits;
    s.dirty.resize(mesh.nodeCount(), 0);
    for (int32_t v : split.touchedNodes) s.dirty[v] = 1;
    tau.update(mesh, mat, split.touchedNodes);  // their elements changed: so did their share of area
    if (settings.separatePinched)
      s.pinchCandidates.insert(s.pinchCandidates.end(), split.touchedNodes.begin(), split.touchedNodes.end());
    if (settings.regrowthPasses > 0) s.touched.insert(s.touched.end(), split.touchedNodes.begin(), split.touchedNodes.end());
    const int added = static_cast<int>(mesh.elementCount() - elementsBefore);
    ++stats.nodesSplit;
    stats.elementsAdded += added;
    stats.nodesAdded += static_cast<long long>(split.newNodes.size());
    events.push_back({bodyIndex, time, c.node, split.nodeMinus, p.value, p.direction, mesh.world[c.node],
                      split.bisections, added});
  }
  return changed;
}

}  // namespace

bool fractureBody(Body& body, std::size_t bodyIndex, double time, const FractureSettings& settings,
                  FractureScratch& s, FractureStatistics& stats, std::vector<FractureEvent>& events) {
  TetMesh& mesh = body.mesh;
  const Materials mat = body.materials();
  if (!mat.anyBreakable() || mesh.elementCount() == 0) return false;
  NodeThresholds& tau = s.thresholds;
  tau.refresh(mesh, mat);

  // Only nodes whose cheap bound exceeds tau_n can fail; only their elements are decomposed.
  stats.elementsScreened += static_cast<long long>(mesh.elementCount());
  stats.elementsChecked += static_cast<long long>(screenedSeparationTensors(
      mesh, mat, tau.perNode(), tau.uniformValue(), s.separation, body.scratch, s.zeta, s.computed));

  // Largest eigenvalue per node. The Gershgorin bound skips the eigen-solve at nodes that
  // cannot fail; the others get the full solver (its eigenvector is the plane normal).
  const std::size_t nn = mesh.nodeCount();
  s.principal.resize(nn);
  std::vector<double>& peak = s.peak;
  peak.assign(nn, 0.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nn, nodesPerTask()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t n = r.begin(); n < r.end(); ++n) {
      const double bound = s.computed[n] ? largestEigenvalueBound(s.zeta[n]) : 0.0;
      if (bound > tau[n]) {
        s.principal[n] = largestEigenpair(s.zeta[n]);
        peak[n] = s.principal[n].value;
      } else {
        s.principal[n] = PrincipalValue{-std::numeric_limits<double>::infinity(), Vec3::UnitX()};
        if (bound > 0) {
          Eigen::SelfAdjointEigenSolver<Mat3> es;
          es.computeDirect(s.zeta[n], Eigen::EigenvaluesOnly);
          peak[n] = es.eigenvalues()[2];
        }
      }
    }
  });
  std::vector<FractureCandidate>& candidates = s.candidates;  // kept between steps: no allocation
  candidates.clear();
  for (std::size_t n = 0; n < nn; ++n) {
    stats.peakSeparationRatio = std::max(stats.peakSeparationRatio, peak[n] / tau[n]);
    if (s.principal[n].value > tau[n]) candidates.push_back({static_cast<int32_t>(n), s.principal[n].value});
  }
  if (candidates.empty()) return false;
  std::sort(candidates.begin(), candidates.end(), largestFirst);

  s.dirty.assign(nn, 0);
  s.pinchCandidates.clear();
  s.touched.clear();
  const bool initiation = settings.initiationFactor > 1;
  if (initiation && s.crackVersion != mesh.version) s.hasCrack = hasCrack(mesh);
  int splits = 0;
  bool changed = splitPass(body, bodyIndex, time, settings, s, stats, events, splits);
  // Regrowth: the nodes the splits touched, tested again at the same state.
  for (int pass = 1; pass <= settings.regrowthPasses && !s.touched.empty(); ++pass) {
    std::sort(s.touched.begin(), s.touched.end());
    s.touched.erase(std::unique(s.touched.begin(), s.touched.end()), s.touched.end());
    s.principal.resize(mesh.nodeCount());
    candidates.clear();
    for (int32_t n : s.touched) {
      const int32_t degree = mesh.incidenceStart[n + 1] - mesh.incidenceStart[n];
      if (degree == 0) continue;
      stats.elementsChecked += degree;
      s.principal[n] = largestEigenpair(nodeSeparationTensor(mesh, mat, n));
      if (s.principal[n].value > tau[n]) candidates.push_back({n, s.principal[n].value});
    }
    std::sort(candidates.begin(), candidates.end(), largestFirst);
    s.touched.clear();
    s.dirty.assign(mesh.nodeCount(), 0);
    changed = splitPass(body, bodyIndex, time, settings, s, stats, events, splits) || changed;
  }
  if (changed && settings.separatePinched) {
    const auto start = std::chrono::steady_clock::now();
    const PinchSeparation pinches = separatePinchedNodes(mesh, mat, s.pinchCandidates);
    stats.remeshSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats.pinchesSeparated += pinches.separatedNodes;
    tau.update(mesh, mat, pinches.touchedNodes);
    stats.nodesAdded += static_cast<long long>(pinches.newNodes.size());
  }
  // hasCrack is current for this mesh (separating pinches opens no face).
  if (initiation) s.crackVersion = mesh.version;
  return changed;
}

bool FractureStage::afterStep(std::span<Body> bodies, double time) {
  if (scratch_.size() < bodies.size()) scratch_.resize(bodies.size());
  FractureStatistics step;
  step.steps = 1;
  bool changed = false;
  for (std::size_t b = 0; b < bodies.size(); ++b)
    changed = fractureBody(bodies[b], b, time, settings_, scratch_[b], step, frame_.events) || changed;
  accumulate(total_, step);
  accumulate(frame_.statistics, step);
  return changed;
}

FractureFrame FractureStage::takeFrame() {
  FractureFrame out = std::move(frame_);
  frame_ = FractureFrame{};
  return out;
}

const std::vector<Mat3>& FractureStage::separationTensors(std::size_t b) const {
  static const std::vector<Mat3> kNone;
  return b < scratch_.size() ? scratch_[b].zeta : kNone;
}

}  // namespace fracture::sim
