// Tests of the BODY_25 landmarks: OpenPose's order and names, the left/right pairing, that the
// landmarks on the skin (face, toes, heels) lie on the body mesh's surface and those inside it no
// deeper than they declare, for several subjects, and their anatomical arrangement when standing.

#include "sim/body/body25_landmarks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sim/body/body_mesh.h"

namespace gaitbench::sim {
namespace {

// Distance from p to the triangle abc (closest point by regions, Ericson 2005, 5.1.5).
double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  }
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

double distance_to_mesh(const Eigen::Vector3d& p, const TriangleMesh& mesh) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const auto v = [&](size_t i) { return mesh.positions[mesh.indices[t + i]].cast<double>(); };
    best = std::min(best, point_triangle_distance(p, v(0), v(1), v(2)));
  }
  return best;
}

TEST(Body25LandmarksTest, OpenPoseOrderNamesAndMirrors) {
  EXPECT_EQ(body25_name(0), "Nose");
  EXPECT_EQ(body25_name(1), "Neck");
  EXPECT_EQ(body25_name(4), "RWrist");
  EXPECT_EQ(body25_name(8), "MidHip");
  EXPECT_EQ(body25_name(11), "RAnkle");
  EXPECT_EQ(body25_name(15), "REye");
  EXPECT_EQ(body25_name(18), "LEar");
  EXPECT_EQ(body25_name(19), "LBigToe");
  EXPECT_EQ(body25_name(21), "LHeel");
  EXPECT_EQ(body25_name(24), "RHeel");
  int legs = 0, arms = 0;
  for (int k = 0; k < kBody25Count; ++k) {
    const int m = body25_mirror(k);
    EXPECT_EQ(body25_mirror(m), k);
    EXPECT_EQ(body25_group(m), body25_group(k));
    const std::string name(body25_name(k)), mirror(body25_name(m));
    if (m == k) {
      EXPECT_TRUE(name == "Nose" || name == "Neck" || name == "MidHip") << name;
    } else {
      // The same name with L and R exchanged.
      EXPECT_EQ(name.substr(1), mirror.substr(1));
      EXPECT_NE(name[0], mirror[0]);
    }
    legs += body25_is_leg(k) ? 1 : 0;
    arms += body25_is_arm(k) ? 1 : 0;
  }
  EXPECT_EQ(legs, 12);  // hip, knee, ankle, big toe, small toe, heel a side
  EXPECT_EQ(arms, 6);
  EXPECT_EQ(body25_group(static_cast<int>(Body25::kLHeel)), Body25Group::kFoot);
}

class Body25SubjectTest : public ::testing::TestWithParam<AnthropometryParams> {};

TEST_P(Body25SubjectTest, SkinLandmarksLieOnTheMeshAndInnerOnesWithinTheirDepth) {
  const BodyModel model = make_body_model(GetParam());
  const auto meshes = make_segment_meshes(model);
  const Body25Landmarks landmarks = body25_landmarks(model);
  for (int k = 0; k < kBody25Count; ++k) {
    const Body25Landmark& l = landmarks[static_cast<size_t>(k)];
    SCOPED_TRACE(std::string(body25_name(k)));
    const double d = distance_to_mesh(l.p_S, meshes[static_cast<size_t>(index(l.segment))]);
    EXPECT_EQ(l.labels[0], segment_label(l.segment));
    if (l.depth_m == 0.0) {
      // On the skin: the face's points and the toe and heel points within 1 cm of the surface
      // (measured up to 6.2 mm, at the small toes; the eyes 4.2 mm).
      EXPECT_LT(d, 0.010);
    } else {
      EXPECT_LT(d, l.depth_m);
    }
  }
}

TEST_P(Body25SubjectTest, StandingArrangementIsAnatomical) {
  const BodyModel model = make_body_model(GetParam());
  BodyPose pose;
  forward_kinematics(model.skeleton, BodyConfiguration{}, pose);
  std::array<Eigen::Vector3d, kBody25Count> p;
  body25_positions(body25_landmarks(model), pose, p);
  const auto at = [&p](Body25 k) -> const Eigen::Vector3d& { return p[static_cast<size_t>(k)]; };
  using B = Body25;
  // Facing +x, left is +y, up is +z.
  EXPECT_GT(at(B::kNose).x(), at(B::kLEye).x());
  EXPECT_GT(at(B::kLEye).x(), at(B::kLEar).x());
  EXPECT_GT(at(B::kLEye).z(), at(B::kNose).z());
  EXPECT_GT(at(B::kNose).z(), at(B::kNeck).z());
  EXPECT_NEAR(at(B::kLEye).y() - at(B::kREye).y(), 0.064, 0.01);  // interpupillary distance
  EXPECT_GT(at(B::kLEar).y() - at(B::kREar).y(), 0.12);           // head breadth
  EXPECT_NEAR((at(B::kNeck) - 0.5 * (at(B::kLShoulder) + at(B::kRShoulder))).norm(), 0, 1e-9);
  EXPECT_NEAR((at(B::kMidHip) - 0.5 * (at(B::kLHip) + at(B::kRHip))).norm(), 0, 1e-9);
  EXPECT_NEAR((at(B::kLKnee) - pose.joint(Joint::kKneeL)).norm(), 0, 1e-12);
  for (const bool left : {true, false}) {
    const double lateral = left ? 1.0 : -1.0;
    const Eigen::Vector3d& ankle = at(left ? B::kLAnkle : B::kRAnkle);
    const Eigen::Vector3d& big = at(left ? B::kLBigToe : B::kRBigToe);
    const Eigen::Vector3d& small = at(left ? B::kLSmallToe : B::kRSmallToe);
    const Eigen::Vector3d& heel = at(left ? B::kLHeel : B::kRHeel);
    EXPECT_GT(big.x(), small.x());
    EXPECT_GT(small.x(), ankle.x());
    EXPECT_LT(heel.x(), ankle.x());
    EXPECT_GT(lateral * (small.y() - big.y()), 0.02);  // the fifth toe on the outer side
    EXPECT_LT(std::max({big.z(), small.z(), heel.z()}), ankle.z());
    EXPECT_NEAR(big.x() - heel.x(), model.foot_length_m, 0.005);
    EXPECT_GT(lateral * (at(left ? B::kLHip : B::kRHip).y() - at(B::kMidHip).y()), 0.05);
  }
}

AnthropometryParams subject(Sex sex, double height, double mass, double variation) {
  AnthropometryParams p;
  p.sex = sex;
  p.height_m = height;
  p.mass_kg = mass;
  p.variation = variation;
  p.seed = 5;
  return p;
}

INSTANTIATE_TEST_SUITE_P(Subjects, Body25SubjectTest,
                         ::testing::Values(subject(Sex::kMale, 1.75, 75, 0.0),
                                           subject(Sex::kFemale, 1.55, 52, 0.0),
                                           subject(Sex::kMale, 2.0, 110, 0.03)));

}  // namespace
}  // namespace gaitbench::sim
