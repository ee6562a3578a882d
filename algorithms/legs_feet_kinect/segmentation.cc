#include "algorithms/legs_feet_kinect/segmentation.h"

#include <algorithm>
#include <limits>

namespace gaitbench::algorithms::legs_feet_kinect {

void Segmenter::segment(const PointGrid& grid, std::array<MemberSeeds, 2>& seeds) {
  for (MemberSeeds& s : seeds) {
    s.found = false;
    s.leg.clear();
    s.foot.clear();
    s.foot_from_bottom = false;
    s.mean_y = 0;
  }
  const int n = grid.width * grid.height;
  comp_.assign(static_cast<size_t>(n), -1);
  cells_.clear();
  comp_begin_.clear();
  comp_y_.clear();
  const float jump2 = static_cast<float>(params_.connect_jump_m * params_.connect_jump_m);
  int id = 0;
  for (int start = 0; start < n; ++start) {
    if (grid.cls[static_cast<size_t>(start)] != CellClass::kOmega ||
        comp_[static_cast<size_t>(start)] >= 0)
      continue;
    comp_begin_.push_back(static_cast<int>(cells_.size()));
    stack_.clear();
    stack_.push_back(start);
    comp_[static_cast<size_t>(start)] = id;
    double sum_y = 0;
    while (!stack_.empty()) {
      const int c = stack_.back();
      stack_.pop_back();
      cells_.push_back(c);
      const Eigen::Vector3f& p = grid.p_R[static_cast<size_t>(c)];
      sum_y += static_cast<double>(p.y());
      const int i = c % grid.width, j = c / grid.width;
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int ii = i + di, jj = j + dj;
          if ((di == 0 && dj == 0) || ii < 0 || jj < 0 || ii >= grid.width || jj >= grid.height)
            continue;
          const size_t q = static_cast<size_t>(jj * grid.width + ii);
          if (grid.cls[q] != CellClass::kOmega || comp_[q] >= 0) continue;
          if ((grid.p_R[q] - p).squaredNorm() > jump2) continue;
          comp_[q] = id;
          stack_.push_back(static_cast<int>(q));
        }
      }
    }
    const int size = static_cast<int>(cells_.size()) - comp_begin_.back();
    comp_y_.push_back(sum_y / size);
    ++id;
  }
  comp_begin_.push_back(static_cast<int>(cells_.size()));
  // The two largest sets above the noise size.
  int best[2] = {-1, -1};
  auto size_of = [&](int k) {
    return comp_begin_[static_cast<size_t>(k) + 1] - comp_begin_[static_cast<size_t>(k)];
  };
  for (int k = 0; k < id; ++k) {
    if (size_of(k) < params_.min_member_cells) continue;
    if (best[0] < 0 || size_of(k) > size_of(best[0])) {
      best[1] = best[0];
      best[0] = k;
    } else if (best[1] < 0 || size_of(k) > size_of(best[1])) {
      best[1] = k;
    }
  }
  if (best[0] < 0) return;
  // Left is +y in the rollator frame. A single set is the side its mean says.
  int side_of[2] = {-1, -1};
  if (best[1] < 0) {
    side_of[0] = comp_y_[static_cast<size_t>(best[0])] >= 0 ? kLeft : kRight;
  } else {
    const bool first_left =
        comp_y_[static_cast<size_t>(best[0])] >= comp_y_[static_cast<size_t>(best[1])];
    side_of[0] = first_left ? kLeft : kRight;
    side_of[1] = first_left ? kRight : kLeft;
  }
  const float foot_top = static_cast<float>(params_.foot_seed_max_height_m);
  const float leg_low = static_cast<float>(params_.leg_seed_min_height_m);
  const float leg_top = static_cast<float>(params_.leg_seed_max_height_m);
  for (int b = 0; b < 2; ++b) {
    if (best[b] < 0) continue;
    MemberSeeds& s = seeds[static_cast<size_t>(side_of[b])];
    s.found = true;
    s.mean_y = comp_y_[static_cast<size_t>(best[b])];
    const int k0 = comp_begin_[static_cast<size_t>(best[b])];
    const int k1 = comp_begin_[static_cast<size_t>(best[b]) + 1];
    float bottom = std::numeric_limits<float>::max();
    for (int k = k0; k < k1; ++k) {
      const int c = cells_[static_cast<size_t>(k)];
      const float z = grid.p_R[static_cast<size_t>(c)].z();
      bottom = std::min(bottom, z);
      if (z < foot_top) {
        s.foot.push_back(c);
      } else if (z >= leg_low && z < leg_top) {
        s.leg.push_back(c);
      }
    }
    // A foot lifted clear of the foot band (toe down in swing): its lowest cells are the foot.
    if (params_.foot_seed_band_m > 0 && static_cast<int>(s.foot.size()) < params_.min_foot_cells) {
      const float top = std::min(bottom + static_cast<float>(params_.foot_seed_band_m), leg_low);
      s.foot.clear();
      s.foot_from_bottom = true;
      for (int k = k0; k < k1; ++k) {
        const int c = cells_[static_cast<size_t>(k)];
        if (grid.p_R[static_cast<size_t>(c)].z() < top) s.foot.push_back(c);
      }
    }
  }
}

}  // namespace gaitbench::algorithms::legs_feet_kinect
