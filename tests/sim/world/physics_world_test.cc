#include "sim/world/physics_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "sim/core/errors.h"
#include "sim/core/part_labels.h"
#include "sim/core/random.h"
#include "sim/core/stamp.h"
#include "sim/core/units.h"
#include "sim/motion/gait_shape.h"
#include "sim/motion/walking_gait.h"

namespace gaitbench::sim {
namespace {

constexpr double kTol = 1e-6;  // analytic ray distances

BodyModel test_body() { return make_body_model({Sex::kMale, 1.75, 75.0}); }

// Standing upright, arms hanging, soles on the floor, pelvis at (x, y).
MotionState standing(const BodyModel& body, double x, double y = 0.0, double lift = 0.0) {
  BodyConfiguration q;
  q.X_WP.translation() = Eigen::Vector3d(x, y, body.leg_length_m + lift);
  MotionState s;
  forward_kinematics(body.skeleton, q, s.body);
  s.X_WR = Pose::Identity();
  return s;
}

// The side of the tapered capsule of balls a and b at axial distance s from a (towards b) lies at
// rho(s) = (ra - s sin(phi)) / cos(phi) from the axis, sin(phi) = (ra - rb) / |b - a|.
double side_radius(const ProxyBall& a, const ProxyBall& b, double s) {
  const double sin_phi = (a.r_m - b.r_m) / (b.p_S - a.p_S).norm();
  return (a.r_m - s * sin_phi) / std::sqrt(1.0 - sin_phi * sin_phi);
}

PhysicsWorldParams only_floor() {
  PhysicsWorldParams p;
  p.rollator = false;
  p.subject = false;
  return p;
}

TEST(PhysicsWorldTest, RayHitsTheFloorAtTheAnalyticDistance) {
  const PhysicsWorld world(only_floor(), nullptr);
  const Eigen::Vector3d o(0.3, 0.2, 0.5);
  const Eigen::Vector3d d(1.0, 0.5, -1.0);
  const auto hit = world.ray_cast(o, d, 5.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 0.5 * d.norm(), kTol);  // 0.75 m
  EXPECT_NEAR(hit->p_W.z(), 0.0, kTol);
  EXPECT_NEAR(hit->p_W.x(), 0.8, kTol);
  EXPECT_TRUE(hit->n_W.isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_EQ(hit->label, label::kFloor);
  // Away from the floor, from below it, or out of range: nothing.
  EXPECT_FALSE(world.ray_cast(o, Eigen::Vector3d(1, 0, 0.1), 100.0));
  EXPECT_FALSE(world.ray_cast(Eigen::Vector3d(0, 0, -0.1), Eigen::Vector3d(0, 0, -1), 10.0));
  EXPECT_FALSE(world.ray_cast(o, d, 0.74));
  EXPECT_FALSE(world.ray_cast(o, Eigen::Vector3d::Zero(), 1.0));
}

// Spheres and triangle meshes (OBJ targets) are in the world for rays, exactly; targets fixed to
// the rollator frame follow it.
TEST(PhysicsWorldTest, RayHitsSpheresMeshesAndRollatorFixedTargets) {
  PhysicsWorld world(only_floor(), nullptr);
  world.add_sphere(make_pose_xyz_rpy({2.0, 0.0, 1.0}, {0, 0, 0}), 0.25, label::kTarget);
  // A closed box mesh (12 triangles), turned 30 deg about z.
  const Pose X_WM = make_pose_xyz_rpy({0.0, 3.0, 1.0}, {0, 0, deg_to_rad(30)});
  world.add_mesh(X_WM, make_box({0.4, 0.6, 0.8}, label::kTarget), label::kTarget);
  // A 0.2 m cube 1 m ahead of the rollator origin, 0.5 m up.
  world.add_box(make_pose_xyz_rpy({1.0, 0.0, 0.5}, {0, 0, 0}), {0.2, 0.2, 0.2}, label::kTarget,
                true);

  auto hit = world.ray_cast({0.0, 0.1, 1.0}, Eigen::Vector3d::UnitX(), 5.0);
  ASSERT_TRUE(hit);  // the sphere, 0.1 m off its centre line
  EXPECT_NEAR(hit->distance_m, 2.0 - std::sqrt(0.25 * 0.25 - 0.1 * 0.1), kTol);
  EXPECT_EQ(hit->label, label::kTarget);
  EXPECT_NEAR(hit->n_W.norm(), 1.0, 1e-12);
  EXPECT_LT(hit->n_W.x(), -0.9);

  // Along the mesh's own -y axis onto its +y face (0.3 m from its centre), from 2 m away.
  const Eigen::Vector3d o_M(0.05, 2.0, -0.1);
  hit = world.ray_cast(X_WM * o_M, X_WM.linear() * -Eigen::Vector3d::UnitY(), 5.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 2.0 - 0.3, kTol);
  EXPECT_TRUE(hit->n_W.isApprox(X_WM.linear() * Eigen::Vector3d::UnitY(), 1e-9));

  // The rollator-fixed cube: at the rollator's pose of the last update, not where it was.
  MotionState state;
  state.X_WR = make_pose_xyz_rpy({5.0, -2.0, 0.0}, {0, 0, deg_to_rad(90)});
  world.update(state);
  hit = world.ray_cast({5.0, -2.0 + 3.0, 0.5}, -Eigen::Vector3d::UnitY(), 5.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 3.0 - 1.0 - 0.1, kTol);
  EXPECT_FALSE(world.ray_cast({0.0, 0.0, 0.5}, Eigen::Vector3d::UnitX(), 1.5));
  EXPECT_THROW(world.add_mesh(Pose::Identity(), TriangleMesh{}, label::kTarget), ParamError);
}

TEST(PhysicsWorldTest, RayHitsBoxesWithTheirLabels) {
  PhysicsWorldParams p = only_floor();
  TableParams table;
  table.X_WT = make_pose_xyz_rpy({2.0, 1.0, 0.0}, {0, 0, 0.5});
  p.table = table;
  TreadmillParams treadmill;
  treadmill.X_WT = make_pose_xyz_rpy({-3.0, 0.0, 0.0}, {0, 0, 0.3});
  p.treadmill = treadmill;
  ChairParams chair;
  chair.X_WC = make_pose_xyz_rpy({2.0, -2.0, 0.0}, {0, 0, 0});
  p.chair = chair;
  PhysicsWorld world(p, nullptr);
  const Pose X_WB = make_pose_xyz_rpy({0.0, 4.0, 1.0}, {0.2, -0.3, 0.4});
  world.add_box(X_WB, {0.4, 0.2, 0.1}, label::kTarget);

  // Straight down onto the table top: 1.5 m above it.
  auto hit = world.ray_cast({2.1, 1.05, 2.24}, -Eigen::Vector3d::UnitZ(), 5.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 2.24 - table.height_m, kTol);
  EXPECT_EQ(hit->label, label::kTable);
  // Beside the table the same ray reaches the floor.
  hit = world.ray_cast({2.0 + 1.0, 1.0 - 0.3, 2.24}, -Eigen::Vector3d::UnitZ(), 5.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 2.24, kTol);
  EXPECT_EQ(hit->label, label::kFloor);

  // Along the treadmill's own -x axis at 0.1 m height onto the end of its deck.
  const Eigen::Vector3d o_T(2.0, 0.1, 0.1);
  hit = world.ray_cast(treadmill.X_WT * o_T, treadmill.X_WT.linear() * -Eigen::Vector3d::UnitX(),
                       5.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 2.0 - 0.5 * treadmill.belt_length_m, kTol);
  EXPECT_EQ(hit->label, label::kTreadmill);
  EXPECT_TRUE(hit->n_W.isApprox(treadmill.X_WT.linear() * Eigen::Vector3d::UnitX(), 1e-12));

  // The chair's backrest from behind, and its seat from above.
  hit = world.ray_cast({1.0, -2.0, 0.6}, Eigen::Vector3d::UnitX(), 5.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 1.0 - 0.5 * chair.seat_depth_m, kTol);
  EXPECT_EQ(hit->label, label::kChair);
  hit = world.ray_cast({2.05, -2.0, 1.0}, -Eigen::Vector3d::UnitZ(), 5.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 1.0 - chair.seat_height_m, kTol);

  // An oblique ray onto a turned box: aim at a known point of its +y face.
  const Eigen::Vector3d target = X_WB * Eigen::Vector3d(0.05, 0.1, -0.02);
  const Eigen::Vector3d dir = X_WB.linear() * Eigen::Vector3d(0.3, -1.0, 0.2);
  const Eigen::Vector3d origin = target - 0.9 * dir.normalized();
  hit = world.ray_cast(origin, dir, 5.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 0.9, kTol);
  EXPECT_LT((hit->p_W - target).norm(), kTol);
  EXPECT_EQ(hit->label, label::kTarget);
  EXPECT_TRUE(hit->n_W.isApprox(X_WB.linear() * Eigen::Vector3d::UnitY(), 1e-9));

  // Nothing there: up into the sky.
  EXPECT_FALSE(world.ray_cast({0, 0, 0.5}, Eigen::Vector3d::UnitZ(), 100.0));
  // A ray that starts inside a box does not see that box, but what lies beyond.
  hit = world.ray_cast(X_WB.translation(), -Eigen::Vector3d::UnitZ(), 5.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->label, label::kFloor);
}

TEST(PhysicsWorldTest, RaysHitTheRollatorAndTheBody) {
  const BodyModel body = test_body();
  PhysicsWorldParams p;
  PhysicsWorld world(p, &body);
  MotionState s = standing(body, -0.30);
  s.X_WR = make_pose_xyz_rpy({0.5, 0.2, 0}, {0, 0, 0.0});
  world.update(s);
  // From the side at axle height onto the outer face of the left rear wheel.
  const RollatorParams& rp = p.rollator_params;
  const Eigen::Vector3d axle = s.X_WR * Eigen::Vector3d(0, 0.5 * rp.width_m, rp.wheel_radius_m);
  auto hit = world.ray_cast(axle + Eigen::Vector3d(0, 1.0, 0.03), -Eigen::Vector3d::UnitY(), 3.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 1.0 - 0.015, kTol);
  EXPECT_EQ(hit->label, label::kRollator);

  // Square onto the side of the left shank's last capsule (calf to ankle), from outside, halfway
  // along it: the surface is rho(s) from the axis.
  const SegmentProxy& px = world.segment_proxies()[static_cast<size_t>(index(Segment::kShankL))];
  const ProxyBall& a = px.balls[static_cast<size_t>(px.count - 2)];
  const ProxyBall& b = px.balls[static_cast<size_t>(px.count - 1)];
  const Pose& X_WS = s.body.segment(Segment::kShankL);
  const double half = 0.5 * (b.p_S - a.p_S).norm();
  const Eigen::Vector3d u = X_WS.linear() * (b.p_S - a.p_S).normalized();
  const Eigen::Vector3d on_axis = X_WS * (0.5 * (a.p_S + b.p_S));
  Eigen::Vector3d dir = -Eigen::Vector3d::UnitY();
  dir = (dir - dir.dot(u) * u).normalized();
  hit = world.ray_cast(on_axis - 1.0 * dir, dir, 3.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 1.0 - side_radius(a, b, half), 1e-9);
  EXPECT_EQ(hit->label, segment_label(Segment::kShankL));
}

// A proxy as the union over its capsules of the balls B(a + l (b - a), ra + l (rb - ra)),
// l in [0, 1]: negative inside. Per capsule the function of l is convex, so a ternary search finds
// its minimum.
double hull_function(const SegmentProxy& px, const Eigen::Vector3d& x) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k + 1 < px.count; ++k) {
    const ProxyBall& a = px.balls[static_cast<size_t>(k)];
    const ProxyBall& b = px.balls[static_cast<size_t>(k) + 1];
    auto f = [&](double l) {
      return (x - (a.p_S + l * (b.p_S - a.p_S))).norm() - (a.r_m + l * (b.r_m - a.r_m));
    };
    double lo = 0.0;
    double hi = 1.0;
    for (int i = 0; i < 80; ++i) {
      const double m1 = lo + (hi - lo) / 3.0;
      const double m2 = hi - (hi - lo) / 3.0;
      if (f(m1) < f(m2)) {
        hi = m2;
      } else {
        lo = m1;
      }
    }
    best = std::min({best, f(0.0), f(1.0), f(0.5 * (lo + hi))});
  }
  return best;
}

TEST(PhysicsWorldTest, RayCastsOnTaperedCapsulesAgreeWithTheirDefinition) {
  const BodyModel body = test_body();
  PhysicsWorldParams p;
  p.floor = false;
  p.rollator = false;
  PhysicsWorld world(p, &body);
  MotionState s = standing(body, 0.0);
  world.update(s);
  RandomStream rng(7, "test.rays", 0);
  int hits = 0;
  for (const Segment seg : {Segment::kShankL, Segment::kFootR, Segment::kHead, Segment::kTorso}) {
    const SegmentProxy& px = world.segment_proxies()[static_cast<size_t>(index(seg))];
    const Pose& X_WS = s.body.segment(seg);
    const Pose X_SW = X_WS.inverse();
    for (int i = 0; i < 250; ++i) {
      // Rays from 1 m away aimed near the segment's middle.
      const Eigen::Vector3d centre = X_WS * (0.5 * (px.balls[0].p_S + px.balls[1].p_S));
      Eigen::Vector3d dir(rng.normal(), rng.normal(), rng.normal());
      dir.normalize();
      const Eigen::Vector3d aim =
          centre +
          0.15 * Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
      const Eigen::Vector3d origin = aim - 1.0 * dir;
      const auto hit = world.ray_cast(origin, dir, 3.0);
      // The first solid along the ray may be another segment: only judge hits on this one.
      if (hit && hit->label != segment_label(seg)) continue;
      if (hit) {
        ++hits;
        EXPECT_NEAR(hull_function(px, X_SW * hit->p_W), 0.0, 1e-9);
        EXPECT_GT(hull_function(px, X_SW * (hit->p_W - 1e-6 * dir)), 0.0);
        // The normal is the gradient of the distance: a step along it leaves the hull by it.
        EXPECT_NEAR(hull_function(px, X_SW * (hit->p_W + 1e-4 * hit->n_W)), 1e-4, 1e-8);
      } else {
        for (double t = 0.3; t < 1.7; t += 0.002) {
          ASSERT_GT(hull_function(px, X_SW * (origin + t * dir)), -1e-3) << "missed a hit";
        }
      }
    }
  }
  EXPECT_GT(hits, 200);
}

TEST(PhysicsWorldTest, BatchedRaysMatchSingleRays) {
  const BodyModel body = test_body();
  PhysicsWorld world(PhysicsWorldParams{}, &body);
  world.update(standing(body, -0.30));
  const std::vector<Ray> rays = {{{0.3, 0.1, 0.1}, {-1, 0, 0}, 1.5},
                                 {{0.3, -0.1, 0.1}, {-1, 0, 0}, 1.5},
                                 {{0.3, 0.0, 1.0}, {0, 0, 1}, 1.5}};
  std::vector<std::optional<RayHit>> hits(rays.size());
  world.ray_cast(rays, hits);
  for (size_t i = 0; i < rays.size(); ++i) {
    const auto single = world.ray_cast(rays[i]);
    ASSERT_EQ(single.has_value(), hits[i].has_value());
    if (single) {
      EXPECT_EQ(single->distance_m, hits[i]->distance_m);
    }
  }
  ASSERT_TRUE(hits[0]);
  EXPECT_EQ(hits[0]->label, segment_label(Segment::kShankL));  // the IR ranger sees the ankle
  EXPECT_FALSE(hits[2]);
  std::vector<std::optional<RayHit>> wrong(1);
  EXPECT_THROW(world.ray_cast(rays, wrong), std::invalid_argument);
}

TEST(PhysicsWorldTest, StandingBehindTheRollatorIsNoContact) {
  const BodyModel body = test_body();
  PhysicsWorld world(PhysicsWorldParams{}, &body);
  world.update(standing(body, -0.30));
  std::vector<BodyRollatorContact> contacts;
  world.body_rollator_contacts(contacts);
  EXPECT_TRUE(contacts.empty());
  EXPECT_FALSE(world.deepest_body_rollator_contact());
}

TEST(PhysicsWorldTest, ALegInsideTheFrameIsAContactOfTheRightDepth) {
  const BodyModel body = test_body();
  PhysicsWorldParams p;
  PhysicsWorld world(p, &body);
  const auto& tubes = world.rollator_tubes();
  const auto bar = std::find_if(tubes.begin(), tubes.end(),
                                [](const RollatorTube& t) { return t.name == "cross_bar"; });
  ASSERT_NE(bar, tubes.end());
  // Stand (sunk into the floor, which the contact query ignores) so the thighs hang just behind
  // the cross bar (horizontal, along y), their axes a distance delta from the bar's axis, the bar
  // crossing each thigh's lower capsule: signed distance = delta cos(phi) + s sin(phi) - ra - r_bar
  // for the axial distance s from that capsule's upper ball.
  const double delta = 0.06;
  const double sink = -0.35;
  MotionState s = standing(body, bar->p0_R.x() - delta, 0.0, sink);
  world.update(s);
  const SegmentProxy& px = world.segment_proxies()[static_cast<size_t>(index(Segment::kThighL))];
  ASSERT_EQ(px.count, 3);
  const ProxyBall& a = px.balls[1];
  const ProxyBall& b = px.balls[2];
  const double axial = (s.body.segment(Segment::kThighL) * a.p_S).z() - bar->p0_R.z();
  const double L = (b.p_S - a.p_S).norm();
  ASSERT_GT(axial, 0.1 * L);
  ASSERT_LT(axial, 0.9 * L);
  const double sin_phi = (a.r_m - b.r_m) / L;
  const double expected_depth =
      -(delta * std::sqrt(1 - sin_phi * sin_phi) + axial * sin_phi - a.r_m - bar->radius_m);
  ASSERT_GT(expected_depth, 0.005);
  // Both thighs hang behind the bar, at the same depth (the sunk pelvis meets the mast too).
  std::vector<BodyRollatorContact> contacts;
  world.body_rollator_contacts(contacts);
  int thighs = 0;
  for (const BodyRollatorContact& c : contacts) {
    if (c.segment != Segment::kThighL && c.segment != Segment::kThighR) continue;
    ++thighs;
    EXPECT_EQ(tubes[static_cast<size_t>(c.tube)].name, "cross_bar");
    EXPECT_NEAR(c.depth_m, expected_depth, 1e-6);
    EXPECT_NEAR(c.p_R.z(), bar->p0_R.z(), bar->radius_m + 1e-6);
  }
  EXPECT_EQ(thighs, 2);
  for (size_t i = 1; i < contacts.size(); ++i) {
    EXPECT_LT(index(contacts[i - 1].segment), index(contacts[i].segment));  // segment order
  }

  // Through the rear post: the thigh and shank of a subject standing astride it.
  const Eigen::Vector3d post = s.X_WR * Eigen::Vector3d(0, 0.5 * p.rollator_params.width_m, 0.3);
  s = standing(body, 0.0, post.y() - 0.5 * body.hip_separation_m);
  world.update(s);
  world.body_rollator_contacts(contacts);
  ASSERT_FALSE(contacts.empty());
  bool post_hit = false;
  for (const auto& c : contacts) {
    const std::string& name = tubes[static_cast<size_t>(c.tube)].name;
    post_hit |= name == "rear_post_l" || name == "wheel_rear_l";
  }
  EXPECT_TRUE(post_hit);
}

TEST(PhysicsWorldTest, HandsOnTheGripsAreExpected) {
  const BodyModel body = test_body();
  PhysicsWorldParams p;
  PhysicsWorld world(p, &body);
  // The left arm straight, reaching forward and down at 45 deg, its hand's distal end on the left
  // grip's centre; the rest of the body well behind the frame.
  const RollatorModel rollator(p.rollator_params);
  BodyConfiguration q;
  q.R_PS[static_cast<size_t>(index(Segment::kUpperArmL))] =
      Eigen::AngleAxisd(-0.25 * kPi, Eigen::Vector3d::UnitY()).matrix();
  MotionState s;
  forward_kinematics(body.skeleton, q, s.body);
  q.X_WP.translation() = rollator.grips()[0] - s.body.joint(Joint::kHandL);
  forward_kinematics(body.skeleton, q, s.body);
  ASSERT_LT((s.body.joint(Joint::kHandL) - rollator.grips()[0]).norm(), 1e-12);
  world.update(s);
  const auto held = world.deepest_body_rollator_contact();
  EXPECT_FALSE(held) << segment_name(held->segment) << " "
                     << world.rollator_tubes()[static_cast<size_t>(held->tube)].name << " "
                     << held->depth_m;
  p.hands_hold_handles = false;
  PhysicsWorld strict(p, &body);
  strict.update(s);
  const auto c = strict.deepest_body_rollator_contact();
  ASSERT_TRUE(c);
  EXPECT_EQ(c->segment, Segment::kHandL);
  EXPECT_EQ(strict.rollator_tubes()[static_cast<size_t>(c->tube)].name, "grip_l");
}

TEST(PhysicsWorldTest, FootOnTheFloorIsInContact) {
  const BodyModel body = test_body();
  PhysicsWorldParams p;
  p.rollator = false;
  PhysicsWorld world(p, &body);
  world.update(standing(body, 0.0));
  // Standing flat: both balls rest on the sole, which is on the floor.
  FootContact f = world.foot_contact(Side::kLeft);
  EXPECT_NEAR(f.clearance_m, 0.0, 1e-12);
  EXPECT_NEAR(f.heel_clearance_m, 0.0, 1e-12);
  EXPECT_NEAR(f.toe_clearance_m, 0.0, 1e-12);
  EXPECT_TRUE(f.in_contact && f.heel_contact && f.toe_contact);
  EXPECT_EQ(f.support_label, label::kFloor);
  EXPECT_NEAR(f.heel_point_W.z(), 0.0, 1e-12);
  // Lifted by 5 cm: clear. Sunk by 2 mm: penetrating, by that much.
  world.update(standing(body, 0.0, 0.0, 0.05));
  f = world.foot_contact(Side::kRight);
  EXPECT_NEAR(f.clearance_m, 0.05, 1e-12);
  EXPECT_FALSE(f.in_contact);
  world.update(standing(body, 0.0, 0.0, -0.002));
  EXPECT_NEAR(world.foot_contact(Side::kRight).clearance_m, -0.002, 1e-12);

  // A toe-up foot touches with its heel only.
  MotionState s = standing(body, 0.0);
  BodyConfiguration q;
  q.X_WP.translation() = Eigen::Vector3d(0, 0, body.leg_length_m);
  q.R_PS[static_cast<size_t>(index(Segment::kFootL))] =
      Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitY()).matrix();  // toe up
  forward_kinematics(body.skeleton, q, s.body);
  world.update(s);
  f = world.foot_contact(Side::kLeft);
  EXPECT_GT(f.toe_clearance_m, 0.02);
  EXPECT_LT(f.heel_clearance_m, f.toe_clearance_m);
  EXPECT_NEAR(f.clearance_m, f.heel_clearance_m, 0.0);

