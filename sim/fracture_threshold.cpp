#include "sim/fracture_threshold.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/toughness_field.hpp"

namespace fracture::sim {

double nodeCrossSection(const TetMesh& mesh, int32_t node) {
  double sum = 0;
  for (int32_t k = mesh.incidenceStart[node]; k < mesh.incidenceStart[node + 1]; ++k) {
    const int32_t ec = mesh.incidence[k];
    sum += mesh.volume[ec / 4] * mesh.beta[ec / 4].row(ec % 4).norm();
  }
  return 0.25 * sum;
}

double nodeVolume(const TetMesh& mesh, int32_t node) {
  double sum = 0;
  for (int32_t k = mesh.incidenceStart[node]; k < mesh.incidenceStart[node + 1]; ++k)
    sum += mesh.volume[mesh.incidence[k] / 4];
  return 0.25 * sum;
}

bool uniformThreshold(const Material& m) {
  return !(m.strength < std::numeric_limits<double>::infinity()) &&
         !(m.fractureEnergy < std::numeric_limits<double>::infinity()) && m.toughnessField == nullptr;
}

double nodeThreshold(const Material& m, double area, double volume) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (m.toughness < inf || !m.breakable()) return m.toughness;
  if (!(area > 0) || !(volume > 0)) return inf;
  if (m.strength < inf) return m.strength * area;
  // Griffith: sigma = sqrt(E G_c / (pi a)) for a crack of half-length a = V_n / A_n.
  const double a = volume / area;
  return std::sqrt(m.youngsModulus() * m.fractureEnergy / (std::numbers::pi * a)) * area;
}

double nodeThreshold(const TetMesh& mesh, const Material& m, int32_t node) {
  if (uniformThreshold(m)) return m.toughness;
  const double tau = m.toughness < std::numeric_limits<double>::infinity()
                         ? m.toughness
                         : nodeThreshold(m, nodeCrossSection(mesh, node), nodeVolume(mesh, node));
  return m.toughnessField ? tau * m.toughnessField->factor(mesh.material[node]) : tau;
}

double nodeThreshold(const TetMesh& mesh, const Materials& m, int32_t node) {
  if (m.single() || mesh.materialIndex.empty()) return nodeThreshold(mesh, m[0], node);
  // The smallest of its elements' materials' thresholds (fracture_threshold.hpp).
  double tau = std::numeric_limits<double>::infinity();
  uint64_t seen[4] = {0, 0, 0, 0};  // one bit per material index (uint8_t: at most 256)
  for (int32_t k = mesh.incidenceStart[node]; k < mesh.incidenceStart[node + 1]; ++k) {
    const std::size_t i = mesh.elementMaterial(static_cast<std::size_t>(mesh.incidence[k] / 4));
    if (seen[i / 64] >> (i % 64) & 1u) continue;
    seen[i / 64] |= uint64_t{1} << (i % 64);
    tau = std::min(tau, nodeThreshold(mesh, m[i], node));
  }
  return tau;
}

bool uniformThreshold(const Materials& m) {
  for (std::size_t i = 0; i < m.size(); ++i)
    if (!uniformThreshold(m[i]) || !(m[i].toughness == m[0].toughness)) return false;
  return true;
}

namespace {
double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}
}  // namespace

ThresholdSummary summarizeThresholds(const TetMesh& mesh, const Materials& mats) {
  const Material& m = mats[0];
  std::vector<double> area, length, tau;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
    const auto node = static_cast<int32_t>(n);
    if (mesh.incidenceStart[n + 1] == mesh.incidenceStart[n]) continue;
    area.push_back(nodeCrossSection(mesh, node));
    length.push_back(nodeVolume(mesh, node) / area.back());
    tau.push_back(nodeThreshold(mesh, mats, node));
  }
  ThresholdSummary s;
  s.nodes = area.size();
  if (area.empty()) return s;
  s.medianArea = median(area);
  s.medianCrackLength = median(length);
  s.minThreshold = *std::min_element(tau.begin(), tau.end());
  s.maxThreshold = *std::max_element(tau.begin(), tau.end());
  s.medianThreshold = median(tau);
  s.equivalentStrength = s.medianThreshold / s.medianArea;
  s.equivalentFractureEnergy =
      std::numbers::pi * s.medianCrackLength * s.equivalentStrength * s.equivalentStrength / m.youngsModulus();
  return s;
}

std::vector<NodeThresholds::Inputs> NodeThresholds::inputsOf(const Materials& m) {
  std::vector<Inputs> in;
  for (std::size_t i = 0; i < m.size(); ++i)
    in.push_back({m[i].toughness, m[i].strength, m[i].fractureEnergy, m[i].youngsModulus(), m[i].toughnessField});
  return in;
}

bool NodeThresholds::current(const TetMesh& mesh, const Materials& m) const {
  if (inputs_.size() != m.size()) return false;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const Inputs& was = inputs_[i];
    if (m[i].toughness != was.toughness || m[i].strength != was.strength ||
        m[i].fractureEnergy != was.fractureEnergy || m[i].toughnessField != was.field)
      return false;
  }
  if (uniformThreshold(m)) return true;  // no per-node data to keep up
  return inputs_ == inputsOf(m) && version_ == mesh.version && nodes_ == mesh.nodeCount();
}

void NodeThresholds::refresh(const TetMesh& mesh, const Materials& m) {
  if (current(mesh, m)) return;
  inputs_ = inputsOf(m);
  uniform_ = uniformThreshold(m);
  uniformValue_ = m[0].toughness;
  if (uniform_) {
    tau_.clear();
    return;
  }
  tau_.resize(mesh.nodeCount());
  for (std::size_t n = 0; n < tau_.size(); ++n) tau_[n] = nodeThreshold(mesh, m, static_cast<int32_t>(n));
  version_ = mesh.version;
  nodes_ = mesh.nodeCount();
}

void NodeThresholds::update(const TetMesh& mesh, const Materials& m, const std::vector<int32_t>& nodes) {
  if (uniform_) return;
  tau_.resize(mesh.nodeCount(), std::numeric_limits<double>::infinity());
  for (int32_t n : nodes) tau_[n] = nodeThreshold(mesh, m, n);
  version_ = mesh.version;
  nodes_ = mesh.nodeCount();
}

}  // namespace fracture::sim
