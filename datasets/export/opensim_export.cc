#include "datasets/export/opensim_export.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "datasets/dataset_reader.h"
#include "datasets/export/rotation_angles.h"
#include "datasets/file_util.h"
#include "sim/core/errors.h"
#include "sim/core/units.h"

namespace gaitbench::datasets {
namespace {

// gait2392's coordinates, in the model's order.
constexpr const char* kCoordinates[] = {
    "pelvis_tilt",      "pelvis_list",    "pelvis_rotation",  "pelvis_tx",
    "pelvis_ty",        "pelvis_tz",      "hip_flexion_r",    "hip_adduction_r",
    "hip_rotation_r",   "knee_angle_r",   "ankle_angle_r",    "subtalar_angle_r",
    "mtp_angle_r",      "hip_flexion_l",  "hip_adduction_l",  "hip_rotation_l",
    "knee_angle_l",     "ankle_angle_l",  "subtalar_angle_l", "mtp_angle_l",
    "lumbar_extension", "lumbar_bending", "lumbar_rotation"};
constexpr size_t kCoordinateCount = sizeof(kCoordinates) / sizeof(kCoordinates[0]);

double angle(const sim::JointAngles& a, const char* name) {
  return a[static_cast<size_t>(sim::angle_index(name))];
}

// gaitbench's order for pelvis and trunk: R = Rz(rotation) Rx(obliquity / lateral) Ry(tilt /
// flexion), in its own axes (sim/motion/joint_angles.h).
Eigen::Matrix3d zxy_rotation(double z, double x, double y) {
  return (Eigen::AngleAxisd(z, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(x, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(y, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

// "\t<value>" with `decimals` decimals.
void append(std::string& s, double value, int decimals) {
  char text[48];
  std::snprintf(text, sizeof(text), "\t%.*f", decimals, value);
  s += text;
}

std::string trc(const DatasetReader& reader, const GroundTruth& gt, const std::string& name) {
  const Eigen::Matrix3d P = opensim_axes();
  const double rate = reader.scene().gt_rate_hz;
  const int markers = sim::kJointCount + 1;
  std::string s = "PathFileType\t4\t(X/Y/Z)\t" + name + "\n";
  s += "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
       "OrigNumFrames\n";
  char line[256];
  std::snprintf(line, sizeof(line), "%.2f\t%.2f\t%zu\t%d\tmm\t%.2f\t1\t%zu\n", rate, rate,
                gt.size(), markers, rate, gt.size());
  s += line;
  s += "Frame#\tTime";
  for (int j = 0; j < markers; ++j) {
    s += '\t';
    s += j < sim::kJointCount ? std::string(sim::joint_name(static_cast<sim::Joint>(j))) : "com";
    s += "\t\t";
  }
  s += "\n\t";
  for (int j = 1; j <= markers; ++j) {
    const std::string n = std::to_string(j);
    s += "\tX" + n + "\tY" + n + "\tZ" + n;
  }
  s += "\n\n";
  for (size_t r = 0; r < gt.size(); ++r) {
    s += std::to_string(r + 1);
    s += '\t';
    s += gt.t[r].str();
    for (int j = 0; j < markers; ++j) {
      const Eigen::Vector3d p =
          P * (j < sim::kJointCount ? gt.p_WJ[r][static_cast<size_t>(j)] : gt.p_WCom[r]) * 1000.0;
      for (int a = 0; a < 3; ++a) append(s, p[a], 3);
    }
    s += '\n';
  }
  return s;
}

std::string mot(const GroundTruth& gt, const std::string& name) {
  const Eigen::Matrix3d P = opensim_axes();
  std::string s = name + "\nversion=1\nnRows=" + std::to_string(gt.size()) +
                  "\nnColumns=" + std::to_string(kCoordinateCount + 1) +
                  "\ninDegrees=yes\nendheader\ntime";
  for (const char* c : kCoordinates) s += std::string("\t") + c;
  s += '\n';
  Eigen::Vector3d previous_pelvis = Eigen::Vector3d::Zero();
  for (size_t r = 0; r < gt.size(); ++r) {
    const sim::JointAngles& a = gt.angles[r];
    const Eigen::Matrix3d R_RP = zxy_rotation(
        angle(a, "pelvis_rotation"), angle(a, "pelvis_obliquity"), angle(a, "pelvis_tilt"));
    const Eigen::Matrix3d R_RT = zxy_rotation(angle(a, "trunk_rotation"), angle(a, "trunk_lateral"),
                                              angle(a, "trunk_flexion"));
    const Eigen::Matrix3d R_WP = gt.X_WR[r].linear() * R_RP;
    Eigen::Vector3d pelvis = euler_zxy(P * R_WP * P.transpose());
    if (r > 0) {
      for (int k = 0; k < 3; ++k) pelvis[k] = unwrap_angle(pelvis[k], previous_pelvis[k]);
    }
    previous_pelvis = pelvis;
    const Eigen::Vector3d lumbar = euler_zxy(P * (R_RP.transpose() * R_RT) * P.transpose());
    const Eigen::Vector3d t = P * gt.p_WJ[r][static_cast<size_t>(sim::index(sim::Joint::kPelvis))];
    const double values[kCoordinateCount] = {sim::rad_to_deg(pelvis.x()),
                                             sim::rad_to_deg(pelvis.y()),
                                             sim::rad_to_deg(pelvis.z()),
                                             t.x(),
                                             t.y(),
                                             t.z(),
                                             sim::rad_to_deg(angle(a, "hip_flexion_r")),
                                             sim::rad_to_deg(angle(a, "hip_adduction_r")),
                                             sim::rad_to_deg(angle(a, "hip_rotation_r")),
                                             -sim::rad_to_deg(angle(a, "knee_flexion_r")),
                                             sim::rad_to_deg(angle(a, "ankle_dorsiflexion_r")),
                                             0.0,
                                             0.0,
                                             sim::rad_to_deg(angle(a, "hip_flexion_l")),
                                             sim::rad_to_deg(angle(a, "hip_adduction_l")),
                                             sim::rad_to_deg(angle(a, "hip_rotation_l")),
                                             -sim::rad_to_deg(angle(a, "knee_flexion_l")),
                                             sim::rad_to_deg(angle(a, "ankle_dorsiflexion_l")),
                                             0.0,
                                             0.0,
                                             sim::rad_to_deg(lumbar.x()),
                                             sim::rad_to_deg(lumbar.y()),
                                             sim::rad_to_deg(lumbar.z())};
    s += gt.t[r].str();
    for (const double v : values) append(s, v, 6);
    s += '\n';
  }
  return s;
}

}  // namespace

void export_opensim(const DatasetReader& reader, const std::filesystem::path& out,
                    const ExportOptions& options, ExportSummary& summary) {
  if (!reader.has_subject()) {
    throw sim::InputError(reader.dir().string() +
                          ": no subject in this dataset; --to trc "
                          "exports the subject's markers and coordinates");
  }
  const GroundTruth gt = reader.read_ground_truth();
  const std::string trc_name = reader.name() + ".trc";
  const std::string mot_name = reader.name() + ".mot";
  write_file_atomic(out / trc_name, trc(reader, gt, trc_name));
  write_file_atomic(out / mot_name, mot(gt, mot_name));
  for (const std::string& n : {trc_name, mot_name}) {
    export_detail::count_file(summary, out / n);
    summary.files.push_back(n);
  }
  summary.items = static_cast<int64_t>(gt.size());
  export_detail::progress(options, summary.items, summary.items);
}

}  // namespace gaitbench::datasets
