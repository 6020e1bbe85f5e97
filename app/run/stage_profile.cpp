#include "app/run/stage_profile.hpp"

#include <cstdio>
#include <string>
#include <vector>


namespace fracture::app {

namespace {

struct Row {
  const char* key;
  const char* label;
};
// Pipeline order; names the issue asks the profile for (forces, fracture test,
// remeshing, broad phase, narrow phase, integration, surface extraction, rendering, PNG).
constexpr Row kRows[] = {
    {"forces", "forces (elastic + viscous + gravity)"},
    {"jerk", "jerk (Taylor scheme)"},
    {"contact:ground", "ground contact"},
    {"contact:tet_contact", "body-body contact"},
    {"contact:tet_contact/broad", "broad phase"},
    {"contact:tet_contact/narrow", "narrow phase"},
    {"integrate", "integration"},
    {"viscous_solve", "viscous solve (imex)"},
    {"monitor", "stability monitor"},
    {"fracture", "fracture"},
    {"fracture/test", "fracture test"},
    {"fracture/remesh", "remeshing"},
    {"step_bound", "step bound (remeshes, in-reach steps)"},
    {"surface", "surface extraction"},
    {"ply", "PLY writing"},
    {"render", "rendering"},
    {"png", "PNG writing"},
    {"checkpoint", "checkpoint writing"},
};

}  // namespace

StagePartRecorder::StagePartRecorder(const collide::TetContact* tetContact) : tetContact_(tetContact) {
  if (const auto* c = tetContact_) {
    broad_ = c->statistics().broadSeconds;
    narrow_ = c->statistics().narrowSeconds;
  }
}

void StagePartRecorder::addFracture(sim::World& world, const sim::FractureStatistics& frame) {
  world.times.add("fracture/remesh", frame.remeshSeconds);
  const auto& s = world.times.seconds();
  const auto total = s.find("fracture");
  world.times.set("fracture/test", (total == s.end() ? 0.0 : total->second) - s.at("fracture/remesh"));
}

void StagePartRecorder::addContact(sim::World& world) {
  const auto* c = tetContact_;
  if (!c) return;
  world.times.add("contact:tet_contact/broad", c->statistics().broadSeconds - broad_);
  world.times.add("contact:tet_contact/narrow", c->statistics().narrowSeconds - narrow_);
  broad_ = c->statistics().broadSeconds;
  narrow_ = c->statistics().narrowSeconds;
}

sim::StageTimes stageTimesSince(const sim::StageTimes& now, const sim::StageTimes& before) {
  sim::StageTimes since;
  for (const auto& [name, sec] : now.seconds()) {
    const auto it = before.seconds().find(name);
    since.set(name, sec - (it == before.seconds().end() ? 0.0 : it->second));
  }
  return since;
}

void printProfile(const sim::StageTimes& times, double wall, long long steps, std::size_t elements,
                  const sim::FractureStatistics* fracture, const collide::TetContactStatistics* contact) {
  const auto& s = times.seconds();
  std::fprintf(stderr, "\n%-38s %10s %8s %12s\n", "stage", "seconds", "share", "us/step");
  auto line = [&](const std::string& label, double sec) {
    std::fprintf(stderr, "%-38s %10.3f %7.1f%% %12.2f\n", label.c_str(), sec, 100 * sec / wall,
                 steps ? 1e6 * sec / double(steps) : 0.0);
  };
  std::vector<std::string> shown;
  double sum = 0;
  for (const Row& r : kRows) {
    const auto it = s.find(r.key);
    if (it == s.end()) continue;
    const bool part = std::string(r.key).find('/') != std::string::npos;
    line(std::string(part ? "  " : "") + r.label, it->second);
    if (!part) sum += it->second;
    shown.push_back(r.key);
  }
  for (const auto& [name, sec] : s) {  // stages this table does not know by name
    bool known = false;
    for (const auto& k : shown) known = known || k == name;
    if (known) continue;
    const bool part = name.find('/') != std::string::npos;
    line((part ? "  " : "") + name, sec);
    if (!part) sum += sec;
  }
  std::fprintf(stderr, "%-38s %10.3f %7.1f%%\n", "other (setup, meshing, logs)", wall - sum, 100 * (wall - sum) / wall);
  // The fracture screen evaluates the next step's force pass with its own bound
  // (sim/internal_force.hpp, ForcesAhead), so the force kernel's time is split between
  // the two stages: the rate is taken over both together.
  const auto forces = s.find("forces");
  const auto test = s.find("fracture/test");
  const double forcePass =
      (forces != s.end() ? forces->second : 0.0) + (test != s.end() ? test->second : 0.0);
  std::fprintf(stderr, "%-38s %10.3f   (%lld steps, %.3g element-steps/s through forces and the fracture test)\n",
               "total", wall, steps, forcePass > 0 ? double(elements) * double(steps) / forcePass : 0.0);
  if (fracture && fracture->elementsScreened > 0)
    std::fprintf(stderr,
                 "fracture test: %.1f%% of element-steps decomposed (the rest cleared by the bound), %lld nodes "
                 "failed, %lld split, %lld declined, %lld pinched nodes separated; largest v+/tau seen %.3g\n",
                 100.0 * double(fracture->elementsChecked) / double(fracture->elementsScreened), fracture->nodesFailed,
                 fracture->nodesSplit, fracture->splitsRejected, fracture->pinchesSeparated,
                 fracture->peakSeparationRatio);
  if (contact && contact->steps > 0)
    std::fprintf(stderr,
                 "body-body contact: %.0f candidate pairs tested per step, %.1f%% of them overlapping, %.1f%% "
                 "skipped by a gap certificate; %lld list rebuilds, %lld local patches after remeshes (%zu "
                 "candidates at the end); %lld tree searches, %lld lists known empty without one\n",
                 double(contact->pairTests) / double(contact->steps),
                 contact->pairTests > 0 ? 100.0 * double(contact->contacts) / double(contact->pairTests) : 0.0,
                 contact->pairTests > 0 ? 100.0 * double(contact->certifiedApart) / double(contact->pairTests) : 0.0,
                 contact->rebuilds, contact->patches, contact->candidatePairs, contact->searches,
                 contact->knownEmpty);
}

}  // namespace fracture::app
