#include "datasets/export/rotation_angles.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gaitbench::datasets {

Eigen::Vector3d euler_zxy(const Eigen::Matrix3d& R) {
  // Rz(a) Rx(b) Ry(c) has row 2 = (-cos b sin c, sin b, cos b cos c) and column 1 =
  // (-sin a cos b, cos a cos b, sin b).
  const double b = std::asin(std::clamp(R(2, 1), -1.0, 1.0));
  if (std::abs(R(2, 1)) > 1.0 - 1e-12) {
    // Gimbal lock: only a + c (or a - c) is defined; put it all in a.
    return {std::atan2(R(1, 0), R(0, 0)), b, 0.0};
  }
  return {std::atan2(-R(0, 1), R(1, 1)), b, std::atan2(-R(2, 0), R(2, 2))};
}

double unwrap_angle(double angle, double previous) {
  const double turn = 2.0 * std::numbers::pi;
  return angle + turn * std::round((previous - angle) / turn);
}

Eigen::Matrix3d bvh_axes() {
  Eigen::Matrix3d P;
  P << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  return P;
}

Eigen::Matrix3d opensim_axes() {
  Eigen::Matrix3d P;
  P << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  return P;
}

}  // namespace gaitbench::datasets
