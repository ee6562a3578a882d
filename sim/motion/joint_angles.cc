#include "sim/motion/joint_angles.h"

#include <algorithm>
#include <cmath>

namespace gaitbench::sim {
namespace {

constexpr std::array<std::string_view, kAngleCount> kNames = {
    "pelvis_tilt",          "pelvis_obliquity",     "pelvis_rotation",      "trunk_flexion",
    "trunk_lateral",        "trunk_rotation",       "hip_flexion_l",        "hip_flexion_r",
    "hip_adduction_l",      "hip_adduction_r",      "hip_rotation_l",       "hip_rotation_r",
    "knee_flexion_l",       "knee_flexion_r",       "ankle_dorsiflexion_l", "ankle_dorsiflexion_r",
    "foot_progression_l",   "foot_progression_r",   "foot_elevation_l",     "foot_elevation_r",
    "foot_bearing_l",       "foot_bearing_r",       "shoulder_flexion_l",   "shoulder_flexion_r",
    "shoulder_abduction_l", "shoulder_abduction_r", "elbow_flexion_l",      "elbow_flexion_r"};

// R = Rz(a) Rx(b) Ry(c): returns (a, b, c).
Eigen::Vector3d zxy(const Eigen::Matrix3d& R) {
  const double b = std::asin(std::clamp(R(2, 1), -1.0, 1.0));
  const double a = std::atan2(-R(0, 1), R(1, 1));
  const double c = std::atan2(-R(2, 0), R(2, 2));
  return {a, b, c};
}

// R = Ry(a) Rx(b) Rz(c): returns (a, b, c).
Eigen::Vector3d yxz(const Eigen::Matrix3d& R) {
  const double b = std::asin(std::clamp(-R(1, 2), -1.0, 1.0));
  const double a = std::atan2(R(0, 2), R(2, 2));
  const double c = std::atan2(R(1, 0), R(1, 1));
  return {a, b, c};
}

}  // namespace

std::string_view angle_name(int i) { return kNames[static_cast<size_t>(i)]; }

int angle_index(std::string_view name) {
  for (int i = 0; i < kAngleCount; ++i) {
    if (kNames[static_cast<size_t>(i)] == name) return i;
  }
  return -1;
}

void compute_joint_angles(const BodyPose& pose, const Pose& X_WR, JointAngles& out) {
  using S = Segment;
  const Eigen::Matrix3d R_RW = X_WR.linear().transpose();
  auto R = [&pose](S s) -> Eigen::Matrix3d { return pose.segment(s).linear(); };
  const Eigen::Vector3d pelvis = zxy(R_RW * R(S::kPelvis));
  out[0] = pelvis.z();
  out[1] = pelvis.y();
  out[2] = pelvis.x();
  const Eigen::Vector3d trunk = zxy(R_RW * R(S::kTorso));
  out[3] = trunk.z();
  out[4] = -trunk.y();
  out[5] = trunk.x();
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const double sgn = left ? 1.0 : -1.0;
    const S thigh = left ? S::kThighL : S::kThighR;
    const S shank = left ? S::kShankL : S::kShankR;
    const S foot = left ? S::kFootL : S::kFootR;
    const S upper = left ? S::kUpperArmL : S::kUpperArmR;
    const S fore = left ? S::kForearmL : S::kForearmR;
    const auto i = static_cast<size_t>(side);
    const Eigen::Vector3d hip = yxz(R(S::kPelvis).transpose() * R(thigh));
    out[6 + i] = -hip.x();
    out[8 + i] = -sgn * hip.y();
    out[10 + i] = -sgn * hip.z();
    out[12 + i] = yxz(R(thigh).transpose() * R(shank)).x();
    out[14 + i] = -yxz(R(shank).transpose() * R(foot)).x();
    // The foot's long axis: heel to toe, parallel to the sole. The heel and toe landmarks sit at
    // different heights over the sole (a heel-ball and a toe-ball radius), so their own line
    // points about 4 deg down on a flat foot; the sole is the foot frame's x-y plane
    // (skeleton.h), so the axis is their difference with its foot-frame z taken out.
    const Eigen::Matrix3d R_WF = R(foot);
    Eigen::Vector3d heel_to_toe_F =
        R_WF.transpose() * (pose.joint(left ? Joint::kToeL : Joint::kToeR) -
                            pose.joint(left ? Joint::kHeelL : Joint::kHeelR));
    heel_to_toe_F.z() = 0.0;
    const Eigen::Vector3d axis = R_RW * (R_WF * heel_to_toe_F);
    const double bearing = std::atan2(axis.y(), axis.x());
    out[16 + i] = sgn * bearing;
    out[18 + i] = std::atan2(axis.z(), std::hypot(axis.x(), axis.y()));
    out[20 + i] = bearing;
    const Eigen::Vector3d shoulder = yxz(R(S::kTorso).transpose() * R(upper));
    out[22 + i] = -shoulder.x();
    out[24 + i] = sgn * shoulder.y();
    const Eigen::Vector3d upper_axis = R(upper).col(2);
    const Eigen::Vector3d fore_axis = R(fore).col(2);
    out[26 + i] = std::acos(std::clamp(upper_axis.dot(fore_axis), -1.0, 1.0));
  }
}

}  // namespace gaitbench::sim
