#include "app/study/probes/probe_kind.hpp"

#include "app/study/probes/axial_frequency_probe.hpp"
#include "app/study/probes/cantilever_probe.hpp"
#include "app/study/probes/centre_of_mass_probe.hpp"
#include "app/study/probes/energy_drift_probe.hpp"
#include "app/study/probes/hertz_contact_probe.hpp"

namespace fracture::app {

std::unique_ptr<ProbeKind> makeProbeKind(const ProbeSpec& probe) {
  switch (probe.type) {
    case ProbeSpec::Type::AxialFrequency: return std::make_unique<AxialFrequencyProbe>();
    case ProbeSpec::Type::Cantilever: return std::make_unique<CantileverProbe>();
    case ProbeSpec::Type::HertzContact: return std::make_unique<HertzContactProbe>();
    case ProbeSpec::Type::EnergyDrift: return std::make_unique<EnergyDriftProbe>();
    case ProbeSpec::Type::CentreOfMass: return std::make_unique<CentreOfMassProbe>();
  }
  return std::make_unique<CentreOfMassProbe>();  // unreachable: every type is listed
}

}  // namespace fracture::app
