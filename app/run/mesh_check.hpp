#pragma once
// `fracture run --check-mesh`: the structural invariants of sim/mesh_invariants.hpp
// (orientation, conserved volume and mass, conforming faces, ...) checked after every
// frame against the meshes the run started from.
#include <vector>

#include "sim/mesh_invariants.hpp"
#include "sim/world.hpp"

namespace fracture::app {

class MeshCheck {
public:
  // The reference: every body's volume and mass now, before the first step.
  explicit MeshCheck(const sim::World& world);
  // Throws Error(Unstable), naming the body, the frame, the time and the first broken
  // invariant: the run stops like an unstable one (exit 3), keeping the frames before.
  void check(const sim::World& world, int frame) const;

private:
  std::vector<sim::MeshReference> reference_;
};

}  // namespace fracture::app
