#pragma once
// The 25 keypoints of OpenPose's BODY_25 model as landmarks on gaitbench's body: each is a point
// fixed in one segment's frame, so it moves with the posed skeleton, and comes from the body
// model's own geometry (sim/body/anthropometry.h, body_mesh.h), defined here and nowhere else.
//
// Order and names are OpenPose's (REFERENCES.md, "Formats worth speaking"): 0 Nose, 1 Neck,
// 2-4 RShoulder/RElbow/RWrist, 5-7 the same left, 8 MidHip, 9-11 RHip/RKnee/RAnkle, 12-14 left,
// 15 REye, 16 LEye, 17 REar, 18 LEar, 19 LBigToe, 20 LSmallToe, 21 LHeel, 22 RBigToe, 23 RSmallToe,
// 24 RHeel. Files use these names as they are (keypoints.csv columns Nose_u, Nose_v, Nose_c, ...).
//
// Where each lies:
// - joints of the 23-joint skeleton where OpenPose has the same landmark: shoulders, elbows,
//   wrists, hips (femoral head centres), knees, ankles (malleoli midpoint);
// - Neck: midway between the shoulder joint centres, fixed in the torso (OpenPose's neck is
//   trained on COCO-style labels at the base of the neck between the shoulders, not at C7);
// - MidHip: midway between the hip joint centres, in the pelvis (as OpenPose derives it);
// - Nose, eyes, ears on the head mesh's face (body_mesh.cc head_mesh): the nose tip three fifths
//   of the head length below the vertex on the face's front; the eyes at the eyeballs' front,
//   half way between vertex and chin (0.47 of the head length below the vertex), 32 mm either side
//   of the midline (interpupillary distance 63 mm); the ears at the ear canals, on the head's
//   sides at its widest level (0.50 below the vertex), over the head's centre fore and aft;
// - BigToe: the toe joint (the tip of the longest toe, which the foot mesh ends in); SmallToe:
//   the tip of the fifth toe, 87 % of the foot's length from the heel on the oblique toe line,
//   on the lateral side; Heel: the heel joint (the back of the heel, one heel-ball radius above
//   the sole).
// Each landmark also says which part labels count as "its surface" and how deep it may lie below
// the surface that shows it (joint centres sit inside limbs), for the occlusion test of the
// keypoint detector.

#include <array>
#include <cstdint>
#include <string_view>

#include "sim/body/anthropometry.h"
#include "sim/body/skeleton.h"

namespace gaitbench::sim {

enum class Body25 : uint8_t {
  kNose,
  kNeck,
  kRShoulder,
  kRElbow,
  kRWrist,
  kLShoulder,
  kLElbow,
  kLWrist,
  kMidHip,
  kRHip,
  kRKnee,
  kRAnkle,
  kLHip,
  kLKnee,
  kLAnkle,
  kREye,
  kLEye,
  kREar,
  kLEar,
  kLBigToe,
  kLSmallToe,
  kLHeel,
  kRBigToe,
  kRSmallToe,
  kRHeel,
};
inline constexpr int kBody25Count = 25;

// Groups that share a noise level and a miss rate in the keypoint detector.
enum class Body25Group : uint8_t { kHead, kShoulder, kArm, kHip, kKnee, kAnkle, kFoot };
inline constexpr int kBody25GroupCount = 7;

std::string_view body25_name(int k);                // OpenPose's name: "Nose", "LBigToe"
std::string_view body25_group_name(Body25Group g);  // "head", "foot"
Body25Group body25_group(int k);
// The same landmark on the other side (RKnee <-> LKnee); itself for Nose, Neck and MidHip.
int body25_mirror(int k);
// Whether the keypoint belongs to a leg (hip, knee, ankle, toes, heel) or an arm (shoulder, elbow,
// wrist) of one side: what a left/right swap exchanges.
bool body25_is_leg(int k);
bool body25_is_arm(int k);

struct Body25Landmark {
  Segment segment = Segment::kPelvis;             // the segment it is fixed to
  Eigen::Vector3d p_S = Eigen::Vector3d::Zero();  // in that segment's frame, m
  std::array<uint8_t, 2> labels{};                // part labels of its surface (may repeat)
  double depth_m = 0.0;  // how far below the surface that shows it it may lie, m (0: on it)
};
using Body25Landmarks = std::array<Body25Landmark, kBody25Count>;

// The landmarks of one subject (constant over a run).
Body25Landmarks body25_landmarks(const BodyModel& model);
// Their world positions in one pose (no allocation).
void body25_positions(const Body25Landmarks& landmarks, const BodyPose& pose,
                      std::array<Eigen::Vector3d, kBody25Count>& p_W);

}  // namespace gaitbench::sim
