#pragma once
// Elastic + viscous corner forces of one block of kBlock elements (eq. 27), written
// lane by lane on structure-of-arrays data so the compiler vectorizes every loop.
// Same math as the scalar reference in internal_force.cpp, in a different order of
// operations (results agree to rounding, ~1e-15 relative).
#include "sim/element_blocks.hpp"
#include "sim/material.hpp"

namespace fracture::sim {

// Writes cornerForce[(e * 4 + c)] and jacobian[e] (det F) for the real elements of
// blocks [begin, end). `viscous` false skips the viscous terms (phi = psi = 0).
// Several materials: a block runs once per material its lanes hold, each run keeping
// the lanes of its material, so every element gets exactly the arithmetic a body of its
// material alone would give it (and a one-material body the same bits as before).
void blockedElementForces(bool viscous, const ElementBlocks& eb, std::size_t begin, std::size_t end, const Vec3* x,
                          const Vec3* v, const Materials& m, Vec3* cornerForce, double* jacobian);

}  // namespace fracture::sim
