#include "sim/world.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/check.hpp"
#include "sim/error.hpp"
#include "sim/time_step.hpp"

namespace fracture::sim {

namespace {

void resizeLike(const std::vector<Body>& bodies, NodeForces& f) {
  f.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) f[b].resize(bodies[b].mesh.nodeCount());
}

void zero(NodeForces& f) {
  for (auto& v : f) std::fill(v.begin(), v.end(), Vec3::Zero());
}

// Applies fn(n) to every node index of a mesh, in parallel (each node independent).
template <class Fn>
void forEachNode(std::size_t count, Fn fn) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 2048), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t n = r.begin(); n < r.end(); ++n) fn(n);
  });
}

}  // namespace

void World::initialize() {
  resizeLike(bodies, force_);
  lastPass_.assign(bodies.size(), ForcePassSummary{});
  checkBudget();
  requireRepresentableGeometry(*this);  // before the step, which a degenerate mesh makes 0
  refreshStep();
  // Fill lastPass_ (elastic energy and Jacobians) for the initial state.
  computeForces(force_);
  monitor.arm(*this);
}

World::BoundRows World::boundRows(std::size_t b) const {
  const TetMesh& m = bodies[b].mesh;
  BoundRows rows(1 + externalForces.size());
  rows[0].assign(m.nodeCount(), 0.0);
  for (std::size_t e = 0; e < m.elementCount(); ++e)
    for (int32_t n : m.elements[e]) rows[0][n] = std::max(rows[0][n], m.omegaSqBound[e]);
  for (std::size_t f = 0; f < externalForces.size(); ++f) {
    rows[1 + f].assign(m.nodeCount(), 0.0);
    externalForces[f]->addNodeOmegaSq(bodies[b], rows[1 + f]);
  }
  return rows;
}

std::vector<StepBoundTerm> World::termsAt(std::size_t b, const BoundRows& rows,
                                          const std::vector<std::vector<std::uint8_t>>* inReach,
                                          std::size_t* binding) const {
  const Body& body = bodies[b];
  const TetMesh& m = body.mesh;
  std::vector<StepBoundTerm> terms;
  terms.push_back({"elements", 0.0, 0.0, 0.0});
  // A force whose rows count nowhere adds no damping either.
  std::vector<const std::vector<std::uint8_t>*> mask(rows.size(), nullptr);
  for (std::size_t f = 0; f < externalForces.size(); ++f) {
    double rate = externalForces[f]->dampingRateBound(body);
    if (inReach && !(*inReach)[f].empty()) {
      mask[1 + f] = &(*inReach)[f];
      if (std::find(mask[1 + f]->begin(), mask[1 + f]->end(), std::uint8_t(1)) == mask[1 + f]->end()) rate = 0;
    }
    terms.push_back({externalForces[f]->name(), 0.0, 0.0, rate});
  }
  const auto counts = [&](std::size_t t, std::size_t n) { return !mask[t] || (*mask[t])[n]; };
  // The free nodes bind (a body held at every node: all of them, so that its bound stays
  // its elements').
  bool anyFree = false;
  for (std::size_t n = 0; n < m.nodeCount() && !anyFree; ++n) anyFree = !m.fixed[n] && m.mass[n] > 0;
  double best = -1;
  std::size_t node = 0;
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    if (anyFree && !(!m.fixed[n] && m.mass[n] > 0)) continue;
    double sum = 0;
    for (std::size_t t = 0; t < rows.size(); ++t) {
      if (!counts(t, n)) continue;
      sum += rows[t][n];
      terms[t].largest = std::max(terms[t].largest, rows[t][n]);
    }
    if (sum > best) best = sum, node = n;
  }
  for (std::size_t t = 0; t < rows.size(); ++t) terms[t].omegaSq = counts(t, node) ? rows[t][node] : 0.0;
  if (binding) *binding = node;
  return terms;
}

std::vector<StepBoundTerm> World::stepBoundTerms(std::size_t b, std::size_t* binding) const {
  if (bodies[b].mesh.elementCount() == 0) return {};
  return termsAt(b, boundRows(b), nullptr, binding);
}

