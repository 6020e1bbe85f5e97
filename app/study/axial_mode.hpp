#pragma once
// The discrete first axial mode of a clamped bar along x: the eigenvector of the
// lumped-mass generalized problem K phi = w^2 M phi (K by central differences of the
// internal force at rest, where St. Venant-Kirchhoff is linear) that best matches
// sin(pi (x - x0) / 2L). Starting a run in it excites no other mode, so the measured
// frequency error is the integrator's alone (time-convergence studies).
#include <vector>

#include "sim/body.hpp"

namespace fracture::app {

// Displacements (#N, m), scaled so the mean x displacement of the nodes at x0 + L is
// `tipAmplitude`. Throws Error(Input) above 1000 free nodes (a dense solve).
std::vector<sim::Vec3> firstAxialMode(sim::Body& body, double x0, double length, double tipAmplitude);

}  // namespace fracture::app
