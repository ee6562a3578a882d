// Tests of the RGB camera: intrinsics from the scene's keys, the undistorted canvas that holds
// every distorted pixel, and the colour preview of a real OSMesa render (palette, shading by the
// surface's angle, the lens's distortion in the image).

#include "sim/sensors/rgb_camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/errors.h"
#include "sim/core/mesh.h"
#include "sim/core/part_labels.h"
#include "sim/core/pose.h"
#include "sim/core/units.h"
#include "sim/render/renderer.h"

namespace gaitbench::sim {
namespace {

TEST(RgbCameraTest, IntrinsicsDefaultToTheWebcamAndFollowTheKeys) {
  const RgbCamera camera{RgbCameraParams{}};
  EXPECT_EQ(camera.camera().width, 1280);
  EXPECT_EQ(camera.camera().height, 720);
  EXPECT_NEAR(rad_to_deg(camera.camera().hfov()), 70.4, 1e-9);
  EXPECT_EQ(camera.camera().fx, camera.camera().fy);
  EXPECT_EQ(camera.camera().cx, 639.5);
  // No distortion: the canvas is the camera.
  EXPECT_EQ(camera.render_camera().width, 1280);
  EXPECT_EQ(camera.render_camera().cx, camera.camera().cx);
  EXPECT_EQ(camera.frame_count(1.0), 60);
  RgbCameraParams p;
  p.width = 720;
  p.height = 1280;
  p.fx_px = 734.0;
  p.cy_px = 600.0;
  const RgbCamera portrait(p);
  EXPECT_EQ(portrait.camera().fy, 734.0);
  EXPECT_EQ(portrait.camera().cy, 600.0);
  p.distortion.k1 = 3.0;
  EXPECT_THROW(RgbCamera{p}, ParamError);
}

TEST(RgbCameraTest, BarrelDistortionGrowsTheCanvasToHoldEveryPixel) {
  RgbCameraParams p;
  p.distortion = BrownDistortion{-0.25, 0.05, 0.001, -0.001, 0.0};
  const RgbCamera camera(p);
  const PinholeCamera& c = camera.camera();
  const PinholeCamera& canvas = camera.render_camera();
  EXPECT_TRUE(canvas.distortion.is_zero());
  EXPECT_GT(canvas.width, c.width);
  EXPECT_GT(canvas.height, c.height);
  EXPECT_EQ(canvas.fx, c.fx);
  // Every corner's ray lands inside the canvas.
  for (const auto& [u, v] : {std::pair{0, 0}, {1279, 0}, {0, 719}, {1279, 719}}) {
    const auto uv = canvas.project(c.ray(u, v));
    ASSERT_TRUE(uv);
    EXPECT_TRUE(canvas.contains(*uv)) << u << "," << v;
  }
}

class RgbPreviewTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer_ = make_default_renderer().release(); }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
  }
  static RenderOutput render(const RgbCamera& camera, const TriangleMesh& mesh, const Pose& X_WM) {
    const MeshHandle h = renderer_->upload(mesh);
    RenderCamera rc;
    rc.intrinsics = camera.render_camera();
    const DrawItem item{h, X_WM};
    RenderOutput out;
    renderer_->render(rc, std::span<const DrawItem>(&item, 1), out);
    return out;
  }
  static Renderer* renderer_;
};
Renderer* RgbPreviewTest::renderer_ = nullptr;

TEST_F(RgbPreviewTest, PaletteTimesHeadlightShadingAndBackground) {
  const RgbCamera camera{RgbCameraParams{}};
  // A sphere 2 m ahead: brightest where it faces the camera, darker toward its rim.
  const uint8_t thigh = label::kFirstSegment + 9;
  const RenderOutput r = render(camera, make_sphere(0.3, thigh, 96, 48),
                                make_pose(Eigen::Vector3d(0, 0, 2.0), Eigen::Matrix3d::Identity()));
  ColourImage image;
  camera.shade(r.depth, r.labels, image);
  ASSERT_EQ(image.width(), 1280);
  EXPECT_EQ(image.at(0, 0), RgbCamera::kBackground);
  const Rgb8 base = RgbCamera::palette(thigh);
  const Rgb8 centre = image.at(640, 360);
  const RgbCameraParams p;
  // Head on: ambient + diffuse = 1, the palette colour itself.
  EXPECT_NEAR(centre.b, base.b, 2);
  EXPECT_NEAR(centre.r, base.r, 2);
  // Near the rim (the sphere spans about 136 px either side), much darker but above ambient.
  const Rgb8 rim = image.at(640 + 128, 360);
  EXPECT_LT(rim.b, centre.b * 0.75);
  EXPECT_GE(rim.b, std::floor(base.b * p.ambient));
  EXPECT_NE(RgbCamera::palette(label::kFloor), RgbCamera::palette(thigh));
  // Left limbs are lighter than right ones.
  EXPECT_GT(RgbCamera::palette(label::kFirstSegment + 9).b,
            RgbCamera::palette(label::kFirstSegment + 10).b);
  EXPECT_THROW(camera.shade(DepthImageF(10, 10), LabelImage(10, 10), image), InputError);
}

