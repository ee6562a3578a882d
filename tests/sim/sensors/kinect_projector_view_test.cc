// The warped projector view against the analytic one of simple geometry: only surfaces that fold
// back over others (and so can shadow them) are in it.

#include "sim/sensors/kinect_projector_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sim/core/errors.h"
#include "sim/core/random.h"

namespace gaitbench::sim {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 4;
constexpr double kFx = 580.0;
constexpr double kBaseline = 0.075;
constexpr double kShift = kFx * kBaseline;  // 43.5 px at 1 m

ProjectorWarpParams warp_params() { return {.fx_px = kFx, .baseline_m = kBaseline}; }

// A wall at `wall_m` with, when box_m > 0, a box face at box_m over columns [first, last].
DepthImageF camera_view(float wall_m, float box_m, int first, int last) {
  DepthImageF depth(kWidth, kHeight, wall_m);
  if (box_m > 0.0f) {
    for (int v = 0; v < kHeight; ++v) {
      for (int u = first; u <= last; ++u) depth.at(u, v) = box_m;
    }
  }
  return depth;
}

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// The header's algorithm pixel by pixel, with none of the implementation's block passes and fast
// paths, in the same float arithmetic (so the two agree to the bit).
DepthImageF reference_warp(const DepthImageF& camera, const ProjectorWarpParams& params) {
  const int camera_width = camera.width();
  const int width = params.width_px > 0 ? params.width_px : camera_width;
  const auto shift = static_cast<float>(params.fx_px * params.baseline_m);
  const float connect = static_cast<float>(params.connect_px) / shift;
  const auto last = static_cast<float>(width - 1);
  DepthImageF projector(width, camera.height(), kInfinity);
  std::vector<float> q(static_cast<size_t>(camera_width));
  std::vector<float> x(q.size());
  for (int v = 0; v < camera.height(); ++v) {
    for (int u = 0; u < camera_width; ++u) {
      const float z = camera.at(u, v);
      q[u] = z > 0.0f ? 1.0f / (z + 1e-6f) : 0.0f;
      x[u] = static_cast<float>(u) - shift * q[u];
    }
    const auto fill_own_column = [&](int p) {
      // Rounded as the implementation does, through x + 4096 in float (within 1/2048 px of the
      // nearest column).
      const int own = static_cast<int>(x[p] + 0.5f + 4096.0f) - 4096;
      if (own >= 0 && own < width)
        projector.at(own, v) = std::min(projector.at(own, v), 1.0f / q[p]);
    };
    float reach = -kInfinity;  // farthest column mapped so far
    float until = -kInfinity;  // columns below this are written
    bool prev_linked = false;
    if (q[0] > 0.0f) reach = x[0];
    for (int u = 1; u < camera_width; ++u) {
      if (q[u] > 0.0f) {
        if (x[u] < reach) until = std::max(until, reach + 1.0f);
        reach = std::max(reach, x[u]);
      }
      const int p = u - 1;
      const bool linked = q[p] > 0.0f && q[u] > 0.0f && std::abs(q[u] - q[p]) <= connect;
      if (linked) {
        const float lo = std::min(x[p], x[u]);
        if (lo < until) {
          const float hi = std::min(std::max(x[p], x[u]), last);
          const float dx = x[u] - x[p];
          const float slope = std::abs(dx) > 1e-6f ? (q[u] - q[p]) / dx : 0.0f;
          for (int j = static_cast<int>(std::ceil(std::max(lo, 0.0f))); static_cast<float>(j) <= hi;
               ++j) {
            projector.at(j, v) = std::min(projector.at(j, v),
                                          1.0f / (q[p] + slope * (static_cast<float>(j) - x[p])));
          }
        }
      } else if (!prev_linked && q[p] > 0.0f && x[p] < until) {
        fill_own_column(p);
      }
      prev_linked = linked;
    }
    const int end = camera_width - 1;
    if (!prev_linked && q[end] > 0.0f && x[end] < until) fill_own_column(end);
  }
  return projector;
}

// Rows of random surfaces: runs of planes (inverse depth affine in u) at random depths, gaps where
// nothing is hit, and single pixels, so that folds of every kind occur.
DepthImageF random_rows(int width, int height, uint64_t seed) {
  RandomStream rng(seed, "kinect_projector_view_test", 0);
  DepthImageF depth(width, height, 0.0f);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width;) {
      const int run = 1 + static_cast<int>(rng.uniform(0.0, 60.0));
      const double kind = rng.uniform();
      const double q0 = 1.0 / rng.uniform(0.4, 4.0);
      const double slope = rng.uniform(-0.004, 0.004);
      for (int i = 0; i < run && u < width; ++i, ++u) {
        if (kind < 0.1) continue;  // nothing hit
        const double q = kind < 0.2 ? 1.0 / rng.uniform(0.4, 4.0) : q0 + slope * i;
        depth.at(u, v) = q > 0.2 ? static_cast<float>(1.0 / q) : 0.0f;
      }
    }
  }
  return depth;
}

TEST(KinectProjectorViewTest, NothingShadowsASurfaceThatDoesNotFoldBack) {
  const DepthImageF camera = camera_view(2.0f, 0.0f, 0, 0);
  DepthImageF projector;
  ProjectorWarpScratch scratch;
  warp_to_projector(camera, warp_params(), scratch, projector);
  ASSERT_EQ(projector.width(), kWidth);
  ASSERT_EQ(projector.height(), kHeight);
  for (size_t i = 0; i < projector.size(); ++i) ASSERT_EQ(projector.data()[i], kInfinity) << i;
}

