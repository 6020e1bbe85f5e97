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
  const double e = mat.youngsModulus(), nu = mat.poissonRatio(), rho = mat.density;

  ProbeResult result;
  const auto buildStart = Clock::now();
  BuiltWorld built;
  try {
    built = buildWorld(scene, BuildOptions{.structuredBoxes = settings.structured});
  } catch (const Error& err) {
    if (err.kind() != ErrorKind::Unstable) throw;
    result.failure = err.what();
    result.unstable = true;
    return result;
  }
  sim::World& world = built.world;
  sim::TetMesh& mesh = world.bodies[b].mesh;
  const Extent ext = extentOf(mesh);
  const double length = ext.maxX - ext.minX;

  // Initial conditions the probe defines, then re-initialize (forces, monitor).
  if (probe.type == ProbeSpec::Type::AxialFrequency) {
    requireShape(scene, probe, b, Shape::Type::Box, "box along x, clamped at its low-x end");
    if (probe.discreteMode) {
      const auto u = firstAxialMode(world.bodies[b], ext.minX, length, probe.amplitude);
      for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n] += u[n];
    } else {
      for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
        mesh.world[n].x() += probe.amplitude * std::sin(M_PI * (mesh.material[n].x() - ext.minX) / (2 * length));
    }
  } else if (probe.type == ProbeSpec::Type::EnergyDrift) {
    sim::Vec3 centroid = sim::Vec3::Zero();
    for (const sim::Vec3& x : mesh.world) centroid += x;
    centroid /= double(mesh.nodeCount());
    for (sim::Vec3& x : mesh.world) x = centroid + (1 + probe.stretch) * (x - centroid);
  }
  if (settings.seedAllModes) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1e-9 * length, 1e-9 * length);
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
      if (!mesh.fixed[n]) mesh.world[n] += sim::Vec3(u(rng), u(rng), u(rng));
  }
  try {
    world.initialize();
  } catch (const Error& err) {
    if (err.kind() != ErrorKind::Unstable) throw;
    result.failure = err.what();
    result.unstable = true;
    return result;
  }
  result.buildSeconds = since(buildStart);
  result.step = world.timeStep();
  result.stableBound = world.stableStepBound().step;
  result.elements = mesh.elementCount();

  // Per-probe run length and recorder.
  double endTime = scene.duration;
  long long endSteps = 0;
  std::vector<double> times, values;
  const sim::Vec3 groundNormal = [&] {
    for (const ObstacleSpec& o : scene.obstacles)
      if (o.type == ObstacleSpec::Type::Plane) return o.ground.normal;
    return sim::Vec3(0, 0, 1);
  }();
  sim::ExternalForce* ground = built.parts.grounds.empty() ? nullptr : built.parts.grounds.front();
  double fAxial = 0, fBending = 0, deflection = 0;
  if (probe.type == ProbeSpec::Type::AxialFrequency) {
    fAxial = std::sqrt(e / rho) / (4 * length);
    endTime = probe.periods / fAxial;
  } else if (probe.type == ProbeSpec::Type::Cantilever) {
    const Shape& s = requireShape(scene, probe, b, Shape::Type::Box, "box along x, clamped at its low-x end");
    const double h = s.size.z(), g = scene.gravity.norm();
    // Euler-Bernoulli: w = q L^4 / (8 E I) with q = rho g b h, I = b h^3 / 12;
    // f1 = (1.8751^2 / 2 pi L^2) sqrt(E I / rho A).
    deflection = 1.5 * rho * g * std::pow(length, 4) / (e * h * h);
    fBending = 1.875104 * 1.875104 / (2 * M_PI * length * length) * std::sqrt(e * h * h / (12 * rho));
    endTime = probe.periods / fBending;
  } else if (probe.type == ProbeSpec::Type::HertzContact) {
    requireShape(scene, probe, b, Shape::Type::Sphere, "sphere");
    if (!ground) throw inputError(probe.where + ": hertz_contact needs a ground plane under obstacles");
  } else if (probe.type == ProbeSpec::Type::EnergyDrift) {
    endSteps = probe.steps;
    endTime = INFINITY;
  }
  auto centreOfMass = [&] {
    sim::Vec3 c = sim::Vec3::Zero();
    double mass = 0;
    for (const sim::Body& body : world.bodies)
      for (std::size_t n = 0; n < body.mesh.nodeCount(); ++n) c += body.mesh.mass[n] * body.mesh.world[n], mass += body.mesh.mass[n];
    return sim::Vec3(c / mass);
  };
  const sim::Vec3 startCentre = centreOfMass();
  // A stability trial runs exactly maxSteps, whatever the probe's own length: a
  // barely unstable step needs many steps to show.
  const bool trial = settings.maxSteps > 0;
  if (trial) endSteps = settings.maxSteps, endTime = INFINITY;

  // Energy drift of symplectic Euler is read from its conserved (shadow) energy
  // 1/2 sum m v_n . v_{n+1} + U(x_n): the naive 1/2 m v^2 + U oscillates by O(w h).
  const bool shadow = world.integrator == sim::Integrator::SymplecticEuler;
  const long long window = std::max<long long>(1, std::min<long long>(1000, probe.steps / 10));
  double firstEnergy = 0, lastEnergy = 0;
  double peakForce = 0, contactStart = -1, contactEnd = -1;
  bool contactOver = false;
  sim::NodeForces contactForce(world.bodies.size());

  const auto runStart = Clock::now();
  try {
    while (world.time < endTime * (1 - 1e-12) && (endSteps == 0 || world.steps < endSteps)) {
      const bool record = probe.type == ProbeSpec::Type::EnergyDrift &&
                          (world.steps < window || world.steps >= probe.steps - window);
      std::vector<sim::Vec3> before;
      double elastic = 0;
      if (record) {
        before = mesh.velocity;
        elastic = world.energies().elastic;
      }
      world.step();
      switch (probe.type) {
        case ProbeSpec::Type::AxialFrequency:
          times.push_back(world.time);
          values.push_back(meanDisplacement(mesh, ext.tip, 0));
          break;
        case ProbeSpec::Type::Cantilever:
          times.push_back(world.time);
          values.push_back(-meanDisplacement(mesh, ext.tip, 2));
          break;
        case ProbeSpec::Type::HertzContact: {
          // The ground's force at the new state, evaluated on its own (exactly zero
          // out of contact, unlike a momentum difference with its rounding).
          for (std::size_t k = 0; k < world.bodies.size(); ++k)
            contactForce[k].assign(world.bodies[k].mesh.nodeCount(), sim::Vec3::Zero());
          ground->addForces(world.bodies, world.time, contactForce);
          double fn = 0;
          for (const sim::Vec3& f : contactForce[b]) fn += f.dot(groundNormal);
          if (fn > 0) {
            if (contactStart < 0) contactStart = world.time - world.timeStep();
            contactEnd = world.time;
            peakForce = std::max(peakForce, fn);
          } else if (contactStart >= 0) {
            contactOver = true;  // the first contact is over
            if (!trial) endTime = world.time;
          }
          break;
        }
        case ProbeSpec::Type::EnergyDrift:
          if (record) {
            double kinetic = 0;
            for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
              kinetic += 0.5 * mesh.mass[n] * (shadow ? before[n].dot(mesh.velocity[n]) : mesh.velocity[n].squaredNorm());
            const double energy = kinetic + (shadow ? elastic : world.energies().elastic);
            (world.steps <= window ? firstEnergy : lastEnergy) += energy / window;
          }
          break;
        case ProbeSpec::Type::CentreOfMass:
          break;
      }
    }
  } catch (const Error& err) {
    if (err.kind() != ErrorKind::Unstable) throw;
    result.failure = err.what();
    result.unstable = true;
  }
  result.seconds = since(runStart);
  result.steps = world.steps;

  auto add = [&](std::string name, std::string unit, double measured, double exact) {
    result.quantities.push_back(Quantity{std::move(name), std::move(unit), measured, exact});
  };
  switch (probe.type) {
    case ProbeSpec::Type::AxialFrequency:
      add("axial_frequency", "Hz", crossingFrequency(crossingsOf(times, values, 0)), fAxial);
      break;
    case ProbeSpec::Type::Cantilever: {
      // w(t) = w_s (1 - cos w t) + higher modes: the mean over whole periods is the
      // static deflection. Whole periods: between the first crossing of the mean and
      // the last one an even number of crossings later (a half period between two
      // crossings is all one sign of the cosine), refined once.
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
      add("tip_deflection", "m", mean, deflection);
      add("bending_frequency", "Hz", crossingFrequency(crossingsOf(times, values, mean)), fBending);
      break;
    }
    case ProbeSpec::Type::HertzContact: {
      const Shape& s = scene.bodies[b].shape;
      const double r = s.radius, v = std::abs(scene.bodies[b].velocity.dot(groundNormal));
      const double mass = rho * 4.0 / 3.0 * M_PI * r * r * r, eStar = e / (1 - nu * nu);
      // Hertz, rigid plane: delta = (15 m v^2 / (16 E* sqrt R))^(2/5),
      // F = 4/3 E* sqrt(R) delta^(3/2), contact time 2.9432 delta / v.
      const double delta = std::pow(15 * mass * v * v / (16 * eStar * std::sqrt(r)), 0.4);
      add("peak_force", "N", contactStart >= 0 ? peakForce : NAN, 4.0 / 3.0 * eStar * std::sqrt(r) * std::pow(delta, 1.5));
      add("contact_time", "s", contactOver ? contactEnd - contactStart : NAN,
          2.9432 * delta / v);
      break;
    }
    case ProbeSpec::Type::EnergyDrift:
      add("energy_drift", "1", world.steps >= probe.steps && !trial ? (lastEnergy - firstEnergy) / firstEnergy : NAN, 0.0);
      break;
    case ProbeSpec::Type::CentreOfMass: {
      // Without an exact answer: what a fracture run is judged by, compared with the
      // finest run (the centre of mass's path end, the pieces, the crack area).
      double pieces = 0, crackArea = 0;
      for (const sim::Body& body : world.bodies) {
        pieces += double(sim::fragments(body.mesh).size());
        for (const sim::BoundaryFace& f : sim::boundaryFaces(body.mesh))
          if (f.fracture) {
            const auto& u = body.mesh.material;
            crackArea += 0.5 * (u[f.nodes[1]] - u[f.nodes[0]]).cross(u[f.nodes[2]] - u[f.nodes[0]]).norm();
          }
      }
      const bool ok = !result.unstable;
      add("com_displacement", "m", ok ? (centreOfMass() - startCentre).norm() : NAN, NAN);
      add("fragments", "1", ok ? pieces : NAN, NAN);
      // Each crack face bounds both of its sides: half the fracture surface.
      add("crack_area", "m^2", ok ? crackArea / 2 : NAN, NAN);
      break;
    }
  }
  return result;
}

}  // namespace fracture::app
