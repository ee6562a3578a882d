#pragma once
// The currency of scoring, shared by `gaitbench score` (ground truth from a dataset), `gaitbench
// run` (ground truth live from the Simulator) and the report: one sequence's ground truth at the
// frames of the scored sensor, and a tracker's estimates. Pure data: metrics/ computes on it,
// harness/ and cli/ fill it.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/body/skeleton.h"
#include "sim/core/stamp.h"
#include "sim/motion/gait_events.h"
#include "sim/motion/joint_angles.h"

namespace gaitbench::bench {

// Ground truth at one frame of the scored sensor (its stamp: the frame's t_s).
struct TruthFrame {
  int64_t frame = 0;
  sim::Stamp stamp;
  std::array<Eigen::Vector3d, sim::kJointCount> p_RJ;  // joints in the rollator frame, m
  std::array<bool, sim::kJointCount> visible{};        // the joint's surface is seen (_vis)
  sim::JointAngles angles_rad{};                       // sim/motion/joint_angles.h order
};

struct SequenceTruth {
  std::string scene;
  uint64_t seed = 0;
  std::string sensor_id;                   // the scored sensor
  std::string sensor_type;                 // kinect_v1, tof_sr4000, rgb_camera, ...
  double rate_hz = 0.0;                    // its nominal rate
  std::vector<TruthFrame> frames;          // in time order
  std::vector<sim::GaitEvent> events;      // gt/events.csv
  std::vector<sim::StrideRecord> strides;  // gt/strides.csv
};

// One row of estimates.csv (CONTRACTS.md): what a tracker said at a frame time. Angles in
// degrees as in the file; absent = not estimated.
struct EstimateRow {
  sim::Stamp stamp;
  std::array<std::optional<Eigen::Vector3d>, sim::kJointCount> p_RJ;
  std::array<std::optional<double>, sim::kAngleCount> angles_deg;
};

struct EstimateTable {
  std::vector<EstimateRow> rows;                      // any order on input; scoring sorts by stamp
  std::optional<std::vector<sim::GaitEvent>> events;  // events.csv, when the tracker gives one
};

}  // namespace gaitbench::bench
