#pragma once
// The OpenGL projection of a pinhole camera, shared by the GL backends.
//
// The camera's optical frame is x right, y down, z forward, and pixel (u, v) = (0, 0) is the
// centre of the top-left pixel with u = fx x/z + cx, v = fy y/z + cy (OpenCV). OpenGL samples
// pixel column u at window x = u + 0.5, and glReadPixels returns rows bottom-up, i.e. window row y
// first for y = 0, 1, ... So if image row v is drawn at window y = v + 0.5, the read-back buffer
// is top row first with no flip. With w_clip = z (the optical depth), NDC x = 2 x_w / W - 1 gives
//
//   x_clip = (2 fx / W) x + (2 (cx + 0.5) / W - 1) z
//   y_clip = (2 fy / H) y + (2 (cy + 0.5) / H - 1) z      (no sign flip: optical y is already down)
//   z_clip = (f + n)/(f - n) z - 2 f n / (f - n)          (NDC z = -1 at z = n, +1 at z = f)
//   w_clip = z
//
// Mapping optical y to window y without the usual negation mirrors the image, which flips the
// apparent winding of every triangle: counter-clockwise seen from outside becomes clockwise in
// window coordinates, so a renderer that culls back faces sets glFrontFace(GL_CW).

#include <Eigen/Core>

#include "sim/core/camera.h"

namespace gaitbench::sim {

// clip = P * [p_C; 1]. Requires near_m > 0 and far_m > near_m (the caller validates).
Eigen::Matrix4d pinhole_gl_projection(const PinholeCamera& camera, double near_m, double far_m);

// The same x, y and w rows with a reversed z for a float depth buffer under
// glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE), where window depth is z_clip / w_clip as it is:
//
//   z_clip = a z + b,  a = -n / (f - n),  b = f n / (f - n)    so  depth = a + b / z,
//
// 1 at the near plane and 0 at the far one (depth test GL_GREATER, cleared to 0). Depth is affine
// in 1/z, and a float's relative precision is the same at every magnitude, so near 0 (far away) it
// keeps about 2^-24 of z: 0.3 um at 4 m, where the conventional [-1, 1] mapping, crowded against
// 1, keeps only ~0.02 mm. z = b / (depth - a) recovers the optical depth (linearise_reverse_z).
Eigen::Matrix4d pinhole_gl_projection_reverse_z(const PinholeCamera& camera, double near_m,
                                                double far_m);

}  // namespace gaitbench::sim
