#pragma once
// Elastic + viscous corner forces of one block of kBlock elements (eq. 27), written
// lane by lane on structure-of-arrays data so the compiler vectorizes every loop.
// Same math as the scalar reference in internal_force.cpp, in a different order of
// operations (results agree to rounding, ~1e-15 relative).
#include "sim/element_blocks.hpp"
#include "sim/material.hpp"

namespace fracture::sim {

// Writes cornerForce[(e * 4 + c)] for the block's real elements and their det F.
template <bool Viscous>
void blockedElementForces(const ElementBlocks& eb, std::size_t b, const Vec3* x, const Vec3* v, const Material& m,
                          Vec3* cornerForce, double* jacobian);

}  // namespace fracture::sim
