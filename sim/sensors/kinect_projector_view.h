#pragma once
// The Kinect projector's view of the scene, for the shadow test of KinectV1::process, warped from
// the IR camera's clean depth instead of rendered a second time.
//
// The projector sits one baseline b along the camera's +x axis with the same orientation and
// intrinsics (KinectV1::projector_offset), so the two images are rectified: a point the camera sees
// at pixel (u, v) with optical depth z lies in the projector's image on the same row v, at column
// x = u - fx b / z, with the same z. A surface can shadow a point only by folding back over it in
// the projector: a pixel that lands left of a column the row has already reached (pixels further
// right in the camera that land further left in the projector are nearer). So each row is scanned
// once, and only where it folds back are the projector columns filled, to one column past the
// reach (the lit test reads the two columns around a point): neighbouring camera pixels on one
// surface (disparities within `connect_px`) fill the columns between their warped positions,
// interpolated in inverse depth (exact for planes, which are affine in disparity), a pixel on no
// surface with its neighbours its own nearest column. Everywhere else the view is +infinity: no
// surface there is nearer than a point that lands there, so KinectV1::process's lit test finds the
// point lit, as it would with the rendered view.
//
// What it cannot know: surfaces the camera does not see. An occluder between a point and the
// projector is almost always in the camera's view too (the baseline is 7.5 cm), but not when it is
// itself hidden from the camera behind a nearer surface, or beyond the image's +u border: the
// caller renders the camera wider on that side (projector_margin_px). The rendered view
// (SimulatorOptions::render_projector_view) is exact; tests/sim/scene/simulator_shadow_test
// measures how rarely the two disagree on the shipped scene (0.40 % of the pixels either reads).
// bench/micro/kinect_projector_view_benchmark: the warp costs about half a render of a simple
// scene.

#include <cstdint>
#include <vector>

#include "sim/core/image.h"

namespace gaitbench::sim {

struct ProjectorWarpParams {
  double fx_px = 0.0;         // camera (and projector) focal length along x, image pixels
  double baseline_m = 0.075;  // projector along the camera's +x, m (KinectV1Params::baseline_m)
  double connect_px = 2.0;    // image px: neighbours closer than this in disparity are one surface
                              // (2 px is 4.6 cm of depth at 1 m; engineering choice)
  int width_px = 0;           // projector image width, px; 0 = the camera image's. A camera image
                              // wider than this (extra columns on the projector's side, +u) lets
                              // occluders beyond the projector image's edge shadow it.
  void validate() const;
};

// Columns the camera must see beyond the projector image's +u edge so that every occluder at least
// `min_depth_m` away is warped into it: fx b / min_depth_m, rounded up.
int projector_margin_px(double fx_px, double baseline_m, double min_depth_m);

// Per-row working buffers, sized on first use: keep one per caller thread.
struct ProjectorWarpScratch {
  std::vector<float> q;  // inverse depth of each camera pixel, 1/m (0 = none)
  std::vector<float> x;  // its projector column
  // Flags of the pair (p, p + 1), padded by kFlagPad: both seen and one surface (linked), and both
  // seen with p + 1 landing right of p (steps right).
  std::vector<uint8_t> linked;
  std::vector<uint8_t> steps_right;
};

// Writes into `projector_depth_m` (resized to width_px by the camera image's height when it
// differs; no allocation otherwise) the optical depth of the nearest surface folding back over
// each projector pixel, +infinity where none does (see above). `camera_depth_m` is metres along
// the optical axis, 0 = nothing hit. With `camera_cropped_m`, also writes into it (sized likewise)
// the camera image's first width_px columns, each row copied while the warp has it in cache: the
// sensor's own image of a render made wider for the warp, without a second pass over the render.
void warp_to_projector(const DepthImageF& camera_depth_m, const ProjectorWarpParams& params,
                       ProjectorWarpScratch& scratch, DepthImageF& projector_depth_m,
                       DepthImageF* camera_cropped_m = nullptr);

}  // namespace gaitbench::sim
