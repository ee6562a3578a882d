#include "algorithms/legs_feet_kinect/region_growing.h"

#include <cmath>

namespace gaitbench::algorithms::legs_feet_kinect {

void RegionGrower::start_frame(const PointGrid& grid) {
  const size_t n = static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height);
  owner_.assign(n, -1);
  if (mark_.size() != n) {
    mark_.assign(n, 0);
    stamp_ = 0;
  }
}

void RegionGrower::claim(const PointGrid& grid, const std::vector<int>& cells, int id,
                         std::vector<Eigen::Vector3f>& points) {
  points.clear();
  for (int c : cells) {
    owner_[static_cast<size_t>(c)] = static_cast<int8_t>(id);
    points.push_back(grid.p_R[static_cast<size_t>(c)]);
  }
}

void RegionGrower::prepare_offsets(const PointGrid& grid, double neighbourhood_px) {
  if (offsets_for_px_ == neighbourhood_px && offsets_for_step_ == grid.step) return;
  offsets_di_.clear();
  offsets_dj_.clear();
  const double r = neighbourhood_px / grid.step;  // ||n - m|| <= s, in cells
  const int ri = static_cast<int>(std::floor(r));
  for (int dj = -ri; dj <= ri; ++dj) {
    for (int di = -ri; di <= ri; ++di) {
      if ((di == 0 && dj == 0) || di * di + dj * dj > r * r) continue;
      offsets_di_.push_back(di);
      offsets_dj_.push_back(dj);
    }
  }
  offsets_for_px_ = neighbourhood_px;
  offsets_for_step_ = grid.step;
}

template <typename Dist>
void RegionGrower::candidates(const PointGrid& grid, const GrowOptions& opt, Dist dist) {
  new_cells_.clear();
  ++stamp_;
  if (stamp_ == 0) {  // wrapped: clear the marks once
    std::fill(mark_.begin(), mark_.end(), 0u);
    stamp_ = 1;
  }
  const size_t count = offsets_di_.size();
  for (int f : frontier_) {
    const int i = f % grid.width, j = f / grid.width;
    for (size_t k = 0; k < count; ++k) {
      const int ii = i + offsets_di_[k], jj = j + offsets_dj_[k];
      if (ii < 0 || jj < 0 || ii >= grid.width || jj >= grid.height) continue;
      const size_t q = static_cast<size_t>(jj * grid.width + ii);
      if (mark_[q] == stamp_ || owner_[q] >= 0 || grid.cls[q] != CellClass::kOmega) continue;
      mark_[q] = stamp_;
      if (dist(grid.p_R[q].template cast<double>()) <= opt.point_tol_m) {
        new_cells_.push_back(static_cast<int>(q));
      }
    }
  }
}

GrowResult RegionGrower::grow_cylinder(const PointGrid& grid, int id, const GrowOptions& opt,
                                       std::vector<int>& cells,
                                       std::vector<Eigen::Vector3f>& points, Cylinder& model) {
  prepare_offsets(grid, opt.neighbourhood_px);
  GrowResult res;
  frontier_ = cells;
  for (int it = 0; it < opt.max_iterations; ++it) {
    candidates(grid, opt, [&model](const Eigen::Vector3d& p) { return model.distance(p); });
    if (new_cells_.empty()) break;
    const size_t old = points.size();
    for (int c : new_cells_) points.push_back(grid.p_R[static_cast<size_t>(c)]);
    Cylinder trial = model;
    const CylinderFitSummary s = fit_cylinder(points, trial, opt.lm_iterations);
    if (s.mean_dist > opt.model_tol_m) {
      points.resize(old);
      res.stopped_by_model = true;
      break;
    }
    model = trial;
    res.mean_dist = s.mean_dist;
    ++res.iterations;
    for (int c : new_cells_) {
      owner_[static_cast<size_t>(c)] = static_cast<int8_t>(id);
      cells.push_back(c);
    }
    frontier_.swap(new_cells_);
  }
  return res;
}

GrowResult RegionGrower::grow_plane(const PointGrid& grid, int id, const GrowOptions& opt,
                                    std::vector<int>& cells, std::vector<Eigen::Vector3f>& points,
                                    Plane& model) {
  prepare_offsets(grid, opt.neighbourhood_px);
  GrowResult res;
  PlaneAccumulator acc;
  acc.add(points);
  frontier_ = cells;
  for (int it = 0; it < opt.max_iterations; ++it) {
    candidates(grid, opt, [&model](const Eigen::Vector3d& p) { return model.distance(p); });
    if (new_cells_.empty()) break;
    PlaneAccumulator trial_acc = acc;
    const size_t old = points.size();
    for (int c : new_cells_) {
      points.push_back(grid.p_R[static_cast<size_t>(c)]);
      trial_acc.add(points.back());
    }
    const Plane trial = trial_acc.fit();
    const double mu = mean_distance(points, trial);
    if (mu > opt.model_tol_m) {
      points.resize(old);
      res.stopped_by_model = true;
      break;
    }
    model = trial;
    acc = trial_acc;
    res.mean_dist = mu;
    ++res.iterations;
    for (int c : new_cells_) {
      owner_[static_cast<size_t>(c)] = static_cast<int8_t>(id);
      cells.push_back(c);
    }
    frontier_.swap(new_cells_);
  }
  return res;
}

}  // namespace gaitbench::algorithms::legs_feet_kinect
