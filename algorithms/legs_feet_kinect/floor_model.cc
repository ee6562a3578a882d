#include "algorithms/legs_feet_kinect/floor_model.h"

#include <algorithm>

namespace gaitbench::algorithms::legs_feet_kinect {

void FloorModel::reset() {
  prepared_ = false;
  frames_seen_ = 0;
}

void FloorModel::prepare(const sim::PinholeCamera& camera, const sim::Pose& X_RC) {
  camera_ = camera;
  X_RC_ = X_RC;
  const int step = params_.grid_step_px;
  grid_w_ = (camera.width + step - 1) / step;
  grid_h_ = (camera.height + step - 1) / step;
  const size_t n = static_cast<size_t>(grid_w_) * static_cast<size_t>(grid_h_);
  ray_R_.resize(n);
  const Eigen::Matrix3d R = X_RC.linear();
  for (int j = 0; j < grid_h_; ++j) {
    for (int i = 0; i < grid_w_; ++i) {
      ray_R_[static_cast<size_t>(j * grid_w_ + i)] =
          (R * camera.ray(i * step, j * step)).cast<float>();
    }
  }
  min_mm_.assign(n, 0xffff);
  max_mm_.assign(n, 0);
  rollator_.assign(n, 0);
  frames_seen_ = 0;
  prepared_ = true;
}

void FloorModel::classify(const sim::DepthImageMm& depth, const sim::PinholeCamera& camera,
                          const sim::Pose& X_RC, PointGrid& grid) {
  const bool same_rig = prepared_ && camera.width == camera_.width &&
                        camera.height == camera_.height && camera.fx == camera_.fx &&
                        camera.fy == camera_.fy && camera.cx == camera_.cx &&
                        camera.cy == camera_.cy && X_RC.isApprox(X_RC_, 1e-12);
  if (!same_rig) prepare(camera, X_RC);
  const int step = params_.grid_step_px;
  grid.width = grid_w_;
  grid.height = grid_h_;
  grid.step = step;
  const size_t n = ray_R_.size();
  grid.p_R.resize(n);
  grid.cls.resize(n);
  const Eigen::Vector3f t = X_RC.translation().cast<float>();
  const float floor = static_cast<float>(params_.floor_margin_m);
  const float top = static_cast<float>(params_.roi_max_height_m);
  const float x_min = static_cast<float>(params_.roi_x_min_m);
  const float x_max = static_cast<float>(params_.roi_x_max_m);
  const float half_w = static_cast<float>(params_.roi_half_width_m);
  const bool learning = frames_seen_ < params_.rollator_mask_frames;
  const uint16_t tol_mm = static_cast<uint16_t>(params_.rollator_static_tol_m * 1000.0 + 0.5);
  for (int j = 0; j < grid_h_; ++j) {
    const uint16_t* row = depth.row(std::min(j * step, depth.height() - 1));
    for (int i = 0; i < grid_w_; ++i) {
      const size_t c = static_cast<size_t>(j * grid_w_ + i);
      const uint16_t z_mm = row[std::min(i * step, depth.width() - 1)];
      if (learning) {
        // A pixel without a reading in any learning frame is never masked.
        if (z_mm == 0) {
          min_mm_[c] = 0;
          max_mm_[c] = 0xffff;
        } else {
          min_mm_[c] = std::min(min_mm_[c], z_mm);
          max_mm_[c] = std::max(max_mm_[c], z_mm);
        }
      }
      if (z_mm == 0) {
        grid.cls[c] = CellClass::kNone;
        continue;
      }
      const Eigen::Vector3f p = t + ray_R_[c] * (static_cast<float>(z_mm) * 1e-3f);
      grid.p_R[c] = p;
      if (p.z() < floor) {
        grid.cls[c] = CellClass::kGround;
      } else if (p.z() > top || p.x() < x_min || p.x() > x_max || std::abs(p.y()) > half_w) {
        grid.cls[c] = CellClass::kNone;
      } else if (rollator_[c] != 0) {
        grid.cls[c] = CellClass::kRollator;
      } else {
        grid.cls[c] = CellClass::kOmega;
      }
    }
  }
  if (learning) {
    ++frames_seen_;
    // From the third frame on, cells that stayed put are the rollator (ground excepted).
    if (frames_seen_ >= 3) {
      for (size_t c = 0; c < n; ++c) {
        const bool still = max_mm_[c] >= min_mm_[c] && max_mm_[c] - min_mm_[c] <= tol_mm;
        rollator_[c] = (still && grid.cls[c] != CellClass::kGround) ? 1 : 0;
        if (rollator_[c] != 0 && grid.cls[c] == CellClass::kOmega)
          grid.cls[c] = CellClass::kRollator;
      }
    }
  }
}

int FloorModel::rollator_cells() const {
  return static_cast<int>(std::count(rollator_.begin(), rollator_.end(), uint8_t{1}));
}

}  // namespace gaitbench::algorithms::legs_feet_kinect
