// What a checkpoint keeps of the world (World::saveState / loadState), the monitor and
// the fracture stage. Every array of every mesh is written as it is, including the
// cached per-element data and the incidence, rather than recomputed on load: a
// recomputation would be the same arithmetic, but storing it makes "resumed = never
// stopped" hold by construction, whatever the remesher's history left in them.
#include <sstream>

#include "sim/fracture.hpp"
#include "sim/world.hpp"

namespace fracture::sim {

namespace {

// Raw arrays are written as they lie in memory: no padding may hide in them (the state
// hash is taken over these bytes).
static_assert(sizeof(Vec3) == 3 * sizeof(double));
static_assert(sizeof(ShapeGradients) == 12 * sizeof(double));
static_assert(sizeof(Tet) == 4 * sizeof(int32_t));

constexpr std::uint32_t kWorldTag = 0x444c5257;  // "WRLD"
constexpr std::uint32_t kBodyTag = 0x59444f42;   // "BODY"

// `materials`: the body has several (Body::regionMaterials), so its elements' material
// indices are kept too; a one-material body writes the same bytes as before they existed
// (the scene, which a resume reads again, says which).
void saveMesh(const TetMesh& m, StateWriter& out, bool materials) {
  out.value(kBodyTag);
  out.array(m.material);
  out.array(m.world);
  out.array(m.velocity);
  out.array(m.mass);
  out.array(m.fixed);
  out.array(m.elements);
  out.array(m.beta);
  out.array(m.volume);
  out.array(m.omegaSqBound);
  out.array(m.originalFaces);
  out.array(m.massScale);
  if (materials) out.array(m.materialIndex);
  out.array(m.incidenceStart);
  out.array(m.incidence);
  out.value(m.version);
}

void loadMesh(TetMesh& m, StateReader& in, const std::string& body, std::size_t materialCount) {
  const bool materials = materialCount > 1;
  in.expect(in.value<std::uint32_t>() == kBodyTag, "body '" + body + "' does not start where expected");
  in.array(m.material);
  in.array(m.world);
  in.array(m.velocity);
  in.array(m.mass);
  in.array(m.fixed);
  in.array(m.elements);
  in.array(m.beta);
  in.array(m.volume);
  in.array(m.omegaSqBound);
  in.array(m.originalFaces);
  in.array(m.massScale);
  if (materials)
    in.array(m.materialIndex);
  else
    m.materialIndex.clear();
  in.array(m.incidenceStart);
  in.array(m.incidence);
  in.value(m.version);
  const std::size_t nn = m.material.size(), ne = m.elements.size();
  bool ok = m.world.size() == nn && m.velocity.size() == nn && m.mass.size() == nn && m.fixed.size() == nn &&
            m.beta.size() == ne && m.volume.size() == ne && m.omegaSqBound.size() == ne &&
            m.originalFaces.size() == ne && (m.massScale.empty() || m.massScale.size() == ne) &&
            (m.materialIndex.empty() || m.materialIndex.size() == ne) &&
            m.incidenceStart.size() == nn + 1 && m.incidence.size() == 4 * ne;
  for (std::size_t e = 0; ok && e < ne; ++e)
    for (int32_t n : m.elements[e]) ok = ok && n >= 0 && std::size_t(n) < nn;
  for (uint8_t k : m.materialIndex) ok = ok && k < materialCount;
  in.expect(ok, "the mesh of body '" + body + "' is inconsistent");
}

// One source's state as a length-prefixed blob, so a reader that takes too little or
// too much is caught at its own boundary.
template <class Source>
void saveBlob(const Source& s, StateWriter& out, std::span<const Body> bodies) {
  StateWriter blob;
  s.saveState(blob, bodies);
  out.string(s.name());
  out.string(blob.bytes());
}

template <class Source>
void loadBlob(Source& s, StateReader& in, std::span<const Body> bodies) {
  const std::string name = in.string();
  in.expect(name == s.name(), "it holds the state of '" + name + "' where this scene has '" + std::string(s.name()) + "'");
  const std::string bytes = in.string();
  StateReader blob(bytes, "the state of '" + name + "'");
  s.loadState(blob, bodies);
  blob.expect(blob.remaining() == 0, "bytes left over");
}

void saveStatistics(const FractureStatistics& s, StateWriter& out) {
  out.value(s.steps);
  out.value(s.elementsScreened);
  out.value(s.elementsChecked);
  out.value(s.nodesFailed);
  out.value(s.nodesSplit);
  out.value(s.splitsRejected);
  out.value(s.elementsAdded);
  out.value(s.nodesAdded);
  out.value(s.pinchesSeparated);
  out.value(s.peakSeparationRatio);
}

void loadStatistics(FractureStatistics& s, StateReader& in) {
  in.value(s.steps);
  in.value(s.elementsScreened);
  in.value(s.elementsChecked);
  in.value(s.nodesFailed);
  in.value(s.nodesSplit);
  in.value(s.splitsRejected);
  in.value(s.elementsAdded);
  in.value(s.nodesAdded);
  in.value(s.pinchesSeparated);
  in.value(s.peakSeparationRatio);
}

void saveVec(const Vec3& v, StateWriter& out) { out.raw(v.data(), sizeof(double) * 3); }
void loadVec(Vec3& v, StateReader& in) { in.raw(v.data(), sizeof(double) * 3); }

}  // namespace

void StabilityMonitor::saveState(StateWriter& out) const {
  out.value(referenceEnergy_);
  out.value(energyScale_);
  out.value(runawayFactor);
  out.value(energyCheckInterval);
}

void StabilityMonitor::loadState(StateReader& in) {
  in.value(referenceEnergy_);
  in.value(energyScale_);
  in.value(runawayFactor);
  in.value(energyCheckInterval);
}

void FractureStage::saveState(StateWriter& out, std::span<const Body>) const {
  saveStatistics(total_, out);
  saveStatistics(frame_.statistics, out);
  out.value<std::uint64_t>(frame_.events.size());
  for (const FractureEvent& e : frame_.events) {
    out.value<std::uint64_t>(e.body);
    out.value(e.time);
    out.value(e.node);
    out.value(e.nodeMinus);
    out.value(e.separation);
    saveVec(e.normal, out);
    saveVec(e.position, out);
    out.value(e.bisections);
    out.value(e.elementsAdded);
  }
}

void FractureStage::loadState(StateReader& in, std::span<const Body>) {
  loadStatistics(total_, in);
  loadStatistics(frame_.statistics, in);
  const std::uint64_t n = in.value<std::uint64_t>();
  in.expect(n <= in.remaining(), "too many fracture events");
  frame_.events.assign(n, FractureEvent{});
  for (FractureEvent& e : frame_.events) {
    e.body = in.value<std::uint64_t>();
    in.value(e.time);
    in.value(e.node);
    in.value(e.nodeMinus);
    in.value(e.separation);
    loadVec(e.normal, in);
    loadVec(e.position, in);
    in.value(e.bisections);
    in.value(e.elementsAdded);
  }
  scratch_.clear();
}

void World::saveState(StateWriter& out) const {
  out.value(kWorldTag);
  out.value(time);
  out.value(steps);
  out.value(dt_);
  monitor.saveState(out);
  out.value<std::uint64_t>(bodies.size());
  for (const Body& b : bodies) {
    out.string(b.name);
    saveMesh(b.mesh, out, !b.regionMaterials.empty());
  }
  // The viscous solve's warm start (implicit_viscosity.cpp): its start changes the
  // answer's last bits, so a resumed run needs it to match the uninterrupted one. Only
  // imex has it (the integrator is the scene's, so a load reads what the save wrote).
  for (std::size_t b = 0; integrator == Integrator::Imex && b < bodies.size(); ++b) {
    const ViscousSolveScratch none;
    const ViscousSolveScratch& ws = b < solveScratch_.size() ? solveScratch_[b] : none;
    out.value<std::uint64_t>(ws.history.size());
    for (const auto& a : ws.history) {
      out.array(a.dv);
      out.value(a.h);
    }
  }
  out.value<std::uint64_t>(externalForces.size());
  for (const auto& f : externalForces) saveBlob(*f, out, bodies);
  out.value<std::uint64_t>(postStepStages.size());
  for (const auto& s : postStepStages) saveBlob(*s, out, bodies);
}

void World::loadState(StateReader& in) {
  in.expect(in.value<std::uint32_t>() == kWorldTag, "the world state does not start where expected");
  in.value(time);
  in.value(steps);
  in.value(dt_);
  inReachRows_.clear();  // the in-reach bound's rows follow the restored meshes
  monitor.loadState(in);
  in.expect(in.value<std::uint64_t>() == bodies.size(), "it holds a different number of bodies than the scene");
  for (Body& b : bodies) {
    const std::string name = in.string();
    in.expect(name == b.name, "it holds body '" + name + "' where the scene has '" + b.name + "'");
    loadMesh(b.mesh, in, b.name, b.materials().size());
    b.scratch = ForceScratch{};  // rebuilt from the restored mesh at the next force pass
  }
  solveScratch_.assign(bodies.size(), ViscousSolveScratch{});
  for (std::size_t b = 0; integrator == Integrator::Imex && b < bodies.size(); ++b) {
    auto& history = solveScratch_[b].history;
    const auto k = in.value<std::uint64_t>();
    in.expect(k <= kWarmStartDepth, "the viscous warm start of body '" + bodies[b].name + "' is too deep");
    history.resize(k);
    for (auto& a : history) {
      in.array(a.dv);
      in.value(a.h);
      in.expect(a.dv.size() <= bodies[b].mesh.nodeCount() && a.h > 0,
                "the viscous warm start of body '" + bodies[b].name + "' does not fit its mesh");
    }
  }
  in.expect(in.value<std::uint64_t>() == externalForces.size(), "it holds a different set of contact forces");
  for (auto& f : externalForces) loadBlob(*f, in, bodies);
  in.expect(in.value<std::uint64_t>() == postStepStages.size(), "it holds a different set of post-step stages");
  for (auto& s : postStepStages) loadBlob(*s, in, bodies);
  // Buffers sized for the restored meshes; the force pass refills lastPass_ before the
  // monitor reads it.
  force_.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) force_[b].resize(bodies[b].mesh.nodeCount());
  lastPass_.assign(bodies.size(), ForcePassSummary{});
}

}  // namespace fracture::sim
