// PNG encoding of the writer's images (datasets/png_encoder.h): a real depth frame of the
// reference scene (rollator_kinect_feet, 640x480 Kinect, noise on, frame 90: the subject in
// view) and of the ToF scene (robuwalker_tof_ir, 176x144), per row filter and ISA-L level, with
// the bytes each gives; and the Kinect frame's 8-bit labels. Issue 5's write path budget.

#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "datasets/png_encoder.h"
#include "sim/scene/scene_loader.h"
#include "sim/scene/simulator.h"

namespace gaitbench::datasets {
namespace {

const sim::DepthFrame& frame_of(const std::string& scene) {
  static std::map<std::string, sim::DepthFrame> frames;
  auto it = frames.find(scene);
  if (it == frames.end()) {
    sim::Simulator simulator(
        sim::load_scene(std::string(GAITBENCH_SOURCE_DIR) + "/scenes/" + scene + ".yaml"));
    it = frames.emplace(scene, sim::DepthFrame{}).first;
    simulator.render_depth_frame(0, 90, it->second);
  }
  return it->second;
}

template <typename T>
void encode(benchmark::State& state, const sim::Image<T>& image, PngFilter filter) {
  PngEncoder encoder(static_cast<int>(state.range(0)));
  const PngImageView view = png_view_of(image, filter);
  size_t bytes = 0;
  for (auto _ : state) {
    bytes = encoder.encode(view).size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["kB"] = static_cast<double>(bytes) / 1000.0;
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(image.size() * sizeof(T)));
}

void BM_KinectDepth(benchmark::State& state, PngFilter filter) {
  encode(state, frame_of("rollator_kinect_feet").depth_mm, filter);
}
void BM_KinectLabels(benchmark::State& state, PngFilter filter) {
  encode(state, frame_of("rollator_kinect_feet").labels, filter);
}
void BM_TofDepth(benchmark::State& state, PngFilter filter) {
  encode(state, frame_of("robuwalker_tof_ir").depth_mm, filter);
}

// Arg: ISA-L level.
BENCHMARK_CAPTURE(BM_KinectDepth, none, PngFilter::kNone)
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinectDepth, sub, PngFilter::kSub)
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinectDepth, up, PngFilter::kUp)
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinectLabels, sub, PngFilter::kSub)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KinectLabels, none, PngFilter::kNone)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TofDepth, none, PngFilter::kNone)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TofDepth, sub, PngFilter::kSub)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TofDepth, up, PngFilter::kUp)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace gaitbench::datasets
