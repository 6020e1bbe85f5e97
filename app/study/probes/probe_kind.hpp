#pragma once
// One kind of measurement (a scene's `measure:` type, app/scene/probe.hpp): the initial
// state it starts from, its run length and exact answers, what it records around each
// step and the quantities it reports. app/study/probe_run.cpp steps the world and calls
// these; each kind is one class in this folder, chosen once from the spec.
#include <memory>

#include "app/study/probe_run.hpp"
#include "app/study/probes/probed_run.hpp"

namespace fracture::app {

class ProbeKind {
 public:
  virtual ~ProbeKind() = default;
  // Displaces the probed body into the state the kind measures from, before the world
  // is initialized (forces, stability monitor).
  virtual void setInitialConditions(ProbedRun&) {}
  // Checks that the scene fits the kind (Error(Input) if not), sets the run's length
  // (r.endTime, r.endSteps) and the exact answers.
  virtual void plan(ProbedRun&) {}
  virtual void beforeStep(const ProbedRun&) {}
  // Records what the kind measures at the new state; may end the run (r.endTime).
  virtual void afterStep(ProbedRun&) {}
  virtual void addQuantities(const ProbedRun&, ProbeResult&) const = 0;
};

std::unique_ptr<ProbeKind> makeProbeKind(const ProbeSpec& probe);

}  // namespace fracture::app
