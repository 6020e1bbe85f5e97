#include "app/study/probe_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "app/study/axial_mode.hpp"
#include "app/run/world_builder.hpp"
#include "sim/error.hpp"
#include "sim/fragments.hpp"
#include "sim/surface.hpp"

namespace fracture::app {

double Quantity::error() const {
  if (exact == 0) return std::abs(measured);
  return std::abs(measured - exact) / std::abs(exact);
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::size_t probedBody(const Scene& scene, const ProbeSpec& p) {
  if (p.body.empty()) return 0;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b)
    if (scene.bodies[b].name == p.body) return b;
  throw inputError(p.where + ": measure.body names no body of the scene: '" + p.body + "'");
}

const Shape& requireShape(const Scene& scene, const ProbeSpec& p, std::size_t b, Shape::Type type, const char* what) {
  const Shape& s = scene.bodies[b].shape;
  if (s.type != type) throw inputError(p.where + ": this measure needs body '" + scene.bodies[b].name + "' to be a " + what);
  return s;
}

// Mean of the signal's zero crossings' spacing: a crossing every half period.
double crossingFrequency(const std::vector<double>& crossings) {
  if (crossings.size() < 3) return std::numeric_limits<double>::quiet_NaN();
  return (crossings.size() - 1) / (2 * (crossings.back() - crossings.front()));
}

// Zero crossings of (value - offset), linearly interpolated between samples.
std::vector<double> crossingsOf(const std::vector<double>& t, const std::vector<double>& v, double offset) {
  std::vector<double> c;
  for (std::size_t i = 1; i < v.size(); ++i) {
    const double a = v[i - 1] - offset, b = v[i] - offset;
    if ((a > 0) != (b > 0)) c.push_back(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
  }
  return c;
}

struct Extent {
  double minX = INFINITY, maxX = -INFINITY;
  std::vector<std::size_t> tip;  // nodes at max x
};

Extent extentOf(const sim::TetMesh& m) {
  Extent e;
  for (const sim::Vec3& u : m.material) e.minX = std::min(e.minX, u.x()), e.maxX = std::max(e.maxX, u.x());
  for (std::size_t n = 0; n < m.nodeCount(); ++n)
    if (m.material[n].x() > e.maxX - 1e-9 * (e.maxX - e.minX)) e.tip.push_back(n);
  return e;
}

double meanDisplacement(const sim::TetMesh& m, const std::vector<std::size_t>& nodes, int axis) {
  double s = 0;
  for (std::size_t n : nodes) s += m.world[n][axis] - m.material[n][axis];
  return s / nodes.size();
}

sim::Vec3 centreOfMass(const sim::World& world) {
  sim::Vec3 c = sim::Vec3::Zero();
  double mass = 0;
  for (const sim::Body& body : world.bodies)
    for (std::size_t n = 0; n < body.mesh.nodeCount(); ++n) c += body.mesh.mass[n] * body.mesh.world[n], mass += body.mesh.mass[n];
  return sim::Vec3(c / mass);
}

// One probe run: the scene's probed body, its run length and exact answers, and what
// the steps record.
struct ProbeRun {
  const Scene& scene;
  const ProbeSpec& probe;
  std::size_t b;
  sim::World& world;
  sim::TetMesh& mesh;
  Extent ext;
  double length = 0;
  double e = 0, nu = 0, rho = 0;  // the probed body's Young's modulus, Poisson ratio, density
  double endTime = 0;
  long long endSteps = 0;
  bool trial = false;  // a stability trial: exactly maxSteps steps
  sim::Vec3 groundNormal = sim::Vec3(0, 0, 1);
  sim::ExternalForce* ground = nullptr;
  double fAxial = 0, fBending = 0, deflection = 0;  // exact answers
  sim::Vec3 startCentre = sim::Vec3::Zero();
  // Recorded by the steps.
  std::vector<double> times, values;
  long long window = 1;  // energy drift: steps averaged at each end
  double firstEnergy = 0, lastEnergy = 0;
  double peakForce = 0, contactStart = -1, contactEnd = -1;
  bool contactOver = false;
};

// Initial conditions the probe defines, set before the world is initialized.
void setInitialConditions(ProbeRun& r, const ProbeSettings& settings) {
  sim::TetMesh& mesh = r.mesh;
  if (r.probe.type == ProbeSpec::Type::AxialFrequency) {
    requireShape(r.scene, r.probe, r.b, Shape::Type::Box, "box along x, clamped at its low-x end");
    if (r.probe.discreteMode) {
      const auto u = firstAxialMode(r.world.bodies[r.b], r.ext.minX, r.length, r.probe.amplitude);
      for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n] += u[n];
    } else {
      for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
        mesh.world[n].x() +=
            r.probe.amplitude * std::sin(M_PI * (mesh.material[n].x() - r.ext.minX) / (2 * r.length));
    }
  } else if (r.probe.type == ProbeSpec::Type::EnergyDrift) {
    sim::Vec3 centroid = sim::Vec3::Zero();
    for (const sim::Vec3& x : mesh.world) centroid += x;
    centroid /= double(mesh.nodeCount());
    for (sim::Vec3& x : mesh.world) x = centroid + (1 + r.probe.stretch) * (x - centroid);
  }
  if (settings.seedAllModes) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1e-9 * r.length, 1e-9 * r.length);
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
      if (!mesh.fixed[n]) mesh.world[n] += sim::Vec3(u(rng), u(rng), u(rng));
  }
}

