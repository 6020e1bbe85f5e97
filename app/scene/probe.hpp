#pragma once
// What a benchmark scene measures (its `measure:` section), and the exact answer the
// measurement is compared with. Parsed by app/scene/probe_loader.cpp; run by
// app/study/probe_run.cpp. SI units throughout.
#include <string>

namespace fracture::app {

struct ProbeSpec {
  enum class Type {
    AxialFrequency,  // clamped-free bar along x: first axial frequency vs c / (4 L)
    Cantilever,      // clamped-free beam along x under gravity -z: mean tip deflection
                     // vs q L^4 / (8 E I), first bending frequency vs Euler-Bernoulli
    HertzContact,    // elastic sphere hitting the ground plane: peak force, contact time
    EnergyDrift,     // undamped free body released from a stretch: relative drift
    CentreOfMass,    // a scene without `measure:`: the bodies' centre-of-mass displacement
                     // over the duration (no exact answer: studies compare with the finest run)
  } type = Type::AxialFrequency;
  std::string body;         // the measured body, by name (default: the first)
  double amplitude = 1e-4;  // AxialFrequency: initial tip displacement in the mode shape, m
  bool discreteMode = false;  // AxialFrequency: start in the mesh's own first axial mode
                              // (dense eigen-solve) instead of sin(pi x / 2L)
  double periods = 3;       // AxialFrequency, Cantilever: run length in expected periods
  long long steps = 100000; // EnergyDrift: steps to run
  double stretch = 1e-3;    // EnergyDrift: initial uniform stretch about the centroid
  std::string where;        // file:line:column of the section
};

}  // namespace fracture::app
