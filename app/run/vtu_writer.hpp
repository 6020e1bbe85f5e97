#pragma once
// VTK XML unstructured grid (.vtu) of every body's tetrahedral mesh at one frame, and
// the ParaView collection (.pvd) that makes the frames a time series.
//
// Fields, per cell (tetrahedron):
//   stress     the paper's stress sigma = 2 (S + Sv), Pa, 3x3 (sim/separation_tensor.hpp)
//   fragment   the piece it belongs to, numbered over all bodies (sim/fragments.hpp)
//   body       the body's index in the scene (its material is the body's)
// per point (node):
//   velocity      m/s
//   displacement  x - u, m: world minus material (rest) position
//   separation_over_threshold  largest eigenvalue of the separation tensor over the node's
//                 failure threshold tau_n (eq. 32, sim/fracture_threshold.hpp); a node
//                 breaks above 1; 0 for bodies that cannot break. Computed from the
//                 frame's state, so it is a per-node field (the tensor lives at nodes).
//
// Written by hand in the documented ASCII form of the format rather than through
// libvtk9-dev's writers: a few dozen lines against a large dependency of the build and
// the sanitizer build; VTK's own reader (python3-vtk9) and meshio check the files in
// tests/end_to_end/outside_readers_test.cpp.
#include <string>
#include <vector>

#include "sim/world.hpp"

namespace fracture::app {

std::string vtuBytes(const sim::World& world);
// frames.pvd listing frames 0..lastFrame (frame_NNNNN.vtu beside it) at k / frameRate s.
std::string pvdBytes(int lastFrame, double frameRate);

}  // namespace fracture::app
