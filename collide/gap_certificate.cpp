#include "collide/gap_certificate.hpp"

namespace fracture::collide {

namespace {
constexpr long long kPathCalls = 1000000;  // sums of 1e6 terms round within 1e-10 of their size
}

bool NodePaths::update(std::span<const sim::Body> bodies) {
  bool fresh = path_.size() != bodies.size() || calls_ >= kPathCalls;
  for (std::size_t b = 0; !fresh && b < bodies.size(); ++b) fresh = bodies[b].mesh.world.size() < last_[b].size();
  if (fresh) {
    clear();
    path_.resize(bodies.size());
    last_.resize(bodies.size());
  }
  ++calls_;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const std::vector<sim::Vec3>& x = bodies[b].mesh.world;
    std::vector<sim::Vec3>& last = last_[b];
    std::vector<double>& path = path_[b];
    const std::size_t known = last.size();
    for (std::size_t n = 0; n < known; ++n) {
      path[n] += (x[n] - last[n]).norm();
      last[n] = x[n];
    }
    last.insert(last.end(), x.begin() + static_cast<std::ptrdiff_t>(known), x.end());
    path.resize(x.size(), 0.0);
  }
  return !fresh;
}

void NodePaths::clear() {
  last_.clear();
  path_.clear();
  calls_ = 0;
}

ElementReach elementReach(const std::vector<sim::Vec3>& x, const std::vector<sim::Vec3>& reference,
                          const sim::Tet& nodes, const std::vector<double>& path) {
  ElementReach r;
  double moved = 0;
  for (int32_t n : nodes) {
    if (std::size_t(n) >= reference.size()) return r;  // no reference: never apart by certificate
    moved = std::max(moved, (x[n] - reference[n]).norm());
  }
  r.moved = moved;
  r.inflation = snapInflation(Tet{x[nodes[0]], x[nodes[1]], x[nodes[2]], x[nodes[3]]});
  bool paths = true;
  for (int32_t n : nodes) paths &= std::size_t(n) < path.size();
  if (paths) {
    r.pathLeast = std::min(std::min(path[nodes[0]], path[nodes[1]]), std::min(path[nodes[2]], path[nodes[3]]));
    r.pathMost = std::max(std::max(path[nodes[0]], path[nodes[1]]), std::max(path[nodes[2]], path[nodes[3]]));
  }
  return r;
}

GapCertificate certify(double gap, double length, const ElementReach& a, const ElementReach& b) {
  GapCertificate c;
  if (!(gap > 0) || !std::isfinite(length)) return c;
  c.threshold = gap - a.moved - b.moved;  // -inf (no certificate) without a reference
  // Without paths (pathMost infinite) the path bound never holds: -inf.
  c.pathThreshold = std::isfinite(a.pathMost) && std::isfinite(b.pathMost)
                        ? gap + a.pathLeast + b.pathLeast
                        : -std::numeric_limits<double>::infinity();
  c.snap = 2 * kContactRelativeTolerance * (length + 2 * gap);
  return c;
}

}  // namespace fracture::collide