// Per-probe run length and exact answers.
void planRun(ProbeRun& r, const ProbeSettings& settings) {
  const ProbeSpec& probe = r.probe;
  r.endTime = r.scene.duration;
  for (const ObstacleSpec& o : r.scene.obstacles)
    if (o.type == ObstacleSpec::Type::Plane) {
      r.groundNormal = o.ground.normal;
      break;
    }
  if (probe.type == ProbeSpec::Type::AxialFrequency) {
    r.fAxial = std::sqrt(r.e / r.rho) / (4 * r.length);
    r.endTime = probe.periods / r.fAxial;
  } else if (probe.type == ProbeSpec::Type::Cantilever) {
    const Shape& s = requireShape(r.scene, probe, r.b, Shape::Type::Box, "box along x, clamped at its low-x end");
    const double h = s.size.z(), g = r.scene.gravity.norm(), e = r.e, rho = r.rho, length = r.length;
    // Euler-Bernoulli: w = q L^4 / (8 E I) with q = rho g b h, I = b h^3 / 12;
    // f1 = (1.8751^2 / 2 pi L^2) sqrt(E I / rho A).
    r.deflection = 1.5 * rho * g * std::pow(length, 4) / (e * h * h);
    r.fBending = 1.875104 * 1.875104 / (2 * M_PI * length * length) * std::sqrt(e * h * h / (12 * rho));
    r.endTime = probe.periods / r.fBending;
  } else if (probe.type == ProbeSpec::Type::HertzContact) {
    requireShape(r.scene, probe, r.b, Shape::Type::Sphere, "sphere");
    if (!r.ground) throw inputError(probe.where + ": hertz_contact needs a ground plane under obstacles");
  } else if (probe.type == ProbeSpec::Type::EnergyDrift) {
    r.endSteps = probe.steps;
    r.endTime = INFINITY;
  }
  r.startCentre = centreOfMass(r.world);
  // A stability trial runs exactly maxSteps, whatever the probe's own length: a
  // barely unstable step needs many steps to show.
  r.trial = settings.maxSteps > 0;
  if (r.trial) r.endSteps = settings.maxSteps, r.endTime = INFINITY;
  r.window = std::max<long long>(1, std::min<long long>(1000, probe.steps / 10));
}

// The ground's force at the new state, evaluated on its own (exactly zero out of
// contact, unlike a momentum difference with its rounding).
void recordContact(ProbeRun& r, sim::NodeForces& contactForce) {
  sim::World& world = r.world;
  for (std::size_t k = 0; k < world.bodies.size(); ++k)
    contactForce[k].assign(world.bodies[k].mesh.nodeCount(), sim::Vec3::Zero());
  r.ground->addForces(world.bodies, world.time, contactForce);
  double fn = 0;
  for (const sim::Vec3& f : contactForce[r.b]) fn += f.dot(r.groundNormal);
  if (fn > 0) {
    if (r.contactStart < 0) r.contactStart = world.time - world.timeStep();
    r.contactEnd = world.time;
    r.peakForce = std::max(r.peakForce, fn);
  } else if (r.contactStart >= 0) {
    r.contactOver = true;  // the first contact is over
    if (!r.trial) r.endTime = world.time;
  }
}