TEST(KinectProjectorViewTest, BoxCoversTheColumnsOfTheWallItShadows) {
  const int first = 300;
  const int last = 339;
  const DepthImageF camera = camera_view(2.0f, 1.0f, first, last);
  DepthImageF projector;
  ProjectorWarpScratch scratch;
  warp_to_projector(camera, warp_params(), scratch, projector);
  // The wall left of the box reaches projector column 299 - 21.75 = 277.25; the box lands from
  // 300 - 43.5 = 256.5, so it covers columns 257-277, where the wall pixels 279-298 land (the
  // shadow of f b (1/1 - 1/2) = 21.75 px), and one more for the lit test's pair of columns.
  for (int v = 0; v < kHeight; ++v) {
    for (int j = 0; j < kWidth; ++j) {
      if (j >= 257 && j <= 278) {
        ASSERT_NEAR(projector.at(j, v), 1.0f, 1e-5f) << j;
      } else {
        ASSERT_EQ(projector.at(j, v), kInfinity) << j;
      }
    }
  }
}

TEST(KinectProjectorViewTest, InclinedOccluderIsInterpolatedInInverseDepth) {
  // Wall at 2 m, then from u = 300 a nearer plane whose inverse depth is affine in u.
  DepthImageF camera(kWidth, 1);
  const auto q_of = [](double u) { return 0.9 + 0.001 * (u - 300.0); };
  for (int u = 0; u < kWidth; ++u) {
    camera.at(u, 0) = u < 300 ? 2.0f : static_cast<float>(1.0 / q_of(u));
  }
  DepthImageF projector;
  ProjectorWarpScratch scratch;
  warp_to_projector(camera, warp_params(), scratch, projector);
  // Projector column j sees the plane at camera coordinate u with u - kShift q(u) = j.
  int covered = 0;
  for (int j = 0; j < kWidth; ++j) {
    if (projector.at(j, 0) == kInfinity) continue;
    ++covered;
    const double u = (j + kShift * (0.9 - 0.3)) / (1.0 - 0.001 * kShift);
    EXPECT_NEAR(projector.at(j, 0), 1.0 / q_of(u), 1e-5) << j;
  }
  // Columns ceil(300 - 43.5 * 0.9) = 261 to floor(299 - 21.75) = 277 fold back; written up to the
  // pair that crosses one column past them, 279.
  EXPECT_EQ(covered, 19);
}

TEST(KinectProjectorViewTest, CopiesTheSensorColumnsOfAWiderCameraImage) {
  // A camera image 40 columns wider than the projector's, with a box near its right edge; every
  // value distinct so a misplaced column shows.
  constexpr int kWide = kWidth + 40;
  DepthImageF camera(kWide, kHeight, 2.0f);
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWide; ++u) camera.at(u, v) = 2.0f + 0.001f * static_cast<float>(u + v);
    for (int u = kWidth + 5; u < kWidth + 20; ++u) camera.at(u, v) = 1.0f;
  }
  ProjectorWarpParams params = warp_params();
  params.width_px = kWidth;
  ProjectorWarpScratch scratch;
  DepthImageF alone;
  warp_to_projector(camera, params, scratch, alone);
  DepthImageF with_copy;
  DepthImageF cropped(3, 3, 0.0f);  // resized by the warp
  warp_to_projector(camera, params, scratch, with_copy, &cropped);
  ASSERT_EQ(cropped.width(), kWidth);
  ASSERT_EQ(cropped.height(), kHeight);
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) ASSERT_EQ(cropped.at(u, v), camera.at(u, v)) << u << "," << v;
  }
  // The projector's view does not depend on the copy, and the box beyond the edge is in it.
  ASSERT_EQ(with_copy.width(), kWidth);
  bool box_seen = false;
  for (size_t i = 0; i < alone.size(); ++i) {
    ASSERT_EQ(alone.data()[i], with_copy.data()[i]);
    box_seen = box_seen || alone.data()[i] < 1.5f;
  }
  EXPECT_TRUE(box_seen);
}

TEST(KinectProjectorViewTest, MatchesThePixelByPixelAlgorithmOnRandomSurfaces) {
  // A camera image wider than the projector's, with a width that is no multiple of the block
  // passes' widths, and the Kinect's own shift.
  const DepthImageF camera = random_rows(kWidth + 125, 200, 7);
  ProjectorWarpParams params = warp_params();
  params.width_px = kWidth;
  const DepthImageF expected = reference_warp(camera, params);
  ProjectorWarpScratch scratch;
  DepthImageF projector;
  warp_to_projector(camera, params, scratch, projector);
  ASSERT_EQ(projector.width(), expected.width());
  ASSERT_EQ(projector.height(), expected.height());
  int written = 0;
  for (int v = 0; v < expected.height(); ++v) {
    for (int j = 0; j < expected.width(); ++j) {
      ASSERT_EQ(projector.at(j, v), expected.at(j, v)) << j << "," << v;
      written += expected.at(j, v) != kInfinity;
    }
  }
  // Folds are common in such rows: the comparison covers many written columns.
  EXPECT_GT(written, expected.width() * expected.height() / 20);
}

TEST(KinectProjectorViewTest, RejectsBadParams) {
  DepthImageF camera(8, 8, 1.0f);
  DepthImageF projector;
  ProjectorWarpScratch scratch;
  EXPECT_THROW(warp_to_projector(camera, {.fx_px = 0.0}, scratch, projector), ParamError);
  EXPECT_THROW(warp_to_projector(camera, {.fx_px = kFx, .baseline_m = 0.0}, scratch, projector),
               ParamError);
  EXPECT_THROW(warp_to_projector(camera, {.fx_px = kFx, .connect_px = 2.5}, scratch, projector),
               ParamError);
}

}  // namespace
}  // namespace gaitbench::sim
