#pragma once
// The one number parser of every input the app reads: scene scalars (yaml_reader.cpp)
// and the numbers of mesh and surface files (app/mesh_io/), so they accept and refuse
// the same texts.
#include <string>

namespace fracture::app {

// Parses a scalar as a number; false if it is not one. Accepts .inf/inf, rejects NaN.
bool parseScalarNumber(const std::string& text, double& out, bool allowInfinity);

// A number for a message: six significant digits, scientific when large or small
// ("1.8e+308", "0.05", "2.5e-07"), where std::to_string gives 309 digits or "0.000000".
std::string shortNumber(double v);

}  // namespace fracture::app
