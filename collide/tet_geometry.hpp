#pragma once
// Tetrahedron geometry shared by the contact kernels: orientation, face planes,
// barycentric coordinates. Pure geometry on world points; depends only on Eigen.
#include <Eigen/Core>
#include <array>

namespace fracture::collide {

/// A tetrahedron as its four world positions, m. Either orientation is accepted.
using Tet = std::array<Eigen::Vector3d, 4>;

/// Node-indexed per-node quantities of one tet (forces in N, velocities in m/s).
using TetNodeVectors = std::array<Eigen::Vector3d, 4>;

/// Four zero vectors. (`TetNodeVectors{}` would not do: Eigen's default constructor leaves
/// the coefficients uninitialized.)
inline TetNodeVectors zeroNodeVectors() {
  return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
}

/// Six times the signed volume, (p1-p0).((p2-p0)x(p3-p0)), m^3; positive when
/// (p1-p0, p2-p0, p3-p0) is right-handed.
double sixSignedVolume(const Tet& tet);

/// Face f is the face opposite vertex f. kOutwardFaceVertices[f] lists its vertices
/// counter-clockwise as seen from outside for a positively oriented tet; for a negative
/// one swap the last two (see outwardFace).
inline constexpr std::array<std::array<int, 3>, 4> kOutwardFaceVertices = {
    {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}};

/// The vertices of face f, counter-clockwise seen from outside the tet, given the sign of
/// its volume.
inline std::array<int, 3> outwardFace(int f, bool positive) {
  const auto& v = kOutwardFaceVertices[f];
  return positive ? v : std::array<int, 3>{v[0], v[2], v[1]};
}

/// The four face planes: outward unit normal `normal[f]` and offset `offset[f]`, so the
/// closed tet is {x : normal[f].x <= offset[f] for all f}. A face of zero area gets a zero
/// normal and offset (every point then lies "on" it), so the result is always finite.
struct TetPlanes {
  std::array<Eigen::Vector3d, 4> normal;
  std::array<double, 4> offset;
  double signedDistance(int f, const Eigen::Vector3d& x) const { return normal[f].dot(x) - offset[f]; }
};
TetPlanes tetPlanes(const Tet& tet);
/// The same with the orientation already known (positive: sixSignedVolume(tet) >= 0).
TetPlanes tetPlanes(const Tet& tet, bool positive);
/// Plane f of tetPlanes(tet, positive) alone (the same bits): its normal and offset.
void tetPlane(const Tet& tet, int f, bool positive, Eigen::Vector3d& normal, double& offset);

/// Barycentric coordinates w of x in tet: sum w_i = 1 and sum w_i p_i = x (up to
/// rounding). Computed by Cramer's rule, w_i = (signed volume with p_i replaced by x) /
/// (signed volume), with w_0 = 1 - w_1 - w_2 - w_3 so the weights sum to one up to one
/// rounding. A degenerate tet (zero volume) gets the finite fallback (1/4, 1/4, 1/4, 1/4).
Eigen::Vector4d barycentricCoordinates(const Tet& tet, const Eigen::Vector3d& x);

/// Mean of the four vertices, m (the centroid of a uniform tet).
Eigen::Vector3d vertexMean(const Tet& tet);

/// Largest edge of the tet's axis-aligned bounding box, m: the length scale that the
/// relative tolerances of the contact kernels multiply.
double boxExtent(const Tet& tet);

}  // namespace fracture::collide
