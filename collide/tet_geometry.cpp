#include "collide/tet_geometry.hpp"

#include <Eigen/Geometry>

namespace fracture::collide {

double sixSignedVolume(const Tet& tet) {
  return (tet[1] - tet[0]).dot((tet[2] - tet[0]).cross(tet[3] - tet[0]));
}

TetPlanes tetPlanes(const Tet& tet) { return tetPlanes(tet, sixSignedVolume(tet) >= 0.0); }

void tetPlane(const Tet& tet, int f, bool positive, Eigen::Vector3d& normal, double& offset) {
  const auto v = outwardFace(f, positive);
  const Eigen::Vector3d n = (tet[v[1]] - tet[v[0]]).cross(tet[v[2]] - tet[v[0]]);
  const double length = n.norm();
  if (length > 0.0) {
    normal = n / length;
    // The mean of the face's three vertices balances their rounding.
    offset = normal.dot((tet[v[0]] + tet[v[1]] + tet[v[2]]) / 3.0);
  } else {
    normal.setZero();
    offset = 0.0;
  }
}

TetPlanes tetPlanes(const Tet& tet, bool positive) {
  TetPlanes planes;
  for (int f = 0; f < 4; ++f) tetPlane(tet, f, positive, planes.normal[f], planes.offset[f]);
  return planes;
}

Eigen::Vector4d barycentricCoordinates(const Tet& tet, const Eigen::Vector3d& x) {
  const Eigen::Vector3d e1 = tet[1] - tet[0];
  const Eigen::Vector3d e2 = tet[2] - tet[0];
  const Eigen::Vector3d e3 = tet[3] - tet[0];
  const Eigen::Vector3d r = x - tet[0];
  const Eigen::Vector3d c23 = e2.cross(e3);
  const double det = e1.dot(c23);
  if (det == 0.0) return Eigen::Vector4d::Constant(0.25);
  Eigen::Vector4d w;
  w[1] = r.dot(c23) / det;
  w[2] = r.dot(e3.cross(e1)) / det;
  w[3] = r.dot(e1.cross(e2)) / det;
  w[0] = 1.0 - w[1] - w[2] - w[3];
  return w;
}

Eigen::Vector3d vertexMean(const Tet& tet) { return 0.25 * (tet[0] + tet[1] + tet[2] + tet[3]); }

double boxExtent(const Tet& tet) {
  Eigen::Vector3d lo = tet[0], hi = tet[0];
  for (int i = 1; i < 4; ++i) {
    lo = lo.cwiseMin(tet[i]);
    hi = hi.cwiseMax(tet[i]);
  }
  return (hi - lo).maxCoeff();
}

}  // namespace fracture::collide
