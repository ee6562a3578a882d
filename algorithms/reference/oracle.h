#pragma once
// The reference tracker `oracle`: hands back the ground truth the harness gives reference trackers
// (FrameSet::truth), every joint, angle and gait event, so every error the scorer reports must be
// zero. It exists to test the scorer and the harness, not to track anything.

#include "algorithms/tracker_registry.h"

namespace gaitbench::algorithms {

class OracleTracker final : public Tracker {
 public:
  std::string name() const override { return "oracle"; }
  std::vector<SensorRequirement> required_sensors() const override { return {{"camera", 1}}; }
  void reset() override {}
  // Throws std::logic_error when given no truth (not run as a reference tracker).
  Estimate process(const FrameSet& frames) override;
};

TrackerInfo oracle_info();

}  // namespace gaitbench::algorithms
