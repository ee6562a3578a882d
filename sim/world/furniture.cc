#include "sim/world/furniture.h"

#include "sim/core/mesh.h"
#include "sim/core/part_labels.h"

namespace gaitbench::sim {
namespace {

Pose offset(const Pose& X_WF, double x, double y, double z) {
  return X_WF * Pose(Eigen::Translation3d(x, y, z));
}

}  // namespace

std::vector<FurnitureBox> furniture_boxes(const std::optional<TableParams>& table,
                                          const std::optional<ChairParams>& chair) {
  std::vector<FurnitureBox> out;
  const double leg = kFurnitureLegSize;
  if (table) {
    const TableParams& t = *table;
    // The top, as physics_world.cc builds it.
    out.push_back({"table_top",
                   offset(t.X_WT, 0, 0, t.height_m - 0.5 * t.top_thickness_m),
                   {t.top_length_m, t.top_width_m, t.top_thickness_m},
                   label::kTable,
                   true});
    const double h = t.height_m - t.top_thickness_m;
    for (int i = 0; i < 4; ++i) {
      const double x = (i < 2 ? -1 : 1) * (0.5 * t.top_length_m - 0.5 * leg - 0.02);
      const double y = (i % 2 == 0 ? -1 : 1) * (0.5 * t.top_width_m - 0.5 * leg - 0.02);
      out.push_back({"table_leg_" + std::to_string(i),
                     offset(t.X_WT, x, y, 0.5 * h),
                     {leg, leg, h},
                     label::kTable,
                     false});
    }
  }
  if (chair) {
    const ChairParams& c = *chair;
    out.push_back({"chair_seat",
                   offset(c.X_WC, 0, 0, c.seat_height_m - 0.5 * c.seat_thickness_m),
                   {c.seat_depth_m, c.seat_width_m, c.seat_thickness_m},
                   label::kChair,
                   true});
    if (c.backrest_height_m > 0.0) {
      out.push_back({"chair_backrest",
                     offset(c.X_WC, -0.5 * c.seat_depth_m + 0.5 * c.backrest_thickness_m, 0,
                            c.seat_height_m + 0.5 * c.backrest_height_m),
                     {c.backrest_thickness_m, c.seat_width_m, c.backrest_height_m},
                     label::kChair,
                     true});
    }
    const double h = c.seat_height_m - c.seat_thickness_m;
    for (int i = 0; i < 4; ++i) {
      const double x = (i < 2 ? -1 : 1) * (0.5 * c.seat_depth_m - 0.5 * leg);
      const double y = (i % 2 == 0 ? -1 : 1) * (0.5 * c.seat_width_m - 0.5 * leg);
      out.push_back({"chair_leg_" + std::to_string(i),
                     offset(c.X_WC, x, y, 0.5 * h),
                     {leg, leg, h},
                     label::kChair,
                     false});
    }
  }
  return out;
}

std::vector<SceneObject> furniture_objects(const std::vector<FurnitureBox>& boxes) {
  std::vector<SceneObject> out;
  out.reserve(boxes.size());
  for (const FurnitureBox& b : boxes) {
    out.push_back(
        {b.name, make_box(b.size_m, b.label), Attachment::kWorld, Segment::kPelvis, b.X_WB});
  }
  return out;
}

}  // namespace gaitbench::sim