StepBound World::boundOf(std::size_t b, const std::vector<StepBoundTerm>& terms, std::size_t node,
                         bool closedForm) const {
  double omegaSq = 0;  // the node-by-node sum at the binding node (world.hpp)
  double dampingRate = 0;
  for (const StepBoundTerm& t : terms) {
    omegaSq += t.omegaSq;
    dampingRate += t.dampingRate;
  }
  // The imex step takes the viscous stress implicitly: only the explicit (contact)
  // damping enters its bound.
  double dampingTime = integrator == Integrator::Imex ? 0.0 : bodies[b].materials().maxDampingTime();
  // A damper of rate g = c/m on a mode of frequency w has damping ratio g / (2 w),
  // the same as stiffness-proportional damping with time g / w^2 at that mode.
  if (omegaSq > 0) dampingTime = std::max(dampingTime, dampingRate / omegaSq);
  const double omega = std::sqrt(omegaSq);
  const bool symplectic = integrator == Integrator::Imex || integrator == Integrator::SymplecticEuler;
  const double h = closedForm && symplectic ? symplecticStableStep(omega, dampingTime)
                                            : systemStableStep(integrator, omega, dampingTime);
  return StepBound{h, omega, dampingTime, b, node};
}

StepBound World::stableStepBound() const {
  StepBound best;
  best.step = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].mesh.elementCount() == 0) continue;
    std::size_t node = 0;
    const std::vector<StepBoundTerm> terms = stepBoundTerms(b, &node);
    const StepBound h = boundOf(b, terms, node);
    if (h.step < best.step) best = h;
  }
  return best;
}

StepBound World::inReachStepBound(bool* told) {
  if (inReachRows_.size() != bodies.size()) {
    inReachRows_.assign(bodies.size(), {});
    inReachDistance_.assign(bodies.size(), 0.0);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const TetMesh& m = bodies[b].mesh;
      if (m.elementCount() == 0) continue;
      inReachRows_[b] = boundRows(b);
      inReachDistance_[b] = 0.25 * meanMinimumAltitude(m);
    }
  }
  StepBound best;
  best.step = std::numeric_limits<double>::infinity();
  std::vector<std::vector<std::uint8_t>> inReach(externalForces.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].mesh.elementCount() == 0) continue;
    for (std::size_t f = 0; f < externalForces.size(); ++f) {
      inReach[f].assign(bodies[b].mesh.nodeCount(), 0);
      if (!externalForces[f]->markNodesInReach(bodies, b, inReachDistance_[b], inReach[f])) {
        inReach[f].clear();
        if (told) *told = false;
      }
    }
    if (told && !*told) return best;  // the caller keeps its step: no bound to find
    std::size_t node = 0;
    const std::vector<StepBoundTerm> terms = termsAt(b, inReachRows_[b], &inReach, &node);
    const StepBound h = boundOf(b, terms, node, true);
    if (h.step < best.step) best = h;
  }
  return best;
}

double World::automaticStep() const {
  const double safety = safetyFactor > 0 ? safetyFactor : kDefaultSafetyFactor;
  return safety * stableStepBound().step;
}

