// Export of the reference Kinect scene (60 frames, 2 s) to every format, from a dataset
// generated once: frames (or ground-truth samples) per second and megabytes written.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "datasets/export/export.h"
#include "datasets/generate.h"
#include "sim/scene/scene_loader.h"

namespace {

namespace fs = std::filesystem;
using gaitbench::datasets::ExportFormat;

const fs::path& dataset() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / "gaitbench_export_benchmark_dataset";
    fs::remove_all(d);
    gaitbench::datasets::GenerateOptions options;
    options.out = d;
    options.frames = 60;
    gaitbench::datasets::generate_dataset(
        gaitbench::sim::load_scene(std::string(GAITBENCH_SOURCE_DIR) +
                                   "/scenes/rollator_kinect_feet.yaml"),
        options);
    return d;
  }();
  return dir;
}

void BM_Export(benchmark::State& state) {
  const auto format = static_cast<ExportFormat>(state.range(0));
  state.SetLabel(std::string(gaitbench::datasets::export_format_name(format)));
  const fs::path out = fs::temp_directory_path() / "gaitbench_export_benchmark_out";
  int64_t items = 0;
  double bytes = 0;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(out);
    state.ResumeTiming();
    const auto summary = gaitbench::datasets::export_dataset(dataset(), format, out);
    items += summary.items;
    bytes += static_cast<double>(summary.bytes);
  }
  state.counters["items_per_s"] =
      benchmark::Counter(static_cast<double>(items), benchmark::Counter::kIsRate);
  state.counters["MB_written"] = bytes / 1e6 / static_cast<double>(state.iterations());
  fs::remove_all(out);
}
BENCHMARK(BM_Export)
    ->DenseRange(static_cast<int>(ExportFormat::kFakenect),
                 static_cast<int>(ExportFormat::kWebDataset))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
