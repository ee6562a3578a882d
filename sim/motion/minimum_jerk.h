#pragma once
// The minimum-jerk profile of a point-to-point movement (Flash and Hogan 1985): the path that
// minimises the integrated squared jerk between rest and rest is a straight line travelled as
// s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 of the way, tau = t / T, with zero velocity and
// acceleration at both ends and a bell-shaped speed peaking at mid-movement at 1.875 times the
// mean.

#include <algorithm>

namespace gaitbench::sim {

// Share of the way travelled at tau in [0, 1] (clamped outside).
constexpr double minimum_jerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
}

// d s / d tau.
constexpr double minimum_jerk_rate(double tau) {
  if (tau <= 0.0 || tau >= 1.0) return 0.0;
  const double u = tau * (1.0 - tau);
  return 30.0 * u * u;
}

// A bump over [0, 1] for the hand's lift off the table in the same family: 64 tau^3 (1 - tau)^3,
// 1 at mid-movement, with zero velocity and acceleration at both ends.
constexpr double minimum_jerk_bump(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  const double u = tau * (1.0 - tau);
  return 64.0 * u * u * u;
}

}  // namespace gaitbench::sim
