#include "sim/render/gl_projection.h"

namespace gaitbench::sim {

Eigen::Matrix4d pinhole_gl_projection(const PinholeCamera& camera, double near_m, double far_m) {
  const double w = camera.width;
  const double h = camera.height;
  const double n = near_m;
  const double f = far_m;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2.0 * camera.fx / w;
  P(0, 2) = 2.0 * (camera.cx + 0.5) / w - 1.0;
  P(1, 1) = 2.0 * camera.fy / h;
  P(1, 2) = 2.0 * (camera.cy + 0.5) / h - 1.0;
  P(2, 2) = (f + n) / (f - n);
  P(2, 3) = -2.0 * f * n / (f - n);
  P(3, 2) = 1.0;
  return P;
}

Eigen::Matrix4d pinhole_gl_projection_reverse_z(const PinholeCamera& camera, double near_m,
                                                double far_m) {
  Eigen::Matrix4d P = pinhole_gl_projection(camera, near_m, far_m);
  P(2, 2) = -near_m / (far_m - near_m);
  P(2, 3) = far_m * near_m / (far_m - near_m);
  return P;
}

}  // namespace gaitbench::sim
