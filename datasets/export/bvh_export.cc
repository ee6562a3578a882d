#include "datasets/export/bvh_export.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "datasets/dataset_reader.h"
#include "datasets/export/rotation_angles.h"
#include "datasets/file_util.h"
#include "sim/core/errors.h"
#include "sim/core/units.h"
#include "sim/scene/simulator.h"

namespace gaitbench::datasets {
namespace {

using sim::Joint;
using sim::Segment;

// One BVH joint: its parent in the hierarchy and the segment it starts (turns with), if any.
struct BvhJoint {
  Joint joint;
  int parent;   // index in kHierarchy, -1 for the root
  int segment;  // the segment it starts, -1 for a point inside its parent's segment
};

constexpr int seg(Segment s) { return sim::index(s); }

// Depth-first, parents before children, as the file lists them.
constexpr std::array<BvhJoint, sim::kJointCount> kHierarchy = {{
    {Joint::kPelvis, -1, seg(Segment::kPelvis)},       // 0
    {Joint::kSpine, 0, seg(Segment::kTorso)},          // 1
    {Joint::kThorax, 1, -1},                           // 2
    {Joint::kNeck, 2, seg(Segment::kHead)},            // 3
    {Joint::kHead, 3, -1},                             // 4
    {Joint::kShoulderL, 2, seg(Segment::kUpperArmL)},  // 5
    {Joint::kElbowL, 5, seg(Segment::kForearmL)},      // 6
    {Joint::kWristL, 6, seg(Segment::kHandL)},         // 7
    {Joint::kHandL, 7, -1},                            // 8
    {Joint::kShoulderR, 2, seg(Segment::kUpperArmR)},  // 9
    {Joint::kElbowR, 9, seg(Segment::kForearmR)},      // 10
    {Joint::kWristR, 10, seg(Segment::kHandR)},        // 11
    {Joint::kHandR, 11, -1},                           // 12
    {Joint::kHipL, 0, seg(Segment::kThighL)},          // 13
    {Joint::kKneeL, 13, seg(Segment::kShankL)},        // 14
    {Joint::kAnkleL, 14, seg(Segment::kFootL)},        // 15
    {Joint::kHeelL, 15, -1},                           // 16
    {Joint::kToeL, 15, -1},                            // 17
    {Joint::kHipR, 0, seg(Segment::kThighR)},          // 18
    {Joint::kKneeR, 18, seg(Segment::kShankR)},        // 19
    {Joint::kAnkleR, 19, seg(Segment::kFootR)},        // 20
    {Joint::kHeelR, 20, -1},                           // 21
    {Joint::kToeR, 20, -1},                            // 22
}};

constexpr double kCentimetres = 100.0;
constexpr double kMaxMismatchM = 1e-3;  // FK against joints.csv (which rounds to 1 um)

// The segment whose frame a BVH joint's frame is (turned with) and where the joint sits in it.
int frame_segment(size_t i) {
  return kHierarchy[i].segment >= 0 ? kHierarchy[i].segment
                                    : sim::index(sim::joint_segment(kHierarchy[i].joint));
}

Eigen::Vector3d position_in_frame_segment(const sim::SkeletonModel& model, size_t i) {
  return kHierarchy[i].segment >= 0
             ? Eigen::Vector3d::Zero()
             : model.p_SJ[static_cast<size_t>(sim::index(kHierarchy[i].joint))];
}

// The joint's offset from its BVH parent, in the parent's frame (gaitbench axes, metres).
Eigen::Vector3d offset(const sim::SkeletonModel& model, size_t i) {
  const int parent = kHierarchy[i].parent;
  if (parent < 0) return Eigen::Vector3d::Zero();
  const auto p = static_cast<size_t>(parent);
  const Eigen::Vector3d in_parent_segment =
      kHierarchy[i].segment >= 0 ? model.p_PS[static_cast<size_t>(kHierarchy[i].segment)]
                                 : model.p_SJ[static_cast<size_t>(sim::index(kHierarchy[i].joint))];
  return in_parent_segment - position_in_frame_segment(model, p);
}

bool is_leaf(size_t i) {
  for (const BvhJoint& j : kHierarchy) {
    if (j.parent == static_cast<int>(i)) return false;
  }
  return true;
}

// " a b c" with 4 decimals (the first value without the space when `first`).
void append3(std::string& s, double a, double b, double c, bool first = false) {
  char text[128];
  std::snprintf(text, sizeof(text), " %.4f %.4f %.4f", a, b, c);
  s += first ? text + 1 : text;
}

void write_joint(const sim::SkeletonModel& model, const Eigen::Matrix3d& P, size_t i, int depth,
                 std::string& s) {
  const std::string indent(static_cast<size_t>(depth), '\t');
  const std::string name(sim::joint_name(kHierarchy[i].joint));
  s += indent + (kHierarchy[i].parent < 0 ? "ROOT " : "JOINT ") + name + "\n" + indent + "{\n";
  const Eigen::Vector3d o = P * offset(model, i) * kCentimetres;
  s += indent + "\tOFFSET";
  append3(s, o.x(), o.y(), o.z());
  s += "\n";
  s += indent + (kHierarchy[i].parent < 0
                     ? "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                     : "\tCHANNELS 3 Zrotation Xrotation Yrotation\n");
  if (is_leaf(i)) {
    s += indent + "\tEnd Site\n" + indent + "\t{\n" + indent + "\t\tOFFSET 0.0000 0.0000 0.0000\n" +
         indent + "\t}\n";
  }
  for (size_t c = 0; c < kHierarchy.size(); ++c) {
    if (kHierarchy[c].parent == static_cast<int>(i)) write_joint(model, P, c, depth + 1, s);
  }
  s += indent + "}\n";
}

}  // namespace

void export_bvh(const DatasetReader& reader, const std::filesystem::path& out,
                const ExportOptions& options, ExportSummary& summary) {
  if (!reader.has_subject()) {
    throw sim::InputError(reader.dir().string() +
                          ": no subject in this dataset; --to bvh "
                          "exports the subject's motion");
  }
  const GroundTruth gt = reader.read_ground_truth();
  const sim::Simulator simulator(reader.scene());
  const sim::SkeletonModel& model = simulator.body_model()->skeleton;
  const Eigen::Matrix3d P = bvh_axes();

  std::string text = "HIERARCHY\n";
  write_joint(model, P, 0, 0, text);
  char line[128];
  std::snprintf(line, sizeof(line), "MOTION\nFrames: %zu\nFrame Time: %.9f\n", gt.size(),
                1.0 / reader.scene().gt_rate_hz);
  text += line;

  sim::MotionState state;
  std::array<Eigen::Vector3d, sim::kJointCount> previous;  // last frame's angles, for unwrapping
  for (size_t r = 0; r < gt.size(); ++r) {
    simulator.motion_at(gt.t[r], state);
    for (size_t j = 0; j < static_cast<size_t>(sim::kJointCount); ++j) {
      const double miss = (state.body.p_WJ[j] - gt.p_WJ[r][j]).norm();
      if (!(miss <= kMaxMismatchM)) {
        throw sim::InputError(reader.dir().string() + "/gt/joints.csv: " +
                              std::string(sim::joint_name(static_cast<Joint>(j))) + " at t = " +
                              gt.t[r].str() + " s is " + std::to_string(miss * 1000.0) +
                              " mm from this build's motion for scene.yaml; the dataset was "
                              "made by another version, regenerate it to export BVH");
      }
    }
    const sim::Pose& X_WP = state.body.X_WS[static_cast<size_t>(seg(Segment::kPelvis))];
    const Eigen::Vector3d root = P * X_WP.translation() * kCentimetres;
    append3(text, root.x(), root.y(), root.z(), /*first=*/true);
    for (size_t i = 0; i < kHierarchy.size(); ++i) {
      Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
      if (kHierarchy[i].segment >= 0) {
        const sim::Pose& X_WS = state.body.X_WS[static_cast<size_t>(kHierarchy[i].segment)];
        R = kHierarchy[i].parent < 0
                ? X_WS.linear()
                : Eigen::Matrix3d(state.body
                                      .X_WS[static_cast<size_t>(
                                          frame_segment(static_cast<size_t>(kHierarchy[i].parent)))]
                                      .linear()
                                      .transpose() *
                                  X_WS.linear());
      }
      Eigen::Vector3d zxy = euler_zxy(P * R * P.transpose());
      if (r > 0) {
        for (int a = 0; a < 3; ++a) zxy[a] = unwrap_angle(zxy[a], previous[i][a]);
      }
      previous[i] = zxy;
      append3(text, sim::rad_to_deg(zxy.x()), sim::rad_to_deg(zxy.y()), sim::rad_to_deg(zxy.z()));
    }
    text += '\n';
    ++summary.items;
    export_detail::progress(options, static_cast<int64_t>(r + 1), static_cast<int64_t>(gt.size()));
  }
  const std::string name = reader.name() + ".bvh";
  write_file_atomic(out / name, text);
  export_detail::count_file(summary, out / name);
  summary.files.push_back(name);
}

}  // namespace gaitbench::datasets
