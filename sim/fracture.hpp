#pragma once
// The fracture stage run after every step (docs/method.md section 5, paper sec. 4):
// separation tensors of every node of every breakable body, the failure test
// v+ > tau_n, and a local remesh (remesh.hpp) at each failing node. tau_n is the node's
// threshold (fracture_threshold.hpp): the paper's toughness at every node, or one that
// follows from a strength or fracture energy and the node's share of area.
//
// Order and scope, per body and step:
//  - bodies whose material cannot break (infinite toughness) are skipped outright:
//    no stress decomposition runs for them;
//  - every node's zeta (eq. 32) is computed at the post-step state, except where a cheap
//    bound proves its largest eigenvalue <= tau_n (screenedSeparationTensors); nodes whose
//    largest eigenvalue exceeds tau_n are processed largest first (by v+, N, as the
//    paper), node id breaking ties;
//  - a node whose elements were changed by an earlier split this step has its zeta and
//    its threshold recomputed from its current elements before it is tested;
//  - each node fractures at most once per pass, along the eigenvector of its largest
//    eigenvalue. With the paper's one pass (regrowthPasses 0), a node with a second
//    eigenvalue above tau, and the nodes a split creates, are tested again at the next
//    step (the paper's "repeat" is spread over steps). With regrowthPasses k > 0 the
//    nodes a pass's splits touched are tested again within the same step, up to k more
//    passes, so a crack can run more than one element per step (docs/crack_fronts.md);
//  - with initiationFactor f > 1, once the body has a crack a node off every crack
//    front (crack_front.hpp) fails only when v+ > f tau_n; on a front, at tau_n.
#include <span>
#include <string_view>
#include <vector>

#include "sim/body.hpp"
#include "sim/external_force.hpp"
#include "sim/fracture_threshold.hpp"
#include "sim/remesh.hpp"
#include "sim/separation_tensor.hpp"

namespace fracture::sim {

struct FractureSettings {
  RemeshSettings remesh;     // snapping thresholds (paper: 5 mm, 0.1 rad) and sliver guard
  int maxSplitsPerStep = 0;  // per body; 0: no limit (a safety valve for runaway scenes)
  // After the splits of a step, give every pinched node near them one copy per
  // face-connected group of its elements (pinched_nodes.hpp; not in the paper).
  bool separatePinched = true;
  // Crack fronts (docs/crack_fronts.md; not in the paper, which names them future work).
  // Once a body has a crack, a node that is on no crack front must exceed this factor
  // times tau_n to fail (a new crack); front nodes fail at tau_n. 1: the paper's rule.
  double initiationFactor = 1;
  // Extra passes of the failure test per step over the nodes the previous pass's splits
  // touched, at the same state. 0: the paper's one pass per step.
  int regrowthPasses = 0;
};

// One node split.
struct FractureEvent {
  std::size_t body = 0;
  double time = 0;          // s, end of the step that broke it
  int32_t node = -1;        // the failing node (keeps the + side)
  int32_t nodeMinus = -1;   // its new duplicate
  double separation = 0;    // largest eigenvalue v+ of zeta, N
  Vec3 normal;              // fracture plane normal (world), unit
  Vec3 position;            // node world position, m
  int bisections = 0;       // edges cut
  int elementsAdded = 0;
};

struct FractureStatistics {
  long long steps = 0;            // afterStep calls
  long long elementsScreened = 0; // elements whose cheap bound was evaluated
  long long elementsChecked = 0;  // element stress decompositions (the cost driver)
  long long nodesFailed = 0;      // tests with v+ > tau_n
  long long nodesSplit = 0;       // fractures performed
  long long splitsRejected = 0;   // failures the remesher declined (see NodeSplit::reason)
  long long elementsAdded = 0;
  long long nodesAdded = 0;
  long long pinchesSeparated = 0; // pinched nodes given copies (pinched_nodes.hpp)
  // Largest v+ / tau_n over the nodes whose zeta was computed (those the bound could not
  // clear); nodes screened out have v+ / tau_n <= 1 but are not counted here.
  double peakSeparationRatio = 0;
  // Wall time in splitNode (the remeshing part of the stage), s: a measurement for the
  // run's profile, not state.
  double remeshSeconds = 0;
};

// What happened between two takeFrame() calls.
struct FractureFrame {
  FractureStatistics statistics;
  std::vector<FractureEvent> events;
};

// Runs the check and the splits on one body; appends to `stats` and `events`.
// Returns true when the mesh changed. Scratch buffers are reused between calls.
struct FractureCandidate {
  int32_t node;
  double value;  // v+, N
};
struct FractureScratch {
  SeparationScratch separation;
  std::vector<Mat3> zeta;              // #N, N
  std::vector<PrincipalValue> principal;
  std::vector<double> peak;
  std::vector<int32_t> pinchCandidates;  // nodes of the elements this step's splits touched
  std::vector<uint8_t> computed;       // #N: 1 where zeta was computed (bound above tau)
  std::vector<uint8_t> dirty;
  std::vector<FractureCandidate> candidates;  // nodes with v+ > tau_n this pass
  std::vector<int32_t> touched;        // nodes this pass's splits touched (regrowth)
  bool hasCrack = false;               // the body has a fracture face (initiationFactor > 1)
  std::uint64_t crackVersion = ~0ull;  // mesh version hasCrack was found at
  NodeThresholds thresholds;           // tau_n, a cache kept current with the mesh
};
bool fractureBody(Body& body, std::size_t bodyIndex, double time, const FractureSettings& settings,
                  FractureScratch& scratch, FractureStatistics& stats, std::vector<FractureEvent>& events);

class FractureStage : public PostStepStage {
public:
  explicit FractureStage(FractureSettings settings = {}) : settings_(settings) {}
  std::string_view name() const override { return "fracture"; }
  bool afterStep(std::span<Body> bodies, double time) override;
  // The statistics (total and since the last takeFrame, with its events); the scratch
  // holds nothing that carries over between steps but caches derived from the mesh.
  void saveState(StateWriter& out, std::span<const Body> bodies) const override;
  void loadState(StateReader& in, std::span<const Body> bodies) override;

  const FractureSettings& settings() const { return settings_; }
  // Totals since construction.
  const FractureStatistics& total() const { return total_; }
  // Statistics and events since the previous call; resets them (call once per frame).
  FractureFrame takeFrame();
  // Separation tensors of the last check of body b, before that step's splits (empty if
  // it cannot break; zero where the screen cleared the node).
  const std::vector<Mat3>& separationTensors(std::size_t b) const;

private:
  FractureSettings settings_;
  FractureStatistics total_;
  FractureFrame frame_;
  std::vector<FractureScratch> scratch_;
};

}  // namespace fracture::sim
