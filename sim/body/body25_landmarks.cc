#include "sim/body/body25_landmarks.h"

namespace gaitbench::sim {
namespace {

constexpr std::array<std::string_view, kBody25Count> kNames = {
    "Nose", "Neck",    "RShoulder", "RElbow", "RWrist",  "LShoulder", "LElbow", "LWrist", "MidHip",
    "RHip", "RKnee",   "RAnkle",    "LHip",   "LKnee",   "LAnkle",    "REye",   "LEye",   "REar",
    "LEar", "LBigToe", "LSmallToe", "LHeel",  "RBigToe", "RSmallToe", "RHeel"};

constexpr std::array<std::string_view, kBody25GroupCount> kGroupNames = {
    "head", "shoulder", "arm", "hip", "knee", "ankle", "foot"};

using B = Body25;
using G = Body25Group;

constexpr std::array<G, kBody25Count> kGroups = {
    G::kHead,  G::kShoulder, G::kShoulder, G::kArm,  G::kArm,   G::kShoulder, G::kArm,
    G::kArm,   G::kHip,      G::kHip,      G::kKnee, G::kAnkle, G::kHip,      G::kKnee,
    G::kAnkle, G::kHead,     G::kHead,     G::kHead, G::kHead,  G::kFoot,     G::kFoot,
    G::kFoot,  G::kFoot,     G::kFoot,     G::kFoot};

constexpr std::array<B, kBody25Count> kMirror = {
    B::kNose,   B::kNeck,    B::kLShoulder, B::kLElbow, B::kLWrist, B::kRShoulder, B::kRElbow,
    B::kRWrist, B::kMidHip,  B::kLHip,      B::kLKnee,  B::kLAnkle, B::kRHip,      B::kRKnee,
    B::kRAnkle, B::kLEye,    B::kREye,      B::kLEar,   B::kREar,   B::kRBigToe,   B::kRSmallToe,
    B::kRHeel,  B::kLBigToe, B::kLSmallToe, B::kLHeel};

constexpr size_t at(B k) { return static_cast<size_t>(k); }
constexpr size_t at(Segment s) { return static_cast<size_t>(index(s)); }
constexpr size_t at(Joint j) { return static_cast<size_t>(index(j)); }

}  // namespace

std::string_view body25_name(int k) { return kNames.at(static_cast<size_t>(k)); }
std::string_view body25_group_name(Body25Group g) { return kGroupNames[static_cast<size_t>(g)]; }
Body25Group body25_group(int k) { return kGroups.at(static_cast<size_t>(k)); }
int body25_mirror(int k) { return static_cast<int>(kMirror.at(static_cast<size_t>(k))); }

bool body25_is_leg(int k) {
  const Body25Group g = body25_group(k);
  return k != static_cast<int>(B::kMidHip) &&
         (g == G::kHip || g == G::kKnee || g == G::kAnkle || g == G::kFoot);
}

bool body25_is_arm(int k) {
  const Body25Group g = body25_group(k);
  return k != static_cast<int>(B::kNeck) && (g == G::kShoulder || g == G::kArm);
}

Body25Landmarks body25_landmarks(const BodyModel& m) {
  const SkeletonModel& sk = m.skeleton;
  Body25Landmarks lm{};
  const auto label = [](Segment s) { return segment_label(s); };
  // A skeleton joint: fixed where the skeleton fixes it; its surface is its own segment's and,
  // for a joint at a segment's origin, the parent's that ends there.
  const auto joint = [&](B k, Joint j, double depth_m) {
    const Segment s = joint_segment(j);
    const SegmentTopology& top = segment_topology()[at(s)];
    Body25Landmark& l = lm[at(k)];
    l.segment = s;
    l.p_S = sk.p_SJ[at(j)];
    l.labels = {label(s), top.proximal == j && top.parent >= 0
                              ? label(static_cast<Segment>(top.parent))
                              : label(s)};
    l.depth_m = depth_m;
  };
  const auto fixed = [&](B k, Segment s, const Eigen::Vector3d& p_S, Segment other,
                         double depth_m) {
    lm[at(k)] = {s, p_S, {label(s), label(other)}, depth_m};
  };
  const auto radius = [&](Segment s) -> const SegmentRadii& { return m.radii[at(s)]; };

  // Neck and MidHip: midpoints of the shoulder and hip joint centres, in the torso and pelvis.
  const Eigen::Vector3d neck =
      0.5 * (sk.p_PS[at(Segment::kUpperArmL)] + sk.p_PS[at(Segment::kUpperArmR)]);
  const Eigen::Vector3d mid_hip =
      0.5 * (sk.p_PS[at(Segment::kThighL)] + sk.p_PS[at(Segment::kThighR)]);
  fixed(B::kNeck, Segment::kTorso, neck, Segment::kHead, m.trunk.chest_half_depth);
  // The hip joints lie about mid-depth of the pelvis, which may show them from any side (OpenPose
  // reports both hips from behind and from the side): they may lie its whole depth below.
  const double pelvis_depth = 2.0 * m.trunk.hip_half_depth;
  fixed(B::kMidHip, Segment::kPelvis, mid_hip, Segment::kPelvis, pelvis_depth);

  for (const Side side : {Side::kLeft, Side::kRight}) {
    const bool left = side == Side::kLeft;
    const LimbSegments limb = limb_segments(side);
    // The shoulder joint sits in the shoulder girdle, under the deltoid or the back.
    joint(left ? B::kLShoulder : B::kRShoulder, left ? Joint::kShoulderL : Joint::kShoulderR,
          m.trunk.chest_half_depth);
    joint(left ? B::kLElbow : B::kRElbow, left ? Joint::kElbowL : Joint::kElbowR,
          radius(limb.upper_arm).distal);
    joint(left ? B::kLWrist : B::kRWrist, left ? Joint::kWristL : Joint::kWristR,
          radius(limb.forearm).distal);
    joint(left ? B::kLHip : B::kRHip, left ? Joint::kHipL : Joint::kHipR, pelvis_depth);
    joint(left ? B::kLKnee : B::kRKnee, left ? Joint::kKneeL : Joint::kKneeR,
          radius(limb.thigh).distal);
    joint(left ? B::kLAnkle : B::kRAnkle, left ? Joint::kAnkleL : Joint::kAnkleR,
          radius(limb.shank).distal);
    // Foot points lie on the foot's surface.
    joint(left ? B::kLBigToe : B::kRBigToe, left ? Joint::kToeL : Joint::kToeR, 0.0);
    joint(left ? B::kLHeel : B::kRHeel, left ? Joint::kHeelL : Joint::kHeelR, 0.0);
    const double lateral = left ? 1.0 : -1.0;  // the left foot's lateral side is +y
    const Eigen::Vector3d small_toe(-m.heel_back_m + 0.87 * m.foot_length_m,
                                    lateral * 0.38 * m.foot_width_m,
                                    -m.ankle_height_m + radius(limb.foot).distal);
    fixed(left ? B::kLSmallToe : B::kRSmallToe, limb.foot, small_toe, limb.foot, 0.0);
  }

  // Face landmarks in the head frame (origin C7; x scaled like the head mesh's breadth and depth,
  // z by its length: body_mesh.cc head_mesh, reference head 0.095 m equivalent radius).
  const double head_len = 2.0 * sk.p_SJ[at(Joint::kHead)].z();
  const double s = radius(Segment::kHead).proximal / 0.095;
  const auto head_point = [&](double x, double y, double below_vertex) {
    return Eigen::Vector3d(x * s, y * s, head_len * (1.0 - below_vertex));
  };
  const Segment head = Segment::kHead;
  fixed(B::kNose, head, head_point(0.118, 0.0, 0.60), head, 0.0);
  fixed(B::kLEye, head, head_point(0.098, 0.032, 0.47), head, 0.0);
  fixed(B::kREye, head, head_point(0.098, -0.032, 0.47), head, 0.0);
  fixed(B::kLEar, head, head_point(0.016, 0.074, 0.50), head, 0.0);
  fixed(B::kREar, head, head_point(0.016, -0.074, 0.50), head, 0.0);
  return lm;
}

void body25_positions(const Body25Landmarks& landmarks, const BodyPose& pose,
                      std::array<Eigen::Vector3d, kBody25Count>& p_W) {
  for (size_t k = 0; k < landmarks.size(); ++k) {
    p_W[k] = pose.segment(landmarks[k].segment) * landmarks[k].p_S;
  }
}

}  // namespace gaitbench::sim
