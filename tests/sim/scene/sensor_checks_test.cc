// The shipped sensor-check scenes (scenes/checks/) end to end through the Simulator: renderer or
// Bullet rays, sensor model and timing, against the published figures of REFERENCES.md.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/scene/scene_loader.h"
#include "sim/scene/simulator.h"

namespace gaitbench::sim {
namespace {

Scene check_scene(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return load_scene(std::string(GAITBENCH_SOURCE_DIR) + "/scenes/checks/" + name, overrides);
}

// Sharp GP2Y0A02YK0F typical voltage (Webots model table, REFERENCES.md).
struct TablePoint {
  double distance_m, voltage_v;
};
constexpr TablePoint kSharpTable[] = {{0.15, 2.75}, {0.2, 2.51}, {0.3, 1.99}, {0.5, 1.25},
                                      {0.8, 0.79},  {1.0, 0.69}, {1.2, 0.55}, {1.5, 0.45}};

TEST(SensorChecksTest, IrWallVoltageFollowsTheTableAndDistanceIsRecovered) {
  for (const TablePoint& p : kSharpTable) {
    Simulator simulator(
        check_scene("ir_wall.yaml", {"targets.0.distance_m=" + std::to_string(p.distance_m)}));
    ASSERT_EQ(simulator.scalar_sensors().size(), 1u);
    const int64_t n = simulator.scalar_sensors()[0].reading_count;
    ASSERT_GE(n, 40);  // 2 s at 38 ms
    double voltage = 0, distance = 0;
    int valid = 0;
    ScalarReading r;
    for (int64_t i = 0; i < n; ++i) {
      simulator.read_scalar(0, i, r);
      voltage += r.voltage_v;
      distance += r.distance_m;
      valid += r.valid ? 1 : 0;
    }
    voltage /= static_cast<double>(n);
    distance /= static_cast<double>(n);
    EXPECT_NEAR(voltage, p.voltage_v, 0.05 * p.voltage_v) << "at " << p.distance_m << " m";
    if (p.distance_m >= 0.2) {
      EXPECT_NEAR(distance, p.distance_m, 0.10 * p.distance_m) << "at " << p.distance_m << " m";
    }
    // At 0.2 and 1.5 m the noisy fit straddles the validity limits; inside them it is valid.
    if (p.distance_m >= 0.3 && p.distance_m <= 1.2) {
      EXPECT_GT(valid, n * 9 / 10) << "at " << p.distance_m << " m";
    }
  }
}

// Nguyen, Izadi and Lovell 2012: sigma_z = 1.9 / 6.1 / 14.0 mm at 1 / 2 / 3 m; the bar is
// 30 %. The standard deviation over frames of each pixel of a central patch, averaged.
TEST(SensorChecksTest, KinectWallAxialNoiseFollowsNguyen) {
  const std::pair<double, double> cases[] = {{1.0, 1.9}, {2.0, 6.1}, {3.0, 14.0}};
  for (const auto& [distance, sigma_mm] : cases) {
    Simulator simulator(
        check_scene("kinect_wall.yaml", {"targets.0.distance_m=" + std::to_string(distance)}));
    DepthFrame frame;
    constexpr int kFrames = 30;
    const int u0 = 300, v0 = 220, size = 40;
    std::vector<double> sum(size * size), sum2(size * size);
    std::vector<int> n(size * size);
    for (int f = 0; f < kFrames; ++f) {
      simulator.render_depth_frame(0, f, frame);
      for (int v = 0; v < size; ++v) {
        for (int u = 0; u < size; ++u) {
          const double z = frame.depth_mm.at(u0 + u, v0 + v);
          if (z == 0) continue;
          const size_t i = static_cast<size_t>(v * size + u);
          sum[i] += z;
          sum2[i] += z * z;
          ++n[i];
        }
      }
    }
    double sigma = 0;
    int pixels = 0;
    for (size_t i = 0; i < sum.size(); ++i) {
      if (n[i] < kFrames / 2) continue;
      const double mean = sum[i] / n[i];
      sigma += std::sqrt(std::max(0.0, sum2[i] / n[i] - mean * mean) * n[i] / (n[i] - 1));
      ++pixels;
    }
    ASSERT_GT(pixels, size * size / 2);
    sigma /= pixels;
    EXPECT_NEAR(sigma, sigma_mm, 0.3 * sigma_mm) << "at " << distance << " m";
  }
}

// An effect switched off by name is gone and the others stay: without axial noise a wall square to
// the camera reads the same disparity level in every frame (lateral shifts only move pixels along
// a plane of constant depth).
TEST(SensorChecksTest, KinectNoiseEffectsSwitchOffByName) {
  for (const bool axial : {true, false}) {
    Simulator simulator(check_scene(
        "kinect_wall.yaml", {"targets.0.distance_m=2", "sensors.kinect.noise_effects.axial=" +
                                                           std::string(axial ? "true" : "false")}));
    DepthFrame first, frame;
    simulator.render_depth_frame(0, 0, first);
    int changed = 0, compared = 0;
    for (int f = 1; f < 5; ++f) {
      simulator.render_depth_frame(0, f, frame);
      for (int v = 200; v < 280; ++v) {
        for (int u = 280; u < 360; ++u) {
          if (frame.depth_mm.at(u, v) == 0 || first.depth_mm.at(u, v) == 0) continue;
          ++compared;
          changed += frame.depth_mm.at(u, v) != first.depth_mm.at(u, v) ? 1 : 0;
        }
      }
    }
    ASSERT_GT(compared, 20000);
    if (axial) {
      EXPECT_GT(changed, compared / 4);  // 6 mm sigma against 11.5 mm levels: most pixels move
    } else {
      EXPECT_EQ(changed, 0);
    }
  }
}

TEST(SensorChecksTest, KinectWallTooNearGivesNoReading) {
  Simulator simulator(check_scene("kinect_wall.yaml", {"targets.0.distance_m=0.5"}));
  DepthFrame frame;
  simulator.render_depth_frame(0, 0, frame);
  for (size_t i = 0; i < frame.depth_mm.size(); ++i) ASSERT_EQ(frame.depth_mm.data()[i], 0);
}

// Depth comes in the device's levels: each reading is the rounded depth of a whole number k of
// 1/8 px disparity steps, z_k = 8 f b / k (f = 580 px, b = 7.5 cm), at every wall distance.
TEST(SensorChecksTest, KinectWallDepthFallsOnTheDisparityGrid) {
  for (const double distance : {1.0, 2.0, 3.0}) {
    Simulator simulator(
        check_scene("kinect_wall.yaml", {"targets.0.distance_m=" + std::to_string(distance)}));
    DepthFrame frame;
    simulator.render_depth_frame(0, 0, frame);
    const double k8fb = 8.0 * 580.0 * 0.075 * 1000.0;  // mm x steps
    int checked = 0;
    for (size_t i = 0; i < frame.depth_mm.size(); i += 97) {
      const uint16_t z = frame.depth_mm.data()[i];
      if (z == 0) continue;
      const double k = std::round(k8fb / z);
      ASSERT_EQ(z, static_cast<uint16_t>(std::lround(k8fb / k))) << "at " << distance << " m";
      ++checked;
    }
    EXPECT_GT(checked, 2000);
  }
}

// A box before the wall casts its projector shadow on the -u side of its image, as wide as the
// geometry says (f b (1/z_box - 1/z_wall) = 21.75 px for the front face at 1 m and the wall at
// 2 m); its +u edge has only the correlation window's band.
TEST(SensorChecksTest, KinectWallBoxShadowFallsOnTheProjectorsSide) {
  // The box in the Kinect's body frame (x along the view, y left, z up): front face at 1.0 m.
  Simulator simulator(check_scene(
      "kinect_wall.yaml",
      {"targets=[{type: plane, frame: kinect, distance_m: 2.0, plane_size_m: [8, 8]}, {type: box, "
       "frame: kinect, size_m: [0.2, 0.4, 0.4], xyz_m: [1.1, 0, 0]}]"}));
  DepthFrame frame;
  double left_band = 0, right_band = 0;
  int rows = 0;
  for (int f = 0; f < 3; ++f) {
    simulator.render_depth_frame(0, f, frame);
    for (int v = 200; v < 280; v += 4) {
      // The box's columns: nearer than 1.5 m.
      int first = -1, last = -1;
      for (int u = 0; u < 640; ++u) {
        const uint16_t z = frame.depth_mm.at(u, v);
        if (z > 0 && z < 1500) {
          if (first < 0) first = u;
          last = u;
        }
      }
      ASSERT_GT(first, 100);
      ASSERT_LT(last, 540);
      int l = 0, r = 0;
      for (int u = first - 1; u >= first - 40; --u) l += frame.depth_mm.at(u, v) == 0 ? 1 : 0;
      for (int u = last + 1; u <= last + 40; ++u) r += frame.depth_mm.at(u, v) == 0 ? 1 : 0;
      left_band += l;
      right_band += r;
      ++rows;
    }
  }
  left_band /= rows;
  right_band /= rows;
  EXPECT_NEAR(left_band, 21.75, 3.0);
  EXPECT_LT(right_band, 8.0);  // the window's half width and a little lateral noise
}

TEST(SensorChecksTest, TofWallNoiseAtTwoMetres) {
  Simulator simulator(check_scene("tof_wall.yaml"));
  ASSERT_EQ(simulator.depth_sensors().size(), 1u);
  DepthFrame frame;
  constexpr int kFrames = 30;
  const int w = 176, h = 144, patch = 8;
  std::vector<double> sum(static_cast<size_t>(w * h)), sum2(sum.size());
  for (int f = 0; f < kFrames; ++f) {
    simulator.render_depth_frame(0, f, frame);
    for (size_t i = 0; i < sum.size(); ++i) {
      const double z = frame.depth_mm.data()[i];
      sum[i] += z;
      sum2[i] += z * z;
    }
  }
  auto patch_sigma = [&](int u0, int v0) {
    double s = 0;
    int n = 0;
    for (int v = v0; v < v0 + patch; ++v) {
      for (int u = u0; u < u0 + patch; ++u) {
        const size_t i = static_cast<size_t>(v * w + u);
        const double mean = sum[i] / kFrames;
        s += std::sqrt(std::max(0.0, sum2[i] / kFrames - mean * mean) * kFrames / (kFrames - 1));
        ++n;
      }
    }
    return s / n;
  };
  const double centre = patch_sigma(w / 2 - patch / 2, h / 2 - patch / 2);
  const double corner = patch_sigma(0, 0);
  // REFERENCES.md: repeatability 4 mm on central pixels (5 m model); the band is 3-6 mm.
  EXPECT_GT(centre, 3.0);
  EXPECT_LT(centre, 6.0);
  EXPECT_GT(corner, centre);
  // Millimetre quantisation adds about 0.3 mm in quadrature; the mean sits on the wall within the
  // +-10 mm absolute accuracy.
  const size_t mid = static_cast<size_t>((h / 2) * w + w / 2);
  EXPECT_NEAR(sum[mid] / kFrames, 2000.0, 12.0);
}

TEST(SensorChecksTest, TofWallBeyondTheAmbiguityRangeWraps) {
  Simulator simulator(check_scene("tof_wall.yaml", {"targets.0.distance_m=6.0"}));
  DepthFrame frame;
  double sum = 0;
  int n = 0;
  for (int f = 0; f < 3; ++f) {
    simulator.render_depth_frame(0, f, frame);
    for (int v = 68; v < 76; ++v) {
      for (int u = 84; u < 92; ++u) {
        sum += frame.depth_mm.at(u, v);
        ++n;
      }
    }
  }
  // 30 MHz: c / 2f = 4.997 m, so a wall at 6 m reads about 1 m (the mean of 192 pixels; the
  // noise at that amplitude is about 40 mm a pixel, plus the +-10 mm device offset).
  EXPECT_NEAR(sum / n, 1003.0, 15.0);
}

// Mixed pixels: along the edge of a box 1 m before the wall (rolled 10 deg, so its edges cross
// the sub-sample grid), pixels that straddle both surfaces read depths between the two (their
// returns add in phase space); with mixing off each pixel reads one surface or the other.
TEST(SensorChecksTest, TofWallStepEdgeHasMixedPixels) {
  const std::vector<std::string> box = {
      "targets=[{type: plane, frame: tof, distance_m: 2.0, plane_size_m: [8, 8]}, {type: box, "
      "frame: tof, size_m: [0.2, 0.6, 0.6], xyz_m: [1.1, 0, 0], rpy_deg: [10, 0, 0]}]"};
  Simulator simulator(check_scene("tof_wall.yaml", box));
  DepthFrame frame;
  simulator.render_depth_frame(0, 0, frame);
  int between = 0;
  for (int v = 50; v < 94; ++v) {
    for (int u = 0; u < 176; ++u) {
      const uint16_t z = frame.depth_mm.at(u, v);
      between += z > 1150 && z < 1850 ? 1 : 0;  // well clear of both surfaces' noise
    }
  }
  EXPECT_GT(between, 20);  // measured 36 over the 44 rows and two edges
  std::vector<std::string> unmixed = box;
  unmixed.push_back("sensors.tof.noise_effects.mixed_pixels=false");
  Simulator clean(check_scene("tof_wall.yaml", unmixed));
  clean.render_depth_frame(0, 0, frame);
  int clean_between = 0;
  for (int v = 50; v < 94; ++v) {
    for (int u = 0; u < 176; ++u) {
      const uint16_t z = frame.depth_mm.at(u, v);
      clean_between += z > 1150 && z < 1850 ? 1 : 0;
    }
  }
  EXPECT_LT(clean_between, between / 10);
}

}  // namespace
}  // namespace gaitbench::sim
