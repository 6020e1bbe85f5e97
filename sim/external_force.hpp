#pragma once
// The interface through which sim asks for forces it does not compute itself
// (contact with obstacles and between bodies: collide/ implements it, app wires it).
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "sim/body.hpp"

namespace fracture::sim {

class StateWriter;
class StateReader;

using NodeForces = std::vector<std::vector<Vec3>>;  // [body][node], N

class ExternalForce {
public:
  virtual ~ExternalForce() = default;
  virtual std::string_view name() const = 0;
  // Adds this source's forces on every body's nodes at time t (world state in `bodies`).
  virtual void addForces(std::span<const Body> bodies, double time, NodeForces& force) = 0;
  // Adds (df/dx) dx + (df/dv) dv, for the Taylor scheme's jerk. Default: none.
  virtual void addForceDifferential(std::span<const Body> bodies, double time, const NodeForces& dx,
                                    const NodeForces& dv, NodeForces& df) {}
  // Upper bounds, for the automatic step. addNodeOmegaSq adds to nodeOmegaSq[n], at each
  // node n of `body`, a bound on the sum of row n of |M^-1 dF/dx| for this force's F
  // (1/s^2; Gershgorin's row sum, any value at fixed nodes): World::stableStepBound adds
  // the rows of all forces to the elements' bound node by node. dampingRateBound bounds
  // the damping rate c/m (1/s) it can add at any node.
  virtual void addNodeOmegaSq(const Body& body, std::vector<double>& nodeOmegaSq) const {}
  // For the in-reach step bound (sim::ContactBound::InReach): sets mark[n] = 1 at every
  // node n of bodies[b] this force can act on at the current positions, and at those
  // within about `reach` (m) of that; its addNodeOmegaSq row then counts only there.
  // `mark` comes sized to the body's nodes, all 0. Returns false when it cannot tell (a
  // list it keeps is out of date): its row then counts at every node. Default: false.
  virtual bool markNodesInReach(std::span<const Body> bodies, std::size_t b, double reach,
                                std::vector<std::uint8_t>& mark) const {
    return false;
  }
  virtual double dampingRateBound(const Body& body) const { return 0; }
  // Energy stored in this force (a penalty potential), J; 0 if not tracked.
  virtual double potentialEnergy(std::span<const Body> bodies) const { return 0; }
  // Kinetic plus gravitational energy of rigid bodies this source moves, J (so the
  // stability monitor sees energy exchanged with them), and the work it has done on
  // the world from outside (a scripted path injects energy), J.
  virtual double rigidEnergy() const { return 0; }
  // The kinetic part of rigidEnergy(), J: a thrown projectile's energy, which the
  // monitor's energy scale must count (sim/stability_monitor.hpp).
  virtual double rigidKineticEnergy() const { return 0; }
  virtual double injectedWork() const { return 0; }
  // Called before each step's addForces with the step h (s) those forces will act over:
  // a damper or friction capped so that one step removes at most half a velocity takes
  // the cap from this h (a step shortened to land on a frame time has its own, looser
  // cap, over its shorter time). Default: nothing.
  virtual void beginStep(double h) {}
  // Called once per step after the deformable bodies are integrated: advance any
  // state of its own (a rigid projectile, a scripted path) by h, consistently with the
  // forces it applied in this step's addForces.
  virtual void advance(std::span<const Body> bodies, double time, double h) {}
  // Checkpoints (sim/state_archive.hpp): every member that carries over from one step to
  // the next and changes the bits of later steps (caches fixed at first sight, the
  // largest step so far, a rigid body's state). loadState runs on a source built from
  // the same scene, after the bodies' meshes are restored. A source with such state that
  // does not write it breaks bit-identical resume.
  virtual void saveState(StateWriter& out, std::span<const Body> bodies) const {}
  virtual void loadState(StateReader& in, std::span<const Body> bodies) {}
};

// Work done after each integration step (fracture and remeshing).
class PostStepStage {
public:
  virtual ~PostStepStage() = default;
  virtual std::string_view name() const = 0;
  // Returns true when it changed a mesh (the cached step bound is then recomputed).
  virtual bool afterStep(std::span<Body> bodies, double time) = 0;
  // Checkpoints, as for ExternalForce.
  virtual void saveState(StateWriter& out, std::span<const Body> bodies) const {}
  virtual void loadState(StateReader& in, std::span<const Body> bodies) {}
};

}  // namespace fracture::sim
