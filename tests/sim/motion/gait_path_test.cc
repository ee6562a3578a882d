#include "sim/motion/gait_path.h"

#include <gtest/gtest.h>

#include <cmath>

#include "foot_slip.h"
#include "sim/body/body_mesh.h"
#include "sim/core/errors.h"
#include "sim/core/units.h"
#include "sim/motion/foot_contact.h"
#include "sim/motion/gait_events.h"
#include "sim/motion/walking_gait.h"

namespace gaitbench::sim {
namespace {

double yaw_of(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

TEST(GaitPathTest, StraightsAndTurnsJoinEndToEnd) {
  const GaitPath path({{2.0, 0, 0}, {0, 90.0, 1.5}, {3.0, 0, 0}});
  auto point = [&](double s) { return Eigen::Vector3d(path.frame(s) * Eigen::Vector3d(s, 0, 0)); };
  EXPECT_NEAR((point(1.0) - Eigen::Vector3d(1.0, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((point(-1.0) - Eigen::Vector3d(-1.0, 0, 0)).norm(), 0.0, 1e-12);  // straight back
  const double arc = 0.5 * kPi * 1.5;
  EXPECT_NEAR((point(2.0 + arc) - Eigen::Vector3d(3.5, 1.5, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(path.heading(2.0 + arc), 0.5 * kPi, 1e-12);
  EXPECT_NEAR((point(2.0 + arc + 3.0) - Eigen::Vector3d(3.5, 4.5, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((point(100.0) - Eigen::Vector3d(3.5, 4.5 + 100.0 - 5.0 - arc, 0)).norm(), 0, 1e-9);
  // Continuous, and a lateral offset d lies d to the left of the tangent.
  for (double s = 0.0; s < 8.0; s += 0.01) {
    EXPECT_LT((point(s + 0.01) - point(s)).norm(), 0.0100001);
    const Pose T = path.frame(s);
    const Eigen::Vector3d left = T * Eigen::Vector3d(s, 0.1, 0) - point(s);
    EXPECT_NEAR(left.dot(T.linear().col(1)), 0.1, 1e-12);
  }
  EXPECT_TRUE(GaitPath().straight());
  EXPECT_THROW(GaitPath({{0, 0, 0}}), ParamError);
  EXPECT_THROW(GaitPath({{0, 45.0, 0.1}}), ParamError);  // too tight for a walker
}

struct PathWalk {
  BodyModel body = make_body_model({Sex::kMale, 1.75, 75.0});
  std::unique_ptr<WalkingGait> gait;
  WalkingGaitParams params;
};

PathWalk path_walk(double turn_deg, bool rollator) {
  PathWalk w;
  w.params.shape = normal_gait(0.8, 1.75, 0.0, 0.12, rollator);
  w.params.duration_s = 14.0;
  w.params.holds_rollator = rollator;
  w.params.path = {{2.0, 0, 0}, {0, turn_deg, 1.5}, {20.0, 0, 0}};
  w.gait = std::make_unique<WalkingGait>(w.body, w.params);
  return w;
}

class PathWalkTest : public ::testing::TestWithParam<std::tuple<double, bool>> {};

// Walking a turn: the pelvis and the rollator turn by the path's angle, the rollator's x axis on
// the path's tangent, the feet still planted without skate, the hands on the grips and the step
// width kept.
TEST_P(PathWalkTest, TurnsByThePathsAngleWithFeetPlanted) {
  const auto [turn_deg, rollator] = GetParam();
  const PathWalk w = path_walk(turn_deg, rollator);
  MotionState a, b;
  // Compared at the same phase of the stride, so the pelvis's own rotation cancels.
  const double stride = 120.0 / w.params.shape.cadence_spm;
  w.gait->evaluate(0.5, a);
  w.gait->evaluate(0.5 + std::floor(13.0 / stride) * stride, b);
  const double pelvis_turn = yaw_of(b.body.segment(Segment::kPelvis).linear()) -
                             yaw_of(a.body.segment(Segment::kPelvis).linear());
  const double rollator_turn = yaw_of(b.X_WR.linear()) - yaw_of(a.X_WR.linear());
  std::printf("turn %.0f deg (%s): pelvis %.1f, rollator %.1f deg\n", turn_deg,
              rollator ? "rollator" : "overground", rad_to_deg(pelvis_turn),
              rad_to_deg(rollator_turn));
  EXPECT_NEAR(rad_to_deg(pelvis_turn), turn_deg, 3.0);
  if (rollator) {
    EXPECT_NEAR(rad_to_deg(rollator_turn), turn_deg, 1.0);
  }

  // Skate and sink per stance, between contact events.
  const FootContactGeometry g = foot_contact_geometry(w.body);
  const auto events = detect_gait_events(*w.gait, 0.5, 13.5);
  double worst_skate = 0, worst_sink = 0, worst_grip = 0;
  int stances = 0;
  for (size_t i = 0; i < events.size(); ++i) {
    if (events[i].kind != GaitEventKind::kHeelStrike) continue;
    size_t j = i + 1;
    while (j < events.size() && events[j].side != events[i].side) ++j;
    if (j >= events.size()) break;
    const Segment foot = events[i].side == 0 ? Segment::kFootL : Segment::kFootR;
    double skate = 0;
    for (double t = events[i].t_s; t < events[j].t_s; t += 0.001) {
      w.gait->evaluate(t, a);
      w.gait->evaluate(t + 0.001, b);
      const Pose& Xa = a.body.segment(foot);
      worst_sink = std::min(worst_sink, foot_clearance(g, Xa));
      skate += contact_slip_m(g, Xa, b.body.segment(foot));
    }
    worst_skate = std::max(worst_skate, skate);
    ++stances;
  }
  if (rollator) {
    for (double t = 0.5; t < 13.5; t += 0.023) {
      w.gait->evaluate(t, a);
      for (int side = 0; side < 2; ++side) {
        const Segment hand = side == 0 ? Segment::kHandL : Segment::kHandR;
        const Eigen::Vector3d grip =
            a.body.segment(hand) * hand_grip_centre(w.body, side == 0 ? Side::kLeft : Side::kRight);
        const Eigen::Vector3d bar = a.X_WR * w.params.p_RGrip[static_cast<size_t>(side)];
        worst_grip = std::max(worst_grip, (grip - bar).norm());
      }
    }
  }
  // Step width: the lateral distance between consecutive footprints (ankles at mid-stance),
  // across the heading of the pelvis between them (averaged over half a stride, which cancels
  // its own rotation).
  struct Print {
    double t;
    Eigen::Vector3d p;
  };
  std::vector<Print> prints;
  for (size_t i = 0; i < events.size(); ++i) {
    if (events[i].kind != GaitEventKind::kHeelStrike) continue;
    for (size_t j = i + 1; j < events.size(); ++j) {
      if (events[j].side != events[i].side) continue;
      const double mid = 0.5 * (events[i].t_s + events[j].t_s);
      w.gait->evaluate(mid, a);
      prints.push_back({mid, a.body.joint(events[i].side == 0 ? Joint::kAnkleL : Joint::kAnkleR)});
      break;
    }
  }
  double width = 0;
  int widths = 0;
  for (size_t i = 1; i < prints.size(); ++i) {
    const double t = 0.5 * (prints[i - 1].t + prints[i].t);
    w.gait->evaluate(t - 0.25 * stride, a);
    w.gait->evaluate(t + 0.25 * stride, b);
    const double h = 0.5 * (yaw_of(a.body.segment(Segment::kPelvis).linear()) +
                            yaw_of(b.body.segment(Segment::kPelvis).linear()));
    const Eigen::Vector3d d = prints[i].p - prints[i - 1].p;
    width += std::abs(-std::sin(h) * d.x() + std::cos(h) * d.y());
    ++widths;
  }
  width /= widths;
  // Ground truth's strides measure it on the turn from the arc of the foot's own footprints:
  // right on average, and within 7 cm where the turn begins and ends (where the footprints do not
  // lie on one circle).
  double gt_width = 0, gt_worst = 0;
  int gt_widths = 0;
  for (const auto& r : stride_table(*w.gait, events)) {
    if (std::isnan(r.step_width_m)) continue;
    gt_worst = std::max(gt_worst, std::abs(r.step_width_m - 0.12));
    gt_width += r.step_width_m;
    ++gt_widths;
  }
  EXPECT_LT(gt_worst, 0.07);  // a chord would be 25 cm out
  gt_width /= gt_widths;
  EXPECT_NEAR(gt_width, 0.12, 0.015);
  std::printf(
      "  %d stances: skate %.2f mm, sink %.3f mm, grip %.2f mm, step width %.3f m (strides %.3f, "
      "worst %+.3f)\n",
      stances, worst_skate * 1e3, worst_sink * 1e3, worst_grip * 1e3, width, gt_width, gt_worst);
  EXPECT_GE(stances, 15);
  EXPECT_LT(worst_skate, 0.005);
  EXPECT_GT(worst_sink, -0.002);
  EXPECT_LT(worst_grip, 0.005);
  EXPECT_NEAR(width, 0.12, 0.015);
}

INSTANTIATE_TEST_SUITE_P(Turns, PathWalkTest,
                         ::testing::Values(std::make_tuple(90.0, true),
                                           std::make_tuple(-60.0, true),
                                           std::make_tuple(90.0, false)));

}  // namespace
}  // namespace gaitbench::sim
