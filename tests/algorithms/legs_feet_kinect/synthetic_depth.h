#pragma once
// A tiny analytic depth renderer for the stage tests: the floor z = 0 and vertical cylinders in the
// rollator frame, seen by the shipped scene's Kinect (0.5 m ahead, 0.8 m up, facing back, 50 deg
// down). Exact depths in millimetres, no noise.

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "sim/core/camera.h"
#include "sim/core/image.h"
#include "sim/core/pose.h"

namespace gaitbench::algorithms::legs_feet_kinect::testing {

struct VerticalCylinder {
  double x, y, r, z_top;
};

inline sim::Pose scene_X_RC() {
  return sim::make_pose_xyz_rpy(Eigen::Vector3d(0.5, 0.0, 0.8),
                                Eigen::Vector3d(0.0, 50.0 * M_PI / 180.0, M_PI)) *
         sim::body_to_optical();
}

inline void render(const std::vector<VerticalCylinder>& cylinders, const sim::PinholeCamera& cam,
                   const sim::Pose& X_RC, sim::DepthImageMm& out) {
  out.resize(cam.width, cam.height);
  const Eigen::Vector3d o = X_RC.translation();
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector3d ray_C = cam.ray(u, v);  // optical z = 1
      const Eigen::Vector3d d = X_RC.linear() * ray_C;
      double best = 1e9;
      if (d.z() < 0) best = -o.z() / d.z();
      for (const VerticalCylinder& c : cylinders) {
        const double ox = o.x() - c.x, oy = o.y() - c.y;
        const double A = d.x() * d.x() + d.y() * d.y(), B = 2 * (ox * d.x() + oy * d.y()),
                     C = ox * ox + oy * oy - c.r * c.r;
        const double disc = B * B - 4 * A * C;
        if (disc < 0 || A < 1e-12) continue;
        const double t = (-B - std::sqrt(disc)) / (2 * A);
        const double z = o.z() + t * d.z();
        if (t > 0 && z >= 0 && z <= c.z_top && t < best) best = t;
      }
      // t is optical depth because the ray has optical z = 1.
      out.at(u, v) = best < 4.0 ? static_cast<uint16_t>(std::lround(best * 1000.0)) : 0;
    }
  }
}

}  // namespace gaitbench::algorithms::legs_feet_kinect::testing