  // On a treadmill the deck is the support.
  PhysicsWorldParams tp = p;
  TreadmillParams t;
  tp.treadmill = t;
  PhysicsWorld on_belt(tp, &body);
  on_belt.update(standing(body, 0.0, 0.0, t.deck_height_m + 0.0005));
  f = on_belt.foot_contact(Side::kLeft);
  EXPECT_NEAR(f.clearance_m, 0.0005, 1e-12);
  EXPECT_EQ(f.support_label, label::kTreadmill);
  EXPECT_TRUE(f.in_contact);
}

// The subject stands still and the rollator rolls back into them at 0.5 m/s.
class RollatorBacksIntoSubject final : public MotionModel {
 public:
  explicit RollatorBacksIntoSubject(const BodyModel& body) : body_(body) {}
  void evaluate(double t, MotionState& out) const override {
    out = standing(body_, -0.5);
    out.X_WR.translation() = Eigen::Vector3d(-0.5 * t, 0, 0);
  }
  const BodyModel& body_model() const override { return body_; }

 private:
  const BodyModel& body_;
};

TEST(PhysicsWorldTest, FindsTheFirstContactOfASequence) {
  const BodyModel body = test_body();
  PhysicsWorld world(PhysicsWorldParams{}, &body);
  const RollatorBacksIntoSubject motion(body);
  const auto first = find_first_body_rollator_contact(world, motion, 4.0, 100.0);
  ASSERT_TRUE(first);
  // The first frame at which anything of the subject is inside the frame by the tolerance: the
  // sample before it is clear, this one is not.
  MotionState s;
  motion.evaluate(Stamp::of_frame(first->sample - 1, 100.0).seconds(), s);
  world.update(s);
  EXPECT_FALSE(world.deepest_body_rollator_contact());
  EXPECT_GT(first->t_s, 0.1);
  EXPECT_LT(first->t_s, 3.5);
  const std::string message = describe(*first, world);
  EXPECT_NE(message.find("walks into the rollator"), std::string::npos) << message;
  EXPECT_NE(message.find(std::string(segment_name(first->contact.segment))), std::string::npos);
  EXPECT_NE(message.find(Stamp::of_frame(first->sample, 100.0).str()), std::string::npos)
      << message;

  // A stationary rollator well ahead: no contact over the whole sequence.
  class Still final : public MotionModel {
   public:
    explicit Still(const BodyModel& b) : b_(b) {}
    void evaluate(double, MotionState& out) const override { out = standing(b_, -0.3); }
    const BodyModel& body_model() const override { return b_; }
    const BodyModel& b_;
  } still(body);
  EXPECT_FALSE(find_first_body_rollator_contact(world, still, 1.0, 100.0));
}

