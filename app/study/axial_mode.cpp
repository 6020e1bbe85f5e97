#include "app/study/axial_mode.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "sim/error.hpp"

namespace fracture::app {

std::vector<sim::Vec3> firstAxialMode(sim::Body& body, double x0, double length, double tipAmplitude) {
  sim::TetMesh& m = body.mesh;
  std::vector<int> dofNode;
  for (std::size_t n = 0; n < m.nodeCount(); ++n)
    if (!m.fixed[n]) dofNode.push_back(int(n));
  if (dofNode.size() > 1000)
    throw inputError("measure.mode: discrete solves a dense eigenproblem, limited to 1000 free nodes; body '" +
                     body.name + "' has " + std::to_string(dofNode.size()) + " (use mode: sine or a coarser mesh)");
  const int n = int(3 * dofNode.size());
  Eigen::MatrixXd k(n, n);
  Eigen::VectorXd mass(n);
  std::vector<sim::Vec3> fPlus(m.nodeCount()), fMinus(m.nodeCount());
  const std::vector<sim::Vec3> rest = m.world;
  // Central differences are exact up to O(eps^2) terms of a cubic force: negligible
  // at eps = 1e-7 L against the 1e-3 mode-shape differences that matter here.
  const double eps = 1e-7 * length;
  for (int j = 0; j < n; ++j) {
    const int node = dofNode[j / 3], axis = j % 3;
    auto force = [&](double d, std::vector<sim::Vec3>& f) {
      m.world = rest;
      m.world[node][axis] += d;
      std::fill(f.begin(), f.end(), sim::Vec3::Zero());
      sim::addInternalForces(m, body.material, body.scratch, f);
    };
    force(eps, fPlus);
    force(-eps, fMinus);
    for (int i = 0; i < n; ++i) k(i, j) = -(fPlus[dofNode[i / 3]][i % 3] - fMinus[dofNode[i / 3]][i % 3]) / (2 * eps);
    mass(j) = m.mass[node];
  }
  m.world = rest;
  const Eigen::MatrixXd kSym = 0.5 * (k + k.transpose());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(kSym, Eigen::MatrixXd(mass.asDiagonal()));
  if (solver.info() != Eigen::Success) throw inputError("measure.mode: discrete: the eigen-solve failed");
  Eigen::VectorXd sine = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; j += 3) sine(j) = std::sin(M_PI * (m.material[dofNode[j / 3]].x() - x0) / (2 * length));
  // Eigenvectors are M-orthonormal: the M-projection picks the axial mode, not the
  // lower bending modes.
  int best = 0;
  double bestOverlap = -1;
  for (int c = 0; c < n; ++c) {
    const double overlap = std::abs(solver.eigenvectors().col(c).dot(mass.cwiseProduct(sine)));
    if (overlap > bestOverlap) bestOverlap = overlap, best = c;
  }
  Eigen::VectorXd phi = solver.eigenvectors().col(best);
  double tip = 0;
  int tipCount = 0;
  for (int j = 0; j < n; j += 3)
    if (m.material[dofNode[j / 3]].x() > x0 + length * (1 - 1e-9)) tip += phi(j), ++tipCount;
  phi *= tipAmplitude / (tip / std::max(tipCount, 1));
  std::vector<sim::Vec3> u(m.nodeCount(), sim::Vec3::Zero());
  for (int j = 0; j < n; ++j) u[dofNode[j / 3]][j % 3] = phi(j);
  return u;
}

}  // namespace fracture::app
