#pragma once
// A scene without `measure:` (a fracture run): what it is judged by, without an exact
// answer; studies compare it with the finest run. The centre of mass's displacement,
// the pieces and the crack area at the end.
#include "app/study/probes/probe_kind.hpp"

namespace fracture::app {

class CentreOfMassProbe : public ProbeKind {
 public:
  void addQuantities(const ProbedRun& r, ProbeResult& result) const override;
};

}  // namespace fracture::app
