#pragma once
// Rotation matrices to the Z-X-Y Euler angles that BVH channels ("Zrotation Xrotation
// Yrotation") and OpenSim's CustomJoints (rotation1 about Z, then X, then Y) use, and the axis
// changes between gaitbench's frames (x forward, y left, z up) and theirs.

#include <Eigen/Core>

namespace gaitbench::datasets {

// (a, b, c) with R = Rz(a) Rx(b) Ry(c), radians, b in [-pi/2, pi/2], a and c in (-pi, pi].
Eigen::Vector3d euler_zxy(const Eigen::Matrix3d& R);

// `angle` moved by whole turns to lie within half a turn of `previous`, so a sequence of frames
// does not jump by 360 degrees where an angle crosses +-180.
double unwrap_angle(double angle, double previous);

// BVH's convention: Y up, Z forward, X to the left (right-handed): (x, y, z) -> (y, z, x).
Eigen::Matrix3d bvh_axes();
// OpenSim's: X forward, Y up, Z to the right: (x, y, z) -> (x, z, -y).
Eigen::Matrix3d opensim_axes();

}  // namespace gaitbench::datasets
