#include "algorithms/legs_feet_kinect/standing_calibration.h"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "sim/core/units.h"

namespace gaitbench::algorithms::legs_feet_kinect {
namespace {

LegsFeetKinectParams raw(LegsFeetKinectParams p) {
  p.elevation_offset_deg = 0.0;
  p.ankle_angle_offset_deg = 0.0;
  p.forefoot_elevation_offset_deg = 0.0;
  p.rollator_mask_frames = 0;
  return p;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

StandingCalibrator::StandingCalibrator(const LegsFeetKinectParams& params)
    : standing_elevation_deg_(params.standing_elevation_deg),
      standing_ankle_angle_deg_(params.standing_ankle_angle_deg),
      forefoot_length_m_(params.forefoot_length_m),
      tracker_(raw(params)) {}

void StandingCalibrator::add(const FrameSet& frames) {
  const Estimate e = tracker_.process(frames);
  for (const auto& [name, rad] : e.angles_rad) {
    const std::string_view n = name;
    if (n.starts_with("foot_elevation_")) elevation_deg_.push_back(sim::rad_to_deg(rad));
    if (n.starts_with("ankle_dorsiflexion_")) ankle_deg_.push_back(sim::rad_to_deg(rad));
  }
  for (int s = 0; s < 2; ++s) {
    const SideDiagnostics& d = tracker_.diagnostics().side[static_cast<size_t>(s)];
    if (!d.foot || !d.measured) continue;
    const auto front =
        front_plane(d.plane, d.measured->foot_dir, tracker_.foot_points(s), forefoot_length_m_);
    if (!front) continue;
    if (const auto p = plane_pitch_along(*front, d.measured->foot_dir)) {
      forefoot_deg_.push_back(sim::rad_to_deg(*p));
    }
  }
}

std::optional<StandingCalibration> StandingCalibrator::result(int min_samples) const {
  const auto need = static_cast<size_t>(std::max(1, min_samples));
  if (elevation_deg_.size() < need || ankle_deg_.size() < need || forefoot_deg_.size() < need) {
    return std::nullopt;
  }
  StandingCalibration c;
  c.elevation_offset_deg = standing_elevation_deg_ - median(elevation_deg_);
  c.ankle_angle_offset_deg = standing_ankle_angle_deg_ - median(ankle_deg_);
  c.forefoot_elevation_offset_deg = standing_elevation_deg_ - median(forefoot_deg_);
  c.samples = static_cast<int>(elevation_deg_.size());
  return c;
}

LegsFeetKinectParams StandingCalibrator::apply(LegsFeetKinectParams params,
                                               const StandingCalibration& c) {
  params.elevation_offset_deg = c.elevation_offset_deg;
  params.ankle_angle_offset_deg = c.ankle_angle_offset_deg;
  params.forefoot_elevation_offset_deg = c.forefoot_elevation_offset_deg;
  return params;
}

}  // namespace gaitbench::algorithms::legs_feet_kinect
