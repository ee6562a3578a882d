#pragma once
// III-B.1 of seed 000: region growing in the depth image (on the grid cells, not on a point
// cloud). From a member's set M and its model p: the neighbours N of M within s pixels (eq. 1),
// kept when in Omega and within s_pts of the model (eq. 2); the model refitted on M u N' (eq. 3)
// and accepted while the mean distance mu stays below s_mod (eq. 4-6). Cells belong to one member
// at most (an owner image shared by the four members of a frame).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "algorithms/legs_feet_kinect/cylinder_fit.h"
#include "algorithms/legs_feet_kinect/floor_model.h"
#include "algorithms/legs_feet_kinect/plane_fit.h"

namespace gaitbench::algorithms::legs_feet_kinect {

struct GrowOptions {
  double neighbourhood_px = 8.0;  // s of eq. 1
  double point_tol_m = 0.015;     // s_pts of eq. 2
  double model_tol_m = 0.008;     // s_mod of eq. 4
  int max_iterations = 30;
  int lm_iterations = 4;  // cylinder only: LM iterations per refit
};

struct GrowResult {
  int iterations = 0;             // growing steps accepted
  bool stopped_by_model = false;  // ended because mu > s_mod (else: no new candidates / bound)
  double mean_dist = 0;           // mu of the returned set
};

class RegionGrower {
 public:
  // Sizes the owner image for a grid and frees every cell.
  void start_frame(const PointGrid& grid);
  // Claims the seed cells for member `id` (0..7) and copies their points into `points`.
  void claim(const PointGrid& grid, const std::vector<int>& cells, int id,
             std::vector<Eigen::Vector3f>& points);
  // Grows member `id` whose cells are `cells` and points `points` (extended in place).
  GrowResult grow_cylinder(const PointGrid& grid, int id, const GrowOptions& opt,
                           std::vector<int>& cells, std::vector<Eigen::Vector3f>& points,
                           Cylinder& model);
  GrowResult grow_plane(const PointGrid& grid, int id, const GrowOptions& opt,
                        std::vector<int>& cells, std::vector<Eigen::Vector3f>& points,
                        Plane& model);
  int owner(int cell) const { return owner_[static_cast<size_t>(cell)]; }

 private:
  template <typename Dist>
  void candidates(const PointGrid& grid, const GrowOptions& opt, Dist dist);
  void prepare_offsets(const PointGrid& grid, double neighbourhood_px);

  std::vector<int8_t> owner_;
  std::vector<uint32_t> mark_;
  uint32_t stamp_ = 0;
  std::vector<int> frontier_, new_cells_;
  std::vector<int> offsets_di_, offsets_dj_;
  double offsets_for_px_ = -1;
  int offsets_for_step_ = -1;
};

}  // namespace gaitbench::algorithms::legs_feet_kinect
