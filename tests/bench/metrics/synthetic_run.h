#pragma once
// A synthetic sequence with known ground truth for the closed-form scoring tests: 30 Hz frames,
// every joint visible, feet swinging as a sine (stride period 1.2 s) so heel strikes and toe-offs
// fall at known times, and knee_flexion a sine.

#include <algorithm>
#include <cmath>

#include "bench/metrics/sequence.h"
#include "sim/core/units.h"

namespace gaitbench::bench::testing {

inline constexpr double kRate = 30.0;
inline constexpr double kStride = 1.2;  // s

inline double phase(double t, int side) {
  return 2.0 * sim::kPi * t / kStride + (side ? sim::kPi : 0.0);
}

// Heel x relative to the pelvis peaks at heel strike (t = kStride/4 + k kStride for the left),
// the toe x troughs at toe-off (t = 3 kStride/4 + k kStride).
inline SequenceTruth synthetic_truth(int frames = 600) {
  SequenceTruth truth;
  truth.scene = "synthetic";
  truth.seed = 7;
  truth.sensor_id = "k";
  truth.sensor_type = "kinect_v1";
  truth.rate_hz = kRate;
  for (int i = 0; i < frames; ++i) {
    TruthFrame f;
    f.frame = i;
    f.stamp = sim::Stamp::of_frame(i, kRate);
    const double t = f.stamp.seconds();
    for (int j = 0; j < sim::kJointCount; ++j) {
      // A fixed, non-degenerate skeleton-like spread.
      f.p_RJ[static_cast<size_t>(j)] =
          Eigen::Vector3d(-0.3 + 0.01 * j, 0.02 * ((j * 7) % 11) - 0.1, 1.6 - 0.07 * j);
      f.visible[static_cast<size_t>(j)] = true;
    }
    for (int side = 0; side < 2; ++side) {
      const double s = std::sin(phase(t, side));
      const double y = side == 0 ? 0.1 : -0.1;
      using J = sim::Joint;
      const J ankle = side == 0 ? J::kAnkleL : J::kAnkleR;
      const J heel = side == 0 ? J::kHeelL : J::kHeelR;
      const J toe = side == 0 ? J::kToeL : J::kToeR;
      f.p_RJ[static_cast<size_t>(sim::index(ankle))] = Eigen::Vector3d(-0.25 + 0.3 * s, y, 0.08);
      f.p_RJ[static_cast<size_t>(sim::index(heel))] = Eigen::Vector3d(-0.30 + 0.3 * s, y, 0.03);
      // The toe swings with the heel: its troughs (toe-off) sit at 3T/4.
      f.p_RJ[static_cast<size_t>(sim::index(toe))] = Eigen::Vector3d(-0.1 + 0.3 * s, y, 0.02);
    }
    f.p_RJ[static_cast<size_t>(sim::index(sim::Joint::kPelvis))] = Eigen::Vector3d(-0.3, 0.0, 0.95);
    for (auto& a : f.angles_rad) a = 0.1;
    const int knee_l = sim::angle_index("knee_flexion_l");
    f.angles_rad[static_cast<size_t>(knee_l)] =
        sim::deg_to_rad(30.0 + 30.0 * std::sin(phase(t, 0)));
    truth.frames.push_back(f);
  }
  const double end = (frames - 1) / kRate;
  for (int side = 0; side < 2; ++side) {
    const double shift = side ? kStride / 2 : 0.0;
    for (double t = kStride / 4 + shift; t < end; t += kStride) {
      truth.events.push_back({t, side, sim::GaitEventKind::kHeelStrike});
    }
    for (double t = std::fmod(3 * kStride / 4 + shift, kStride); t < end; t += kStride) {
      truth.events.push_back({t, side, sim::GaitEventKind::kToeOff});
    }
  }
  std::sort(truth.events.begin(), truth.events.end(),
            [](const sim::GaitEvent& a, const sim::GaitEvent& b) { return a.t_s < b.t_s; });
  return truth;
}

// Estimates equal to the truth, every joint and angle.
inline EstimateTable exact_estimates(const SequenceTruth& truth) {
  EstimateTable table;
  for (const TruthFrame& f : truth.frames) {
    EstimateRow row;
    row.stamp = f.stamp;
    for (size_t j = 0; j < f.p_RJ.size(); ++j) row.p_RJ[j] = f.p_RJ[j];
    for (size_t a = 0; a < f.angles_rad.size(); ++a)
      row.angles_deg[a] = sim::rad_to_deg(f.angles_rad[a]);
    table.rows.push_back(row);
  }
  return table;
}

inline TrackerRun synthetic_run(int frames = 600) {
  TrackerRun run;
  run.tracker = "test";
  run.truth = synthetic_truth(frames);
  run.estimates = exact_estimates(run.truth);
  return run;
}

}  // namespace gaitbench::bench::testing
