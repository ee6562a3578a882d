// End-to-end generation of the reference Kinect scene (640x480, GT, PNG to disk): frames per
// second and the real-time factor against the DESIGN.md budget of 10x real time on 2 cores, with
// the frame pipeline's worker and without.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "datasets/generate.h"
#include "sim/scene/scene_loader.h"

namespace {

namespace fs = std::filesystem;

void BM_GenerateRollatorKinectFeet(benchmark::State& state) {
  const gaitbench::sim::Scene scene = gaitbench::sim::load_scene(
      std::string(GAITBENCH_SOURCE_DIR) + "/scenes/rollator_kinect_feet.yaml");
  const fs::path root = fs::temp_directory_path() / "gaitbench_generate_benchmark";
  int64_t frames = 0;
  double simulated_s = 0;
  double wall_s = 0;
  int run = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const fs::path out = root / std::to_string(run++);
    fs::remove_all(out);
    state.ResumeTiming();
    gaitbench::datasets::GenerateOptions options;
    options.out = out;
    options.frames = state.range(0);
    options.threads = static_cast<int>(state.range(1));
    const auto summary = gaitbench::datasets::generate_dataset(scene, options);
    frames += summary.frames[0].second;
    simulated_s += summary.duration_s;
    wall_s += summary.wall_s;
    state.PauseTiming();
    fs::remove_all(out);
    state.ResumeTiming();
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] = simulated_s / wall_s;
  fs::remove_all(root);
}
// Args: frames, threads (1: everything on one thread; 2: encoding and writing on a worker).
BENCHMARK(BM_GenerateRollatorKinectFeet)
    ->ArgNames({"frames", "threads"})
    ->Args({60, 1})
    ->Args({60, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
