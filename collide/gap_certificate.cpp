#include "collide/gap_certificate.hpp"

namespace fracture::collide {

ElementReach elementReach(const std::vector<sim::Vec3>& x, const std::vector<sim::Vec3>& reference,
                          const sim::Tet& nodes, const PreparedTet& tet) {
  ElementReach r;
  double moved = 0;
  for (int32_t n : nodes) {
    if (std::size_t(n) >= reference.size()) return r;  // no reference: never apart by certificate
    moved = std::max(moved, (x[n] - reference[n]).norm());
  }
  r.moved = moved;
  r.inflation = snapInflation(tet);
  return r;
}

GapCertificate certify(double gap, double length, const ElementReach& a, const ElementReach& b) {
  GapCertificate c;
  if (!(gap > 0) || !std::isfinite(length)) return c;
  c.threshold = gap - a.moved - b.moved;  // -inf (no certificate) without a reference
  c.snap = 2 * kContactRelativeTolerance * (length + 2 * gap);
  return c;
}

}  // namespace fracture::collide
