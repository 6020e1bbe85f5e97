#include "app/scene/probe_loader.hpp"

#include "app/scene/scalar_number.hpp"

namespace fracture::app {

std::optional<ProbeSpec> loadProbe(MapReader& scene) {
  if (!scene.has("measure")) {
    scene.allow("measure");
    return std::nullopt;
  }
  MapReader r = scene.map("measure");
  ProbeSpec p;
  p.where = r.where();
  const std::string type = r.string("type");
  p.body = r.string("body", "");
  if (type == "axial_frequency") {
    p.type = ProbeSpec::Type::AxialFrequency;
    p.amplitude = r.positive("amplitude", p.amplitude);
    const std::string mode = r.string("mode", "sine");
    if (mode != "sine" && mode != "discrete") r.fail("mode", "must be sine or discrete, got '" + mode + "'");
    p.discreteMode = mode == "discrete";
    p.periods = r.positive("periods", p.periods);
  } else if (type == "cantilever") {
    p.type = ProbeSpec::Type::Cantilever;
    p.periods = r.positive("periods", p.periods);
  } else if (type == "hertz_contact") {
    p.type = ProbeSpec::Type::HertzContact;
  } else if (type == "energy_drift") {
    p.type = ProbeSpec::Type::EnergyDrift;
    p.steps = r.integer("steps", 100000, 2000, 100000000);
    p.stretch = r.positive("stretch", p.stretch);
    if (p.stretch > 0.1) r.fail("stretch", "must be at most 0.1 (a small-strain release), got " + shortNumber(p.stretch));
  } else {
    r.fail("type", "must be one of axial_frequency, cantilever, hertz_contact, energy_drift; got '" + type + "'");
  }
  // One periods bound for both vibration probes: two zero crossings need a period.
  if (p.periods < 1) r.fail("periods", "must be at least 1, got " + shortNumber(p.periods));
  r.finish();
  return p;
}

}  // namespace fracture::app
