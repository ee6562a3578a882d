#pragma once
// III-B.2 and III-C of seed 000: the leg as a cylinder of 5 parameters p = [c_x c_y th1 th2 a]
// (eq. 11): C = [c_x c_y c_z] on the axis with c_z held fixed, R = R2(th2) R1(th1) (th3 = 0, eq.
// 9), the axis w the third row of R, and the radial distance of eq. 8. Fitted by
// Levenberg-Marquardt on the residuals (1 + e^-a)^-1 (rho - a) of eq. 12-13 (the factor favours a
// smaller radius on the ~30 deg arc a leg shows), initialised from the barycentre and the
// covariance's main axis with a = initial radius. The joint fit of both legs shares a (eq. 22) and
// solves the normal equations through their block structure (two zero blocks: a Schur complement on
// a).

#include <Eigen/Core>
#include <span>

namespace gaitbench::algorithms::legs_feet_kinect {

struct Cylinder {
  double cx = 0, cy = 0, cz = 0;  // m; a point of the axis (cz held fixed during a fit)
  double th1 = 0, th2 = 0;        // rad; R = R2(th2) R1(th1)
  double a = 0.05;                // m; radius
  Eigen::Matrix3d rotation() const;
  Eigen::Vector3d axis() const;  // w, unit, upward when |th1|, |th2| < 90 deg
  Eigen::Vector3d centre() const { return {cx, cy, cz}; }
  // |rho - a| of eq. 8.
  double distance(const Eigen::Vector3d& p) const;
  // Moves C along the axis to height z (the same cylinder).
  void slide_to_height(double z);
};

struct CylinderFitSummary {
  int iterations = 0;
  double cost = 0;       // sum of squared penalised residuals (eq. 13)
  double mean_dist = 0;  // mean |rho - a|, the mu of eq. 4
  bool converged = false;
};

// Initial cylinder of III-B.2.c: barycentre, main axis of the covariance, a = radius, cz = mean z.
Cylinder initial_cylinder(std::span<const Eigen::Vector3f> points, double radius);

// Refines `cyl` (used as the start) on `points`; cz stays fixed.
CylinderFitSummary fit_cylinder(std::span<const Eigen::Vector3f> points, Cylinder& cyl,
                                int max_iterations);

// III-C: left and right together with one radius (9 parameters, eq. 22). Both cylinders come out
// with the same a.
CylinderFitSummary fit_cylinder_pair(std::span<const Eigen::Vector3f> left,
                                     std::span<const Eigen::Vector3f> right, Cylinder& cyl_left,
                                     Cylinder& cyl_right, int max_iterations);

}  // namespace gaitbench::algorithms::legs_feet_kinect
