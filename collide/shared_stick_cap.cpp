#include "collide/shared_stick_cap.hpp"

#include <algorithm>
#include <cmath>

namespace fracture::collide {

void SharedStickCap::begin(std::size_t nodeCount, double step) {
  load_.assign(nodeCount, 0.0);
  step_ = step;
}

void SharedStickCap::add(const StickPatch& patch) {
  if (!(patch.gain > 0) || !(step_ > 0)) return;
  double sum = 0;  // sum_j |w_pj|
  for (int j = 0; j < patch.count; ++j) sum += std::abs(patch.weight[j]);
  const double row = step_ * patch.gain * sum;
  for (int i = 0; i < patch.count; ++i) load_[patch.node[i]] += row * std::abs(patch.weight[i]) * patch.inverseMass[i];
}

double SharedStickCap::scale(const StickPatch& patch) const {
  double s = 1;
  if (!(patch.gain > 0) || !(step_ > 0)) return s;
  for (int i = 0; i < patch.count; ++i) {
    const double g = load_[patch.node[i]];
    if (g > 0.5) s = std::min(s, 0.5 / g);
  }
  return s;
}

void SharedStickCap::apply(double s, const StickPatch& patch, const Eigen::Vector3d& friction,
                           std::array<Eigen::Vector3d, 8>& force) {
  if (!(s < 1)) return;
  for (int i = 0; i < patch.count; ++i) force[i] += ((s - 1) * patch.weight[i]) * friction;
}

}  // namespace fracture::collide
