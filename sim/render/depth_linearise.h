#pragma once
// Optical depth from a reversed-z float depth buffer (see pinhole_gl_projection_reverse_z): the
// renderers read the depth buffer they z-test with instead of writing depth to a colour attachment
// of its own, which in llvmpipe costs a second colour store per fragment, a clear and a read-back.

#include <cstddef>

namespace gaitbench::sim {

// depth[i] = b / (depth[i] - a), metres, where depth[i] > 0; 0 (nothing hit: the cleared value)
// stays 0. `a` and `b` are the projection's z row exactly as GL got it (P(2, 2), P(2, 3) rounded
// to float), so the inverse undoes the same numbers the vertex shader used.
void linearise_reverse_z(float* depth, size_t count, float a, float b);

}  // namespace gaitbench::sim
