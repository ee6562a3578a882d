#pragma once
// The skate measure the walking tests share: how far a planted foot's contact point moves along
// the floor between two poses of the foot.

#include <Eigen/Core>
#include <cmath>

#include "sim/core/pose.h"
#include "sim/motion/foot_contact.h"

namespace gaitbench::sim {

// The contact point is a material point of the foot: the bottom of its lower ball (heel or toe)
// at pose X_a. Returns its horizontal displacement from X_a to X_b, m.
inline double contact_slip_m(const FootContactGeometry& g, const Pose& X_a, const Pose& X_b) {
  const bool heel =
      (X_a * g.p_FHeelBall).z() - g.heel_radius <= (X_a * g.p_FToeBall).z() - g.toe_radius;
  const Eigen::Vector3d centre = heel ? g.p_FHeelBall : g.p_FToeBall;
  const double r = heel ? g.heel_radius : g.toe_radius;
  const Eigen::Vector3d p_F = centre + X_a.linear().transpose() * Eigen::Vector3d(0, 0, -r);
  const Eigen::Vector3d slip = X_b * p_F - X_a * p_F;
  return std::hypot(slip.x(), slip.y());
}

}  // namespace gaitbench::sim
