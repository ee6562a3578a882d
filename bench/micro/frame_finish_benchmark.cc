// What a generate worker does to each depth frame of the reference scene (rollator_kinect_feet,
// 640x480 Kinect, noise on) after the render, on real frames: the projector-view warp, the whole
// sensor model (Simulator::apply_depth_model: crop, warp, noise, labels, visibility) and the PNG
// encoding of its depth and labels. 32 frames spread over the sequence are rendered once and
// cycled, so each iteration reads a frame that is not in cache, as a worker does.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "datasets/png_encoder.h"
#include "sim/scene/scene_loader.h"
#include "sim/scene/simulator.h"

namespace gaitbench::datasets {
namespace {

constexpr int kFrames = 32;

struct Frames {
  sim::Simulator simulator{
      sim::load_scene(std::string(GAITBENCH_SOURCE_DIR) + "/scenes/rollator_kinect_feet.yaml")};
  std::vector<sim::CleanDepth> clean{kFrames};
  std::vector<sim::DepthFrame> finished{kFrames};

  Frames() {
    const int64_t count = simulator.depth_sensors()[0].frame_count;
    sim::DepthModelState scratch;
    for (int i = 0; i < kFrames; ++i) {
      simulator.render_clean_depth(0, (count * i) / kFrames, clean[i]);
      simulator.apply_depth_model(clean[i], scratch, finished[i]);
    }
  }
};

Frames& frames() {
  static Frames f;
  return f;
}

void BM_WarpRealFrames(benchmark::State& state) {
  Frames& f = frames();
  const sim::DepthSensorInfo& info = f.simulator.depth_sensors()[0];
  const sim::KinectV1 kinect{sim::KinectV1Params{}};
  const sim::ProjectorWarpParams params{.fx_px = kinect.projector_camera().fx,
                                        .baseline_m = kinect.params().baseline_m,
                                        .width_px = info.camera.width};
  sim::ProjectorWarpScratch scratch;
  sim::DepthImageF projector;
  int i = 0;
  for (auto _ : state) {
    sim::warp_to_projector(f.clean[i].camera.depth, params, scratch, projector);
    benchmark::DoNotOptimize(projector.data());
    i = (i + 1) % kFrames;
  }
}
BENCHMARK(BM_WarpRealFrames)->Unit(benchmark::kMicrosecond);

void BM_ApplyDepthModel(benchmark::State& state) {
  Frames& f = frames();
  sim::DepthModelState scratch;
  sim::DepthFrame out;
  int i = 0;
  for (auto _ : state) {
    f.simulator.apply_depth_model(f.clean[i], scratch, out);
    benchmark::DoNotOptimize(out.depth_mm.data());
    i = (i + 1) % kFrames;
  }
}
BENCHMARK(BM_ApplyDepthModel)->Unit(benchmark::kMicrosecond);

// Arg: ISA-L level. Counter kB: mean bytes of the depth and label files of a frame.
void BM_EncodeFrameImages(benchmark::State& state) {
  Frames& f = frames();
  PngEncoder encoder(static_cast<int>(state.range(0)));
  size_t depth_bytes = 0;
  size_t label_bytes = 0;
  int i = 0;
  for (auto _ : state) {
    depth_bytes += encoder.encode(png_view_of(f.finished[i].depth_mm, PngFilter::kNone)).size();
    label_bytes += encoder.encode(png_view_of(f.finished[i].labels, PngFilter::kNone)).size();
    i = (i + 1) % kFrames;
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["depth_kB"] = static_cast<double>(depth_bytes) / n / 1000.0;
  state.counters["labels_kB"] = static_cast<double>(label_bytes) / n / 1000.0;
}
BENCHMARK(BM_EncodeFrameImages)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace gaitbench::datasets
