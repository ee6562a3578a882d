#include "sim/motion/gait_path.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/core/errors.h"
#include "sim/core/units.h"

namespace gaitbench::sim {

void PathSegment::validate(const std::string& field) const {
  if (!(straight_m >= 0.0 && straight_m <= 1e4)) {
    throw ParamError(field + ".straight_m",
                     "must be in [0, 10000], got " + std::to_string(straight_m));
  }
  if (straight_m > 0.0) {
    if (turn_deg != 0.0) throw ParamError(field, "a segment is either straight_m or turn_deg");
    return;
  }
  if (!(std::abs(turn_deg) > 0.0 && std::abs(turn_deg) <= 720.0)) {
    throw ParamError(field + ".turn_deg", "needs straight_m > 0 or turn_deg in [-720, 720], not 0");
  }
  // Gentle turns: a walker user needs room for the frame and both feet inside the turn.
  if (!(radius_m >= 0.5 && radius_m <= 1e4)) {
    throw ParamError(field + ".radius_m",
                     "must be in [0.5, 10000], got " + std::to_string(radius_m));
  }
}

GaitPath::GaitPath(const std::vector<PathSegment>& segments) {
  double s = 0.0, x = 0.0, y = 0.0, heading = 0.0;
  for (size_t i = 0; i < segments.size(); ++i) {
    const PathSegment& seg = segments[i];
    seg.validate("path." + std::to_string(i));
    Piece p{s, 0.0, x, y, heading, 0.0};
    if (seg.straight_m > 0.0) {
      p.length = seg.straight_m;
    } else {
      const double angle = deg_to_rad(seg.turn_deg);
      p.length = std::abs(angle) * seg.radius_m;
      p.curvature = angle / p.length;
    }
    pieces_.push_back(p);
    // The end of this piece.
    const Pose end = frame(s + p.length);
    const Eigen::Vector3d at = end * Eigen::Vector3d(s + p.length, 0.0, 0.0);
    s += p.length;
    x = at.x();
    y = at.y();
    heading += p.curvature * p.length;
  }
  // Beyond the last piece: straight on.
  pieces_.push_back({s, 1e30, x, y, heading, 0.0});
  if (segments.empty()) pieces_.clear();
}

const GaitPath::Piece* GaitPath::piece_at(double s) const {
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                             [](double value, const Piece& p) { return value < p.s0; });
  return it == pieces_.begin() ? &pieces_.front() : &*(it - 1);
}

double GaitPath::heading(double s) const {
  if (pieces_.empty()) return 0.0;
  const Piece& p = *piece_at(s);
  return p.heading0 + p.curvature * std::max(s - p.s0, 0.0);
}

Pose GaitPath::frame(double s) const {
  Pose T = Pose::Identity();
  if (pieces_.empty()) return T;
  const Piece& p = *piece_at(s);
  const double u = s - p.s0;  // negative only before the first piece: straight back
  double x, y;
  if (p.curvature == 0.0 || u <= 0.0) {
    x = p.x0 + u * std::cos(p.heading0);
    y = p.y0 + u * std::sin(p.heading0);
  } else {
    const double r = 1.0 / p.curvature;
    const double h = p.heading0 + p.curvature * u;
    x = p.x0 + r * (std::sin(h) - std::sin(p.heading0));
    y = p.y0 - r * (std::cos(h) - std::cos(p.heading0));
  }
  const double h = heading(s);
  T.linear() = Eigen::AngleAxisd(h, Eigen::Vector3d::UnitZ()).matrix();
  T.translation() = Eigen::Vector3d(x, y, 0.0) - T.linear() * Eigen::Vector3d(s, 0.0, 0.0);
  return T;
}

}  // namespace gaitbench::sim