// Steps to the end, recording what the probe measures; an unstable run is reported.
void stepAndRecord(ProbeRun& r, ProbeResult& result) {
  sim::World& world = r.world;
  sim::TetMesh& mesh = r.mesh;
  const ProbeSpec& probe = r.probe;
  // Energy drift of symplectic Euler is read from its conserved (shadow) energy
  // 1/2 sum m v_n . v_{n+1} + U(x_n): the naive 1/2 m v^2 + U oscillates by O(w h).
  const bool shadow = world.integrator == sim::Integrator::SymplecticEuler;
  sim::NodeForces contactForce(world.bodies.size());
  try {
    while (world.time < r.endTime * (1 - 1e-12) && (r.endSteps == 0 || world.steps < r.endSteps)) {
      const bool record = probe.type == ProbeSpec::Type::EnergyDrift &&
                          (world.steps < r.window || world.steps >= probe.steps - r.window);
      std::vector<sim::Vec3> before;
      double elastic = 0;
      if (record) {
        before = mesh.velocity;
        elastic = world.energies().elastic;
      }
      world.step();
      if (probe.type == ProbeSpec::Type::AxialFrequency || probe.type == ProbeSpec::Type::Cantilever) {
        const bool axial = probe.type == ProbeSpec::Type::AxialFrequency;
        r.times.push_back(world.time);
        r.values.push_back(axial ? meanDisplacement(mesh, r.ext.tip, 0) : -meanDisplacement(mesh, r.ext.tip, 2));
      } else if (probe.type == ProbeSpec::Type::HertzContact) {
        recordContact(r, contactForce);
      } else if (record) {
        double kinetic = 0;
        for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
          kinetic += 0.5 * mesh.mass[n] * (shadow ? before[n].dot(mesh.velocity[n]) : mesh.velocity[n].squaredNorm());
        const double energy = kinetic + (shadow ? elastic : world.energies().elastic);
        (world.steps <= r.window ? r.firstEnergy : r.lastEnergy) += energy / r.window;
      }
    }
  } catch (const Error& err) {
    if (err.kind() != ErrorKind::Unstable) throw;
    result.failure = err.what();
    result.unstable = true;
  }
}

// w(t) = w_s (1 - cos w t) + higher modes: the mean over whole periods is the static
// deflection. Whole periods: between the first crossing of the mean and the last one an
// even number of crossings later (a half period between two crossings is all one sign
// of the cosine), refined once.
double staticDeflection(const std::vector<double>& times, const std::vector<double>& values) {
  double mean = 0;
  for (double v : values) mean += v / std::max<std::size_t>(values.size(), 1);
  for (int pass = 0; pass < 2; ++pass) {
    auto c = crossingsOf(times, values, mean);
    if (c.size() % 2 == 0 && !c.empty()) c.pop_back();
    if (c.size() < 3) break;
    double sum = 0, span = 0;
    for (std::size_t i = 1; i < times.size(); ++i)
      if (times[i] > c.front() && times[i] <= c.back()) sum += values[i] * (times[i] - times[i - 1]), span += times[i] - times[i - 1];
    if (span > 0) mean = sum / span;
  }
  return mean;
}

