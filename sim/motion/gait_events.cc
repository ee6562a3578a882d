#include "sim/motion/gait_events.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "sim/core/units.h"
#include "sim/motion/foot_contact.h"

namespace gaitbench::sim {
namespace {

Segment foot_segment(int side) { return side == 0 ? Segment::kFootL : Segment::kFootR; }

struct ContactProbe {
  const MotionModel& motion;
  FootContactGeometry geometry;
  double threshold;
  mutable MotionState state;

  bool on_floor(int side, double t) const {
    motion.evaluate(t, state);
    return foot_clearance(geometry, state.body.segment(foot_segment(side))) <= threshold;
  }
};

}  // namespace

const char* gait_event_name(GaitEventKind kind) {
  return kind == GaitEventKind::kHeelStrike ? "heel_strike" : "toe_off";
}

std::vector<GaitEvent> detect_gait_events(const MotionModel& motion, double t_begin, double t_end,
                                          const GaitEventOptions& options) {
  const ContactProbe probe{
      motion, foot_contact_geometry(motion.body_model()), options.contact_threshold_m, {}};
  std::vector<GaitEvent> events;
  const double dt = 1.0 / options.sample_rate_hz;
  const auto samples = static_cast<int64_t>(std::ceil((t_end - t_begin) / dt));
  for (int side = 0; side < 2; ++side) {
    bool before = probe.on_floor(side, t_begin);
    for (int64_t i = 1; i <= samples; ++i) {
      const double t1 = std::min(t_end, t_begin + static_cast<double>(i) * dt);
      const bool after = probe.on_floor(side, t1);
      if (after != before) {
        double lo = t_begin + static_cast<double>(i - 1) * dt;
        double hi = t1;
        while (hi - lo > options.tolerance_s) {
          const double mid = 0.5 * (lo + hi);
          (probe.on_floor(side, mid) == before ? lo : hi) = mid;
        }
        events.push_back(
            {0.5 * (lo + hi), side, after ? GaitEventKind::kHeelStrike : GaitEventKind::kToeOff});
      }
      before = after;
    }
  }
  std::sort(events.begin(), events.end(),
            [](const GaitEvent& a, const GaitEvent& b) { return a.t_s < b.t_s; });
  return events;
}

std::vector<StrideRecord> stride_table(const MotionModel& motion,
                                       const std::vector<GaitEvent>& events,
                                       const GaitEventOptions& options) {
  // Footprints: per side, (heel strike, toe-off, position) of each complete stance.
  struct Stance {
    double t_on, t_off;
    Eigen::Vector2d print;
  };
  std::array<std::vector<Stance>, 2> stances;
  MotionState state;
  for (size_t i = 0; i < events.size(); ++i) {
    const GaitEvent& on = events[i];
    if (on.kind != GaitEventKind::kHeelStrike) continue;
    for (size_t j = i + 1; j < events.size(); ++j) {
      if (events[j].side != on.side) continue;
      if (events[j].kind == GaitEventKind::kToeOff) {
        const double mid = 0.5 * (on.t_s + events[j].t_s);
        motion.evaluate(mid, state);
        const Eigen::Vector3d ankle =
            state.body.joint(on.side == 0 ? Joint::kAnkleL : Joint::kAnkleR);
        // On a treadmill the footprint is on the belt, which has moved back by speed * t.
        stances[static_cast<size_t>(on.side)].push_back(
            {on.t_s, events[j].t_s,
             Eigen::Vector2d(ankle.x() + options.surface_speed_mps * mid, ankle.y())});
      }
      break;
    }
  }
  std::vector<StrideRecord> strides;
  for (int side = 0; side < 2; ++side) {
    const auto& own = stances[static_cast<size_t>(side)];
    const auto& other = stances[static_cast<size_t>(1 - side)];
    for (size_t k = 0; k + 1 < own.size(); ++k) {
      StrideRecord r;
      r.side = side;
      r.t_start_s = own[k].t_on;
      r.t_end_s = own[k + 1].t_on;
      r.stride_time_s = r.t_end_s - r.t_start_s;
      r.stance_fraction = (own[k].t_off - own[k].t_on) / r.stride_time_s;
      r.cadence_spm = 120.0 / r.stride_time_s;
      const Eigen::Vector2d stride = own[k + 1].print - own[k].print;
      r.stride_length_m = stride.norm();
      // The other foot's last footprint before this stance.
      const Stance* previous = nullptr;
      for (const Stance& s : other) {
        if (s.t_on < own[k].t_on) previous = &s;
      }
      if (previous != nullptr && r.stride_length_m > 1e-9) {
        const Eigen::Vector2d dir = stride / r.stride_length_m;
        const Eigen::Vector2d d = own[k].print - previous->print;
        r.step_length_m = d.dot(dir);
        r.step_width_m = std::abs(dir.x() * d.y() - dir.y() * d.x());
        // On a turn (this foot's strides change heading by more than kTurnRad) the line of its
        // footprints is an arc: the width is the other footprint's distance from the circle
        // through three of them, not from a chord (which would add the arc's sagitta).
        if (k >= 1) {
          const Eigen::Vector2d a = own[k - 1].print, b = own[k].print, c = own[k + 1].print;
          const Eigen::Vector2d u = b - a, v = c - b;
          const double turn = std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
          constexpr double kTurnRad = deg_to_rad(2.0);
          if (std::abs(turn) > kTurnRad) {
            // Circumcentre of a, b, c.
            const double den = 2.0 * (u.x() * (c - a).y() - u.y() * (c - a).x());
            const double ua = u.squaredNorm(), ca = (c - a).squaredNorm();
            const Eigen::Vector2d centre =
                a +
                Eigen::Vector2d((c - a).y() * ua - u.y() * ca, u.x() * ca - (c - a).x() * ua) / den;
            r.step_width_m = std::abs((previous->print - centre).norm() - (b - centre).norm());
          }
        }
      } else {
        r.step_length_m = std::nan("");
        r.step_width_m = std::nan("");
      }
      strides.push_back(r);
    }
  }
  std::sort(strides.begin(), strides.end(),
            [](const StrideRecord& a, const StrideRecord& b) { return a.t_start_s < b.t_start_s; });
  return strides;
}

}  // namespace gaitbench::sim