void World::refreshStep() {
  if (requestedStep > 0) {
    dt_ = requestedStep;
    return;
  }
  StepBound bound = stableStepBound();
  const double safety = safetyFactor > 0 ? safetyFactor : kDefaultSafetyFactor;
  if (massScaling.enabled && bound.step > 0 && std::isfinite(bound.step)) {
    // The target comes from the first automatic step. A target_fraction above 1 asks for
    // a longer step than the mesh as meshed allows: its stiffest elements get mass at the
    // start, moving at the scene's initial velocity (sim/mass_scaling.hpp).
    const bool atStart = !(massTarget_ > 0);
    if (atStart) massTarget_ = massScaling.targetFraction * safety * bound.step;
    if (safety * bound.step < massTarget_ &&
        applyMassScaling(atStart ? AddedMassVelocity::Initial : AddedMassVelocity::KeepMomentum))
      bound = stableStepBound();
  }
  if (!(bound.step > 0) || !std::isfinite(bound.step)) {
    std::ostringstream s;
    s << "integrator " << integratorName(integrator) << " has no stable time step for body '"
      << (bodies.empty() ? "" : bodies[bound.body].name) << "': ";
    if (integrator == Integrator::ForwardEuler || integrator == Integrator::Taylor2)
      s << "forward Euler and Taylor are unstable at any step without damping (phi, psi = 0). "
           "Use integrator.method: symplectic_euler, add damping, or set integrator.time_step explicitly";
    else  // symplectic Euler and imex have a positive step for any finite stiffness
      s << "its stable-step bound is " << bound.step << " s, which only a degenerate mesh or material gives "
           "(check the mesh's scale and the material constants)";
    throw Error(ErrorKind::Unstable, s.str());
  }
  dt_ = safety * bound.step;  // = automaticStep()
  inReachRows_.clear();  // the masses or the mesh changed
  if (contactBound == ContactBound::InReach) {
    // A force that cannot tell counts everywhere here: after a remesh, fragment contact's
    // list is out of date, and a crack's new faces touch where they opened. Closed form
    // (symplecticStableStep), as after every step; mass scaling above decided on the
    // search's bound.
    const double local = safety * inReachStepBound().step;
    if (local > 0 && std::isfinite(local)) dt_ = local;
  }
}

void World::followInReachStep() {
  // A step when a force cannot tell its reach (fragment contact's list is found again at
  // the next step once a node has moved past its margin) keeps the last step: counting
  // that force everywhere for that one step made the step flicker at every such search,
  // and symplectic Euler, whose energy is kept only at a fixed step, took energy from the
  // flicker (two blocks on the ground, undamped: 0.163 J to 0.54 J in 4.7 s, until the
  // monitor stopped it; tests/collide/contact_law_energy_test.cpp). A contact the new
  // list finds may need a shorter step than that one kept (docs/integrators.md,
  // "Contact rows in reach").
  const double safety = safetyFactor > 0 ? safetyFactor : kDefaultSafetyFactor;
  bool told = true;
  const double local = safety * inReachStepBound(&told).step;
  if (told && local > 0 && std::isfinite(local)) dt_ = local;
}

bool World::applyMassScaling(AddedMassVelocity velocity) {
  omegaSqCap_.resize(bodies.size(), -1.0);
  bool scaled = false;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    Body& body = bodies[b];
    TetMesh& mesh = body.mesh;
    if (mesh.elementCount() == 0) continue;
    if (omegaSqCap_[b] < 0) omegaSqCap_[b] = elementOmegaSqCap(b, massTarget_);
    const double cap = omegaSqCap_[b];
    if (!(cap > 0) || !(*std::max_element(mesh.omegaSqBound.begin(), mesh.omegaSqBound.end()) > cap)) continue;
    const double added = mesh.addedMass(body.materials());
    const double budget = std::max(0.0, massScaling.maxAddedMassFraction * (mesh.totalMass() - added) - added);
    const MassScalingResult r = scaleMasses(mesh, body.materials(), cap, budget, velocity);
    scaled = scaled || r.elementsScaled > 0;
    if (r.budgetExhausted && massScalingWarning.empty()) {
      std::ostringstream s;
      s << "mass scaling: body '" << body.name << "' needs more than integrator.mass_scaling.max_added_mass = "
        << massScaling.maxAddedMassFraction << " of its mass at t = " << time
        << " s; the time step falls below the target " << massTarget_ << " s from here";
      massScalingWarning = s.str();
    }
  }
  return scaled;
}

double World::elementOmegaSqCap(std::size_t body, double step) const {
  const double safety = safetyFactor > 0 ? safetyFactor : kDefaultSafetyFactor;
  const double dampingTime = integrator == Integrator::Imex ? 0.0 : bodies[body].materials().maxDampingTime();
  return omegaSqForStep(integrator, dampingTime, safety, step);
}

