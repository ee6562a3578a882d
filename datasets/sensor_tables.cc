#include "datasets/sensor_tables.h"

#include <Eigen/Geometry>

namespace gaitbench::datasets {

std::vector<std::string> frames_header() {
  std::vector<std::string> header{"frame", "t_s", "file"};
  for (int j = 0; j < sim::kJointCount; ++j) {
    const std::string name(sim::joint_name(static_cast<sim::Joint>(j)));
    for (const char* axis : {"_x", "_y", "_z"}) header.push_back(name + axis);
  }
  for (int j = 0; j < sim::kJointCount; ++j) {
    header.push_back(std::string(sim::joint_name(static_cast<sim::Joint>(j))) + "_vis");
  }
  return header;
}

void write_frames_row(CsvFile& csv, int64_t frame, const std::string& t_s, const std::string& file,
                      const std::array<Eigen::Vector3d, sim::kJointCount>& p_RJ,
                      const std::array<bool, sim::kJointCount>& visible) {
  csv.integer(frame).text(t_s).text(file);
  for (const Eigen::Vector3d& p : p_RJ) {
    for (int a = 0; a < 3; ++a) csv.number(p[a], kPositionDecimals);
  }
  for (const bool v : visible) csv.integer(v ? 1 : 0);
  csv.end_row();
}

nlohmann::ordered_json pose_json(const sim::Pose& X) {
  const Eigen::Quaterniond q(X.linear());
  const Eigen::Vector3d& t = X.translation();
  return {{"xyz_m", {t.x(), t.y(), t.z()}}, {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

}  // namespace gaitbench::datasets