TEST(PhysicsWorldTest, ANormalRollatorWalkNeverTouchesTheFrame) {
  const BodyModel body = test_body();
  PhysicsWorldParams p;
  const RollatorModel rollator(p.rollator_params);
  WalkingGaitParams wp;
  wp.shape = normal_gait(0.8, 1.75, 0.0, 0.12, true);
  wp.duration_s = 4.0;
  wp.holds_rollator = true;
  wp.p_RGrip = rollator.grips();
  const WalkingGait walk(body, wp);
  PhysicsWorld world(p, &body);
  const auto first = find_first_body_rollator_contact(world, walk, 4.0, 100.0);
  EXPECT_FALSE(first) << describe(*first, world);
}

TEST(PhysicsWorldTest, SameInputsGiveTheSameBytes) {
  const BodyModel body = test_body();
  auto run = [&body]() {
    PhysicsWorld world(PhysicsWorldParams{}, &body);
    std::vector<double> out;
    const RollatorBacksIntoSubject motion(body);
    MotionState s;
    std::vector<BodyRollatorContact> contacts;
    for (int i = 0; i < 120; ++i) {
      motion.evaluate(0.01 * i, s);
      world.update(s);
      for (const double y : {0.1, -0.1}) {
        const auto hit = world.ray_cast(s.X_WR * Eigen::Vector3d(0.3, y, 0.1),
                                        s.X_WR.linear() * -Eigen::Vector3d::UnitX(), 1.5);
        out.push_back(hit ? hit->distance_m : -1.0);
      }
      world.body_rollator_contacts(contacts);
      for (const auto& c : contacts) {
        out.push_back(c.depth_m);
        out.push_back(c.p_W.x());
      }
      out.push_back(world.foot_contact(Side::kLeft).clearance_m);
    }
    return out;
  };
  const std::vector<double> a = run();
  const std::vector<double> b = run();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

TEST(PhysicsWorldTest, ValidateNamesTheField) {
  PhysicsWorldParams p;
  p.subject = false;
  p.contact_tolerance_m = -1.0;
  try {
    PhysicsWorld world(p, nullptr);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_EQ(e.field(), "contact_tolerance_m");
  }
  p = PhysicsWorldParams{};
  p.subject = false;
  TableParams t;
  t.height_m = 0.0;
  p.table = t;
  try {
    PhysicsWorld world(p, nullptr);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_EQ(e.field(), "height_m");
  }
  p = PhysicsWorldParams{};
  p.subject = false;
  p.rollator_params.wheel_radius_m = -1;
  EXPECT_THROW(PhysicsWorld(p, nullptr), ParamError);
  PhysicsWorld world(only_floor(), nullptr);
  EXPECT_THROW(world.add_box(Pose::Identity(), {0.1, 0.0, 0.1}, label::kTarget), ParamError);
}

}  // namespace
}  // namespace gaitbench::sim
