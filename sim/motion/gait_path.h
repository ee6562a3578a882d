#pragma once
// The walking path a scene sets: straight lines and circular turns joined end to end, from the
// origin along +x, continued straight beyond both ends. Walking is planned along the path's arc
// length s with a lateral offset d (the straight-line plan), and placed in the world by the rigid
// frame of the path at some s: x along the tangent, y to the left.

#include <vector>

#include "sim/core/pose.h"

namespace gaitbench::sim {

struct PathSegment {
  double straight_m = 0.0;  // a straight line of this length, m; or, when 0, a turn:
  double turn_deg = 0.0;    // heading change, deg, + = to the left
  double radius_m = 0.0;    // of the turn, m (> 0)

  bool operator==(const PathSegment&) const = default;
  void validate(const std::string& field) const;  // throws ParamError naming the field
};

class GaitPath {
 public:
  GaitPath() = default;                                         // straight along +x
  explicit GaitPath(const std::vector<PathSegment>& segments);  // validates

  bool straight() const { return pieces_.empty(); }
  double heading(double s) const;  // rad, of the tangent at arc length s
  // The frame whose x axis is the tangent at s, placed so that the straight-line point (s, d, z)
  // maps to the path's point at s, d to its left, z up.
  Pose frame(double s) const;

 private:
  struct Piece {
    double s0 = 0.0, length = 0.0;
    double x0 = 0.0, y0 = 0.0, heading0 = 0.0;
    double curvature = 0.0;  // 1/m, + = left
  };
  const Piece* piece_at(double s) const;
  std::vector<Piece> pieces_;
};

}  // namespace gaitbench::sim