// Every pixel of a preview (a sphere before a wall, its silhouette, the image's border and the
// background beyond the wall) is the headlight shading computed pixel by pixel from the depth:
// the vectorised interior and the border agree with the plain formula to the bit.
TEST_F(RgbPreviewTest, EveryPixelIsTheShadingFormulaOfItsDepth) {
  RgbCameraParams p;
  p.width = 320;
  p.height = 200;
  const RgbCamera camera(p);
  TriangleMesh mesh =
      make_quad(3.0, 2.0, label::kFloor, 4);  // the wall, 3 m ahead; not all the view
  mesh.append(make_sphere(0.3, label::kFirstSegment + 9, 48, 24),
              make_pose(Eigen::Vector3d(0.2, 0.1, -1.2), Eigen::Matrix3d::Identity()));
  const RenderOutput r =
      render(camera, mesh, make_pose(Eigen::Vector3d(0, 0, 3.0), Eigen::Matrix3d::Identity()));
  ColourImage image;
  camera.shade(r.depth, r.labels, image);
  const PinholeCamera& k = camera.render_camera();
  const int w = k.width, h = k.height;
  ASSERT_EQ(image.width(), w);
  const auto depth = [&](int u, int v) {
    return u >= 0 && u < w && v >= 0 && v < h ? r.depth.at(u, v) : 0.0f;
  };
  const auto step = [](float z0, float a, float b) {
    if (a > 0.0f && b > 0.0f) return std::abs(z0 - a) <= std::abs(b - z0) ? z0 - a : b - z0;
    return a > 0.0f ? z0 - a : b > 0.0f ? b - z0 : 0.0f;
  };
  const auto scale = [](uint8_t c, float s) {
    return static_cast<uint8_t>(std::min(255.0f, static_cast<float>(c) * s + 0.5f));
  };
  int shaded = 0, background = 0, mismatches = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const float z0 = depth(u, v);
      Rgb8 expected = RgbCamera::kBackground;
      if (z0 > 0.0f) {
        const float z_u = step(z0, depth(u - 1, v), depth(u + 1, v));
        const float z_v = step(z0, depth(u, v - 1), depth(u, v + 1));
        const auto x = static_cast<float>((u - k.cx) / k.fx);
        const auto y = static_cast<float>((v - k.cy) / k.fy);
        const float gu = static_cast<float>(k.fx) * z_u / z0;
        const float gv = static_cast<float>(k.fy) * z_v / z0;
        const float nz = 1.0f + gu * x + gv * y;
        const float lambert =
            1.0f / std::sqrt((gu * gu + gv * gv + nz * nz) * (x * x + y * y + 1.0f));
        const float s = static_cast<float>(p.ambient) + static_cast<float>(p.diffuse) * lambert;
        const Rgb8 base = RgbCamera::palette(r.labels.at(u, v));
        expected = Rgb8{scale(base.r, s), scale(base.g, s), scale(base.b, s)};
        ++shaded;
      } else {
        ++background;
      }
      mismatches += image.at(u, v) == expected ? 0 : 1;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(shaded, w * h / 2);
  EXPECT_GT(background, 1000);
}

TEST_F(RgbPreviewTest, DistortionBendsTheImageAsTheProjectionDoes) {
  RgbCameraParams p;
  p.distortion.k1 = -0.2;  // barrel: off-centre points move toward the centre
  const RgbCamera camera(p);
  // A wall 2 m ahead with a 10 cm square target near the image's right edge.
  const uint8_t target = label::kTarget;
  TriangleMesh mesh = make_quad(20.0, 20.0, label::kFloor, 4);
  const double x = 1.3;
  mesh.append(make_box(Eigen::Vector3d(0.1, 0.1, 0.02), target),
              make_pose(Eigen::Vector3d(x, 0, -0.05), Eigen::Matrix3d::Identity()));
  const RenderOutput r =
      render(camera, mesh, make_pose(Eigen::Vector3d(0, 0, 2.0), Eigen::Matrix3d::Identity()));
  LabelImage labels;
  camera.resample_labels(r.labels, labels);
  ASSERT_EQ(labels.width(), 1280);
  // Where the distorted projection puts the target's centre, the image shows it; where a pinhole
  // would (about 54 px farther out), it does not.
  const auto uv = camera.camera().project(Eigen::Vector3d(x, 0, 1.95));
  ASSERT_TRUE(uv);
  const double pinhole_u = camera.camera().fx * x / 1.95 + camera.camera().cx;
  ASSERT_GT(pinhole_u - uv->x(), 40.0);
  EXPECT_EQ(labels.at(static_cast<int>(std::lround(uv->x())), 360), target);
  EXPECT_NE(labels.at(static_cast<int>(std::lround(pinhole_u)), 360), target);
  ColourImage image;
  camera.shade(r.depth, r.labels, image);
  // Its colour: the palette's under the headlight, cos = 1 / |ray| on a face square to the axis.
  const double cos_angle = 1.0 / std::sqrt(1.0 + (x / 1.94) * (x / 1.94));
  EXPECT_NEAR(image.at(static_cast<int>(std::lround(uv->x())), 360).r,
              RgbCamera::palette(target).r * (p.ambient + p.diffuse * cos_angle), 2.0);
}

}  // namespace
}  // namespace gaitbench::sim
