#include "app/study/probes/centre_of_mass_probe.hpp"

#include <cmath>

#include "sim/fragments.hpp"
#include "sim/surface.hpp"

namespace fracture::app {

void CentreOfMassProbe::addQuantities(const ProbedRun& r, ProbeResult& result) const {
  double pieces = 0, crackArea = 0;
  for (const sim::Body& body : r.world.bodies) {
    pieces += double(sim::fragments(body.mesh).size());
    for (const sim::BoundaryFace& f : sim::boundaryFaces(body.mesh))
      if (f.fracture) {
        const auto& u = body.mesh.material;
        crackArea += 0.5 * (u[f.nodes[1]] - u[f.nodes[0]]).cross(u[f.nodes[2]] - u[f.nodes[0]]).norm();
      }
  }
  const bool ok = !result.unstable;
  result.quantities.push_back({"com_displacement", "m", ok ? (centreOfMass(r.world) - r.startCentre).norm() : NAN, NAN});
  result.quantities.push_back({"fragments", "1", ok ? pieces : NAN, NAN});
  // Each crack face bounds both of its sides: half the fracture surface.
  result.quantities.push_back({"crack_area", "m^2", ok ? crackArea / 2 : NAN, NAN});
}

}  // namespace fracture::app