double World::addedMass() const {
  double sum = 0;
  for (const Body& b : bodies) sum += b.mesh.addedMass(b.materials());
  return sum;
}

double World::addedMassFraction() const {
  double total = 0;
  for (const Body& b : bodies) total += b.mesh.totalMass();
  const double added = addedMass();
  return total - added > 0 ? added / (total - added) : 0.0;
}

void World::computeForces(NodeForces& force) {
  zero(force);
  {
    ScopedStage t(times, "forces");
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      Body& body = bodies[b];
      lastPass_[b] = addInternalForces(body.mesh, body.materials(), body.scratch, force[b]);
      const Vec3 g = gravity;
      forEachNode(body.mesh.nodeCount(), [&](std::size_t n) { force[b][n] += body.mesh.mass[n] * g; });
    }
  }
  // One stage per external force ("contact:ground", "contact:tet_contact", ...), so the
  // run log says which contact stages ran and what each cost.
  for (auto& ext : externalForces) {
    ScopedStage t(times, "contact:" + std::string(ext->name()));
    ext->addForces(bodies, time, force);
  }
}

void World::advanceTo(double t) {
  // A remainder below a millionth of a step is rounding, not time to simulate.
  while (t - time > 1e-6 * dt_) {
    if (interrupt && interrupt->load(std::memory_order_relaxed)) {
      std::ostringstream s;
      s << "interrupted at t = " << time << " s (step " << steps << ")";
      throw Error(ErrorKind::Interrupted, s.str());
    }
    stepBy(std::min(dt_, t - time));
  }
  time = t;
}

void World::stepBy(double h) {
  FRACTURE_DCHECK(h > 0 && std::isfinite(h), "step " + std::to_string(h) + " s");
  for (auto& ext : externalForces) ext->beginStep(h);
  computeForces(force_);
  if (integrator == Integrator::Taylor2) {
    // Jerk j = M^-1 (df/dx . v + df/dv . a) (docs/method.md sec. 3).
    ScopedStage t(times, "jerk");
    resizeLike(bodies, accel_);
    resizeLike(bodies, jerkForce_);
    zero(jerkForce_);
    NodeForces velocity(bodies.size());
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const TetMesh& m = bodies[b].mesh;
      velocity[b] = m.velocity;
      forEachNode(m.nodeCount(), [&](std::size_t n) {
        accel_[b][n] = m.fixed[n] ? Vec3::Zero() : Vec3(force_[b][n] / m.mass[n]);
      });
      addInternalForceDifferential(m, bodies[b].materials(), m.velocity, accel_[b], bodies[b].scratch, jerkForce_[b]);
    }
    for (auto& ext : externalForces) ext->addForceDifferential(bodies, time, velocity, accel_, jerkForce_);
  }
  {
    ScopedStage t(times, "integrate");
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      TetMesh& m = bodies[b].mesh;
      const std::vector<Vec3>& f = force_[b];
      switch (integrator) {
        case Integrator::SymplecticEuler:
          forEachNode(m.nodeCount(), [&](std::size_t n) {
            if (m.fixed[n]) return;
            m.velocity[n] += h / m.mass[n] * f[n];
            m.world[n] += h * m.velocity[n];
          });
          break;
        case Integrator::ForwardEuler:
          forEachNode(m.nodeCount(), [&](std::size_t n) {
            if (m.fixed[n]) return;
            m.world[n] += h * m.velocity[n];
            m.velocity[n] += h / m.mass[n] * f[n];
          });
          break;
        case Integrator::Imex:
          break;  // integrateImex below
        case Integrator::Taylor2:
          forEachNode(m.nodeCount(), [&](std::size_t n) {
            if (m.fixed[n]) return;
            const Vec3 a = accel_[b][n];
            const Vec3 j = jerkForce_[b][n] / m.mass[n];
            m.world[n] += h * m.velocity[n] + (h * h / 2) * a;
            m.velocity[n] += h * a + (h * h / 2) * j;
          });
          break;
      }
    }
  }
  if (integrator == Integrator::Imex) integrateImex(h);
  for (auto& ext : externalForces) {
    ScopedStage t(times, "contact:" + std::string(ext->name()));
    ext->advance(bodies, time, h);
  }
  time += h;
  ++steps;
  {
    ScopedStage t(times, "monitor");
    monitor.check(*this);
  }
  bool changed = false;
  for (auto& stage : postStepStages) {
    ScopedStage t(times, std::string(stage->name()));
    changed = stage->afterStep(bodies, time) || changed;
  }
  if (changed) {
    ScopedStage t(times, "step_bound");  // the new step after a remesh
    resizeLike(bodies, force_);
    refreshStep();
    checkBudget();
  } else if (contactBound == ContactBound::InReach && !(requestedStep > 0)) {
    // The forces' reach at the new positions (the next step's forces are found there).
    ScopedStage t(times, "step_bound");
    followInReachStep();
  }
}

