#pragma once
// `fracture study`: error against run time over integrators, steps and mesh sizes
// (app/study/study_command.cpp).
#include <string>
#include <vector>

namespace fracture::app {

struct StudyOptions {
  std::string scene;                     // a scene, usually a benchmark (with `measure:`)
  std::vector<std::string> integrators;  // default: the scene's
  std::vector<double> stepFactors = {0.9, 0.45, 0.225, 0.1125};  // fractions of the stable bound
  std::vector<double> meshSizes;         // m; default: the scene's
  std::string output;                    // default out/study/<name>
  long long stabilitySteps = 0;          // > 0: also bisect each integrator's largest stable step
  double referenceFactor = 0;            // > 0: errors against symplectic Euler at this factor (app/study/study.hpp)
  bool structured = false;               // regular meshes for box bodies (app/mesh_io/structured_box.hpp)
  bool quiet = false;
};

int studyCommand(const StudyOptions& options);

}  // namespace fracture::app
