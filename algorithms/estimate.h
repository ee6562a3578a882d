#pragma once
// What a tracker returns for one FrameSet: any of the CONTRACTS.md joints in the rollator frame
// (metres), with an optional confidence, any angle by name (radians inside the code, degrees
// in files), and the gait events it found. Absent = not estimated in this frame.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/core/stamp.h"

namespace gaitbench::algorithms {

inline constexpr int kEstimateJointCount = 23;  // the joints of CONTRACTS.md, in its order

struct JointEstimate {
  Eigen::Vector3d p_RJ = Eigen::Vector3d::Zero();
  double confidence = 1.0;  // 0..1
};

// A gait event the tracker detected (any time up to the FrameSet's stamp), as in events.csv.
struct EstimatedGaitEvent {
  enum class Kind { kHeelStrike, kToeOff };
  int side = 0;  // 0 = left, 1 = right
  Kind kind = Kind::kHeelStrike;
  sim::Stamp t;
};

struct Estimate {
  sim::Stamp stamp;
  std::array<std::optional<JointEstimate>, kEstimateJointCount> joints;
  std::vector<std::pair<std::string, double>> angles_rad;  // by CONTRACTS.md angle name
  std::vector<EstimatedGaitEvent> events;                  // found since the previous FrameSet
};

}  // namespace gaitbench::algorithms