void World::integrateImex(double h) {
  ScopedStage t(times, "viscous_solve");
  lastSolve_.assign(bodies.size(), ViscousSolve{});
  solveScratch_.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    TetMesh& m = bodies[b].mesh;
    const Materials material = bodies[b].materials();
    const std::vector<Vec3>& f = force_[b];
    if (!material.anyViscous()) {
      // No viscosity: D = 0 and the step is symplectic Euler's.
      forEachNode(m.nodeCount(), [&](std::size_t n) {
        if (m.fixed[n]) return;
        m.velocity[n] += h / m.mass[n] * f[n];
        m.world[n] += h * m.velocity[n];
      });
      continue;
    }
    hf_.resize(m.nodeCount());
    forEachNode(m.nodeCount(), [&](std::size_t n) { hf_[n] = h * f[n]; });
    // The force pass of this step left the body's blocks current.
    lastSolve_[b] = solveViscousStep(m, material, h, hf_, bodies[b].scratch, solveScratch_[b], dv_);
    viscousIterations += lastSolve_[b].iterations;
    forEachNode(m.nodeCount(), [&](std::size_t n) {
      if (m.fixed[n]) return;
      m.velocity[n] += dv_[n];
      m.world[n] += h * m.velocity[n];
    });
  }
}

void World::checkBudget() const {
  std::size_t nodes = 0, elements = 0;
  for (const Body& b : bodies) {
    nodes += b.mesh.nodeCount();
    elements += b.mesh.elementCount();
  }
  std::ostringstream s;
  if (maxElements > 0 && elements > maxElements)
    s << "the mesh grew to " << elements << " elements, past the budget limits.max_elements = " << maxElements;
  else if (maxNodes > 0 && nodes > maxNodes)
    s << "the mesh grew to " << nodes << " nodes, past the budget limits.max_nodes = " << maxNodes;
  else
    return;
  s << " at t = " << time << " s (step " << steps << "); raise the limit or coarsen the mesh";
  throw Error(ErrorKind::Budget, s.str());
}

Energies World::energies() const {
  Energies e;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const TetMesh& m = bodies[b].mesh;
    for (std::size_t n = 0; n < m.nodeCount(); ++n) {
      e.kinetic += 0.5 * m.mass[n] * m.velocity[n].squaredNorm();
      e.gravity -= m.mass[n] * gravity.dot(m.world[n]);
    }
    // Evaluated at the current positions, not taken from the last force pass (which saw
    // the state before the step), so kinetic and elastic energy refer to one instant.
    const Materials materials = bodies[b].materials();
    for (std::size_t el = 0; el < m.elementCount(); ++el)
      e.elastic += elementEnergy(deformationGradient(m, el), m.volume[el], materials[m.elementMaterial(el)]);
  }
  for (const auto& ext : externalForces) {
    e.contact += ext->potentialEnergy(bodies) + ext->rigidEnergy();
    e.injected += ext->injectedWork();
  }
  return e;
}

}  // namespace fracture::sim