// Without an exact answer: what a fracture run is judged by, compared with the finest
// run (the centre of mass's path end, the pieces, the crack area).
void addFractureQuantities(const ProbeRun& r, ProbeResult& result) {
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

void addQuantities(const ProbeRun& r, ProbeResult& result) {
  auto add = [&](std::string name, std::string unit, double measured, double exact) {
    result.quantities.push_back(Quantity{std::move(name), std::move(unit), measured, exact});
  };
  switch (r.probe.type) {
    case ProbeSpec::Type::AxialFrequency:
      add("axial_frequency", "Hz", crossingFrequency(crossingsOf(r.times, r.values, 0)), r.fAxial);
      break;
    case ProbeSpec::Type::Cantilever: {
      const double mean = staticDeflection(r.times, r.values);
      add("tip_deflection", "m", mean, r.deflection);
      add("bending_frequency", "Hz", crossingFrequency(crossingsOf(r.times, r.values, mean)), r.fBending);
      break;
    }
    case ProbeSpec::Type::HertzContact: {
      const Shape& s = r.scene.bodies[r.b].shape;
      const double radius = s.radius, v = std::abs(r.scene.bodies[r.b].velocity.dot(r.groundNormal));
      const double mass = r.rho * 4.0 / 3.0 * M_PI * radius * radius * radius, eStar = r.e / (1 - r.nu * r.nu);
      // Hertz, rigid plane: delta = (15 m v^2 / (16 E* sqrt R))^(2/5),
      // F = 4/3 E* sqrt(R) delta^(3/2), contact time 2.9432 delta / v.
      const double delta = std::pow(15 * mass * v * v / (16 * eStar * std::sqrt(radius)), 0.4);
      add("peak_force", "N", r.contactStart >= 0 ? r.peakForce : NAN,
          4.0 / 3.0 * eStar * std::sqrt(radius) * std::pow(delta, 1.5));
      add("contact_time", "s", r.contactOver ? r.contactEnd - r.contactStart : NAN, 2.9432 * delta / v);
      break;
    }
    case ProbeSpec::Type::EnergyDrift:
      add("energy_drift", "1",
          r.world.steps >= r.probe.steps && !r.trial ? (r.lastEnergy - r.firstEnergy) / r.firstEnergy : NAN, 0.0);
      break;
    case ProbeSpec::Type::CentreOfMass:
      addFractureQuantities(r, result);
      break;
  }
}

// The world of the probe's scene, or why there is none (an unstable set-up).
bool buildProbeWorld(const Scene& scene, const ProbeSettings& settings, BuiltWorld& built, ProbeResult& result) {
  try {
    built = buildWorld(scene, BuildOptions{.structuredBoxes = settings.structured});
    return true;
  } catch (const Error& err) {
    if (err.kind() != ErrorKind::Unstable) throw;
    result.failure = err.what();
    result.unstable = true;
    return false;
  }
}

}  // namespace

ProbeResult runProbe(Scene scene, const ProbeSettings& settings) {
  ProbeSpec probe;
  probe.type = ProbeSpec::Type::CentreOfMass;
  if (scene.measure) probe = *scene.measure;
  const std::size_t b = probedBody(scene, probe);
  if (settings.integrator) scene.integrator = *settings.integrator;
  if (settings.meshSize > 0)
    for (BodySpec& body : scene.bodies) body.meshSize = settings.meshSize;
  if (settings.stepFactor > 0) {
    scene.timeStep = 0;
    scene.safety = settings.stepFactor;  // World::automaticStep = safety x bound; > 1 allowed here
  }
  const sim::Material& mat = scene.materials.at(scene.bodies[b].material);

  ProbeResult result;
  const auto buildStart = Clock::now();
  BuiltWorld built;
  if (!buildProbeWorld(scene, settings, built, result)) return result;
  ProbeRun r{scene, probe, b, built.world, built.world.bodies[b].mesh, extentOf(built.world.bodies[b].mesh)};
  r.length = r.ext.maxX - r.ext.minX;
  r.e = mat.youngsModulus(), r.nu = mat.poissonRatio(), r.rho = mat.density;
  setInitialConditions(r, settings);
  // Re-initialize after the probe's initial conditions (forces, monitor).
  try {
    r.world.initialize();
  } catch (const Error& err) {
    if (err.kind() != ErrorKind::Unstable) throw;
    result.failure = err.what();
    result.unstable = true;
    return result;
  }
  result.buildSeconds = since(buildStart);
  result.step = r.world.timeStep();
  result.stableBound = r.world.stableStepBound().step;
  result.elements = r.mesh.elementCount();
  r.ground = built.parts.grounds.empty() ? nullptr : built.parts.grounds.front();
  planRun(r, settings);
  const auto runStart = Clock::now();
  stepAndRecord(r, result);
  result.seconds = since(runStart);
  result.steps = r.world.steps;
  addQuantities(r, result);
  return result;
}

}  // namespace fracture::app
