#pragma once
// Flat rectangles (the floor) drawn by the CPU into the read-back depth buffer instead of
// rasterised by llvmpipe.
//
// Why. On the reference Kinect scene the floor is few triangles but covers three quarters of a
// 765x480 render, and llvmpipe's per-fragment work for it (depth test and write, label store) was
// a third of the render's instructions (8.7M of 24M per frame, callgrind). The depth a rasteriser
// writes for a plane is affine in the pixel position (reversed z: a + b / z, and 1 / z is affine
// in (u, v) on a plane), and whether a pixel centre's ray meets a rectangle of the plane is a set
// of affine inequalities; so the pixels a rectangle covers in each row are one interval found in
// closed form, and within it a pixel costs a multiply-add, a compare and two stores.
//
// Same image as rasterising the rectangle first: where it covers a pixel centre, inside the near
// and far planes (0 < depth <= 1), and is at least as near as what the other items left there
// (GL_GREATER against a rectangle drawn first), the pixel takes its depth and label. It differs
// only in rounding (a float multiply-add here, llvmpipe's float plane interpolation there: both
// within a few ulp of the exact value) and at pixel centres exactly on an edge (GL's tie rule).

#include <cstdint>
#include <optional>

#include "sim/core/camera.h"
#include "sim/core/mesh.h"
#include "sim/core/pose.h"

namespace gaitbench::sim {

// An axis-aligned rectangle of the plane z = z_m of a mesh's frame, with one label.
struct FlatRectangle {
  double x_min_m = 0.0, x_max_m = 0.0;  // extent along the mesh's x axis, m
  double y_min_m = 0.0, y_max_m = 0.0;  // extent along the mesh's y axis, m
  double z_m = 0.0;                     // the plane's height in the mesh frame, m
  uint8_t label = 0;
};

// The rectangle the mesh tiles exactly, or nullopt: every vertex at one z and with one label,
// triangles wound alike and not degenerate, every edge shared by two triangles (reversed) except
// those on the bounding rectangle's border, and areas summing to the rectangle's (make_quad's floor
// at any subdivision qualifies).
std::optional<FlatRectangle> find_flat_rectangle(const TriangleMesh& mesh);

// Draws `rect`, posed at X_CM (mesh to optical frame), into a width x height reversed-z window
// depth image (row-major, row 0 = image row v = 0) and its labels, as described above. `a` and `b`
// are the projection's z row as GL got it (window depth = a + b / z).
void composite_flat_rectangle(const FlatRectangle& rect, const Pose& X_CM,
                              const PinholeCamera& camera, float a, float b, float* depth,
                              uint8_t* labels);

}  // namespace gaitbench::sim
