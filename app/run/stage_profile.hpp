#pragma once
// The run's wall time per stage, for the --profile table and run.jsonl's stage_seconds.
// sim::World times its own stages (forces, contact:<name>, integrate, monitor, fracture,
// step_bound); the run adds surface, ply, render and png. Parts that a stage measures
// inside itself are recorded as "stage/part" once per frame: fracture/test and
// fracture/remesh, contact:tet_contact/broad and contact:tet_contact/narrow (broad and
// narrow phase). A part is included in its stage's time, never added to the total twice.
#include <cstddef>

#include "collide/tet_contact.hpp"
#include "sim/fracture.hpp"
#include "sim/world.hpp"

namespace fracture::app {

class StagePartRecorder {
public:
  // Takes the contact statistics as they are now (after a resume's restore), so only
  // time spent from here on is added. `tetContact`: the world's body-body contact, or
  // null when it has none (WorldParts::tetContact).
  explicit StagePartRecorder(const collide::TetContact* tetContact);
  // The fracture stage's frame statistics (FractureStage::takeFrame) of this frame.
  void addFracture(sim::World& world, const sim::FractureStatistics& frame);
  // Broad and narrow phase of body-body contact since the last call.
  void addContact(sim::World& world);

private:
  const collide::TetContact* tetContact_;
  double broad_ = 0, narrow_ = 0;
};

// The stage seconds spent after `before` was taken: a resumed run's own share, since
// the checkpoint restores the earlier runs' seconds into the world (run.jsonl keeps the
// whole run's).
sim::StageTimes stageTimesSince(const sim::StageTimes& now, const sim::StageTimes& before);

// The table, in pipeline order with parts indented under their stage; `elements` is
// the element count at the end, for the force pass's element-steps per second.
// `fracture`, if given, adds how much of the fracture test the screen skipped;
// `contact`, how many candidate pairs body-body contact tested and how many touched.
void printProfile(const sim::StageTimes& times, double wall, long long steps, std::size_t elements,
                  const sim::FractureStatistics* fracture = nullptr,
                  const collide::TetContactStatistics* contact = nullptr);

}  // namespace fracture::app
