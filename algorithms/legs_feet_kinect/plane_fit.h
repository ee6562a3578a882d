#pragma once
// III-B.3 of seed 000: the foot as a plane p = [a b c d], ||p|| = 1 (eq. 14-15), the Euclidean
// point-to-plane distance of eq. 16, and the fit of eq. 19-21: the eigenvector of A^T A (A the
// rows [x y z 1]) with the smallest eigenvalue. A^T A is a sum over points, so region growing adds
// new points to it without revisiting the old ones.

#include <Eigen/Core>
#include <span>

namespace gaitbench::algorithms::legs_feet_kinect {

struct Plane {
  Eigen::Vector4d p = Eigen::Vector4d(0, 0, 1, 0);  // [a b c d], unit norm, normal upward (c >= 0)
  Eigen::Vector3d normal() const { return p.head<3>().normalized(); }
  double distance(const Eigen::Vector3d& x) const {
    return std::abs(p.head<3>().dot(x) + p(3)) / p.head<3>().norm();
  }
  Eigen::Vector3d project(const Eigen::Vector3d& x) const;
};

class PlaneAccumulator {
 public:
  void clear() {
    ata_.setZero();
    n_ = 0;
  }
  void add(const Eigen::Vector3f& x);
  void add(std::span<const Eigen::Vector3f> points) {
    for (const auto& x : points) add(x);
  }
  int count() const { return n_; }
  const Eigen::Matrix4d& ata() const { return ata_; }
  // vp(A^T A, 1) of eq. 21; the normal turned upward.
  Plane fit() const;

 private:
  Eigen::Matrix4d ata_ = Eigen::Matrix4d::Zero();
  int n_ = 0;
};

Plane fit_plane(std::span<const Eigen::Vector3f> points);
// Mean distance of the points to the plane (the mu of eq. 4).
double mean_distance(std::span<const Eigen::Vector3f> points, const Plane& plane);

}  // namespace gaitbench::algorithms::legs_feet_kinect
