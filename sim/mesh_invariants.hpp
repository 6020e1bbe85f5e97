#pragma once
// Structural invariants a mesh must keep through fracture and remeshing. Tests call it
// after every remesh; the app calls it for --check-mesh. Returns violations as
// human-readable strings (empty: all hold) instead of aborting.
#include <string>
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::sim {

struct MeshReference {
  double totalVolume = 0;  // m^3, material volume before any fracture
  double totalMass = 0;    // kg
  double density = 0;      // kg/m^3; > 0 also checks each node's lumped mass (eq. 25)
  // Per material index (TetMesh::materialIndex) when the body has several: replaces
  // `density` for the element's material.
  std::vector<double> densities;
  double densityOf(const TetMesh& mesh, std::size_t e) const {
    return densities.empty() ? density : densities[mesh.elementMaterial(e)];
  }
  double relativeTolerance = 1e-12;  // for the conserved totals and per-node masses
  double volumeFloor = 0;  // m^3: every element's material volume must exceed it
};

MeshReference referenceOf(const TetMesh& mesh, double density);
MeshReference referenceOf(const TetMesh& mesh, const Materials& materials);

// Checks: array sizes agree; node indices in range; finite positions and velocities;
// every element positively oriented with volume above the floor, and its cached volume
// matching its corners; total volume and mass conserved against the reference; every
// face shared by at most two elements, interior faces seen with opposite windings and
// never flagged as original surface; no unreferenced node; incidence equal to a rebuild.
std::vector<std::string> checkMeshInvariants(const TetMesh& mesh, const MeshReference& reference);

}  // namespace fracture::sim
