#include "app/run/run_log.hpp"

#include <cmath>
#include <cstdio>

#include "app/run/atomic_file.hpp"

namespace fracture::app {

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      out += b;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

void RunLog::header(const std::string& scene, const sim::World& world) {
  const sim::StepBound bound = world.stableStepBound();
  text_ += "{\"scene\":" + jsonString(scene) + ",\"integrator\":" +
           jsonString(std::string(sim::integratorName(world.integrator))) + ",\"dt\":" + jsonNumber(world.timeStep()) +
           ",\"stable_dt\":" + jsonNumber(bound.step) + ",\"bodies\":[";
  for (std::size_t b = 0; b < world.bodies.size(); ++b) {
    const auto& body = world.bodies[b];
    text_ += std::string(b ? "," : "") + "{\"name\":" + jsonString(body.name) +
             ",\"nodes\":" + std::to_string(body.mesh.nodeCount()) +
             ",\"elements\":" + std::to_string(body.mesh.elementCount()) +
             ",\"volume\":" + jsonNumber(body.mesh.totalVolume()) + ",\"mass\":" + jsonNumber(body.mesh.totalMass()) +
             ",\"breakable\":" + (body.materials().anyBreakable() ? "true" : "false") + "}";
  }
  text_ += "]}\n";
}

void RunLog::frame(int frame, const sim::World& world, const Extra& extra) {
  const sim::Energies e = world.energies();
  std::size_t nodes = 0, elements = 0;
  for (const auto& b : world.bodies) {
    nodes += b.mesh.nodeCount();
    elements += b.mesh.elementCount();
  }
  std::string stages;
  for (const auto& [name, s] : world.times.seconds())
    stages += (stages.empty() ? "" : ",") + jsonString(name) + ":" + jsonNumber(s);
  std::size_t count = 0;
  std::string volumes;
  for (const auto& pieces : extra.fragments)
    for (const sim::Fragment& f : pieces) {
      volumes += (count++ ? "," : "") + jsonNumber(f.volume);
    }
  std::string fragments = "\"fragments\":" + std::to_string(count) + ",\"fragment_volumes\":[" + volumes + "]";
  if (extra.fractureChecked)
    fragments += ",\"nodes_split\":" + std::to_string(extra.nodesSplit) +
                 ",\"pinches_separated\":" + std::to_string(extra.pinchesSeparated);
  if (world.integrator == sim::Integrator::Imex) {
    // Conjugate-gradient iterations in this frame's steps (a per-frame count, so a
    // resumed run writes the same lines).
    fragments += ",\"viscous_iterations\":" + std::to_string(world.viscousIterations - viscousIterations_);
    viscousIterations_ = world.viscousIterations;
  }
  if (!extra.obstacles.empty()) {
    fragments += ",\"obstacles\":[";
    for (std::size_t i = 0; i < extra.obstacles.size(); ++i) {
      const auto& o = extra.obstacles[i];
      const Eigen::Quaterniond& q = o.orientation;
      fragments += std::string(i ? "," : "") + "{\"name\":" + jsonString(o.name) + ",\"position\":[" +
                   jsonNumber(o.position.x()) + "," + jsonNumber(o.position.y()) + "," + jsonNumber(o.position.z()) +
                   "],\"orientation\":[" + jsonNumber(q.w()) + "," + jsonNumber(q.x()) + "," + jsonNumber(q.y()) + "," +
                   jsonNumber(q.z()) + "]}";
    }
    fragments += "]";
  }
  if (world.massScalingTarget() > 0)  // sim/mass_scaling.hpp: the mass added so far
    fragments += ",\"added_mass\":" + jsonNumber(world.addedMass()) +
                 ",\"added_mass_fraction\":" + jsonNumber(world.addedMassFraction());
  if (!extra.state.empty()) fragments += ",\"state\":" + jsonString(extra.state);
  text_ += "{\"frame\":" + std::to_string(frame) + ",\"time\":" + jsonNumber(world.time) +
           ",\"steps\":" + std::to_string(world.steps) + ",\"dt\":" + jsonNumber(world.timeStep()) +
           ",\"kinetic\":" + jsonNumber(e.kinetic) + ",\"elastic\":" + jsonNumber(e.elastic) +
           ",\"gravity\":" + jsonNumber(e.gravity) + ",\"contact\":" + jsonNumber(e.contact) +
           ",\"total\":" + jsonNumber(e.total()) + ",\"nodes\":" + std::to_string(nodes) +
           ",\"elements\":" + std::to_string(elements) + "," + fragments + ",\"stage_seconds\":{" + stages + "}}\n";
}

void RunLog::stop(const std::string& reason, int exitCode) {
  text_ += "{\"stopped\":" + jsonString(reason) + ",\"exit_code\":" + std::to_string(exitCode) + "}\n";
}

void RunLog::flush() { writeFileAtomically(path_, text_); }

}  // namespace fracture::app
