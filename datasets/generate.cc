#include "datasets/generate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "datasets/dataset_writer.h"
#include "datasets/file_util.h"
#include "datasets/frame_pipeline.h"
#include "sim/core/errors.h"
#include "sim/scene/scene_writer.h"
#include "sim/scene/simulator.h"

namespace gaitbench::datasets {
namespace {

namespace fs = std::filesystem;

uintmax_t directory_bytes(const fs::path& dir) {
  uintmax_t total = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it->is_regular_file(ec)) total += it->file_size(ec);
  }
  return total;
}

std::string human_bytes(uintmax_t bytes) {
  char text[32];
  if (bytes >= (1u << 30)) {
    std::snprintf(text, sizeof(text), "%.2f GiB", static_cast<double>(bytes) / (1u << 30));
  } else {
    std::snprintf(text, sizeof(text), "%.1f MiB", static_cast<double>(bytes) / (1u << 20));
  }
  return text;
}

class Progress {
 public:
  Progress(bool enabled, int64_t total) : enabled_(enabled), total_(total) {}
  void update(int64_t done, double elapsed_s) {
    if (!enabled_ || (done != total_ && elapsed_s - last_s_ < 0.25)) return;
    last_s_ = elapsed_s;
    const double rate = elapsed_s > 0 ? static_cast<double>(done) / elapsed_s : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
    std::fprintf(stderr, "\r%lld/%lld frames  %.1f frames/s  ETA %.0f s   ",
                 static_cast<long long>(done), static_cast<long long>(total_), rate, eta);
    if (done == total_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  int64_t total_;
  double last_s_ = -1.0;
};

}  // namespace

double GenerateSummary::frames_per_second() const {
  int64_t total = 0;
  for (const auto& [id, n] : frames) total += n;
  for (const auto& [id, n] : keypoint_frames) total += n;
  return wall_s > 0 ? static_cast<double>(total) / wall_s : 0.0;
}

std::string GenerateSummary::brief() const {
  std::ostringstream s;
  int64_t total = 0;
  for (const auto& [id, n] : frames) total += n;
  for (const auto& [id, n] : keypoint_frames) total += n;
  int64_t total_readings = 0;
  for (const auto& [id, n] : readings) total_readings += n;
  char line[320];
  std::snprintf(line, sizeof(line),
                "%s: %lld frames from %zu camera(s) and %lld readings from %zu scalar sensor(s), "
                "%.2f s simulated in %.2f s (%.1fx real time), %s in %s",
                scene.c_str(), static_cast<long long>(total),
                frames.size() + keypoint_frames.size(), static_cast<long long>(total_readings),
                readings.size(), duration_s, wall_s, real_time_factor(), human_bytes(bytes).c_str(),
                out.string().c_str());
  return line;
}

std::string GenerateSummary::full() const {
  std::ostringstream s;
  s << brief() << "\n";
  s << "  " << (out / "manifest.json").string() << "   what the dataset holds (written last)\n";
  s << "  " << (out / "scene.yaml").string() << "      the resolved scene (seed " << seed
    << "); generating from it reproduces this directory\n";
  s << "  " << (out / "gt/joints.csv").string() << "   " << ground_truth_samples
    << " ground-truth samples of 23 joints and the centre of mass, world frame, metres\n";
  s << "  " << (out / "gt/angles.csv").string() << "   the joint angles of CONTRACTS.md, degrees\n";
  s << "  " << (out / "gt/rollator.csv").string() << " the rollator pose X_WR\n";
  s << "  " << (out / "gt/events.csv").string()
    << "   heel strikes and toe-offs from foot-floor contact\n";
  s << "  " << (out / "gt/strides.csv").string()
    << "  per-stride lengths, widths, times, stance and cadence\n";
  for (const auto& [id, n] : frames) {
    const fs::path dir = out / "sensors" / id;
    s << "  " << dir.string() << "/   " << n
      << " frames: depth/NNNNNN.png (16-bit mm), labels/NNNNNN.png (part ids), frames.csv "
         "(joints in the rollator frame, visibility), intrinsics.json, extrinsics.json\n";
  }
  for (const auto& [id, n] : readings) {
    s << "  " << (out / "sensors" / id / "readings.csv").string() << "   " << n << " readings\n";
  }
  for (const auto& [id, n] : keypoint_frames) {
    s << "  " << (out / "sensors" / id).string() << "/   " << n
      << " frames: keypoints.csv (BODY_25 u, v, confidence), keypoints_gt.csv (exact, "
         "visibility), frames.csv, preview/ and openpose/ when asked for\n";
  }
  return s.str();
}

GenerateSummary generate_dataset(sim::Scene scene, const GenerateOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.duration_s) {
    if (!(*options.duration_s > 0)) throw sim::InputError("--duration: must be > 0");
    scene.duration_s = *options.duration_s;
  }
  if (options.frames) {
    if (*options.frames <= 0) throw sim::InputError("--frames: must be > 0");
    double fastest = 0.0;
    // Frames of the fastest camera: the readings of IR rangers and odometers are not frames.
    for (const sim::SensorSpec& s : scene.sensors) {
      if (s.type != "ir_sharp" && s.type != "wheel_odometer")
        fastest = std::max(fastest, s.rate_hz);
    }
    if (fastest <= 0.0) fastest = scene.gt_rate_hz;
    // Just past the last frame's time, so exactly N frames fall in [0, duration).
    scene.duration_s = (static_cast<double>(*options.frames) - 0.5) / fastest;
  }
  sim::SimulatorOptions sim_options;
  sim_options.noise = options.noise;
  sim::Simulator simulator(scene, sim_options);
  // Mesh targets travel with the dataset (DIR/targets/), so its scene.yaml regenerates it from
  // anywhere.
  sim::Scene written = simulator.scene();
  std::vector<std::pair<fs::path, std::string>> meshes;  // source, name under DIR/targets/
  for (sim::TargetSpec& t : written.targets) {
    if (t.type != "mesh") continue;
    fs::path source = t.file;
    if (source.is_relative() && !written.source_file.empty()) {
      source = fs::path(written.source_file).parent_path() / source;
    }
    const std::string name = std::to_string(meshes.size()) + source.extension().string();
    meshes.emplace_back(source, name);
    t.file = "targets/" + name;
  }
  const std::string scene_yaml = sim::scene_to_yaml(written);

  DatasetWriterOptions writer_options;
  writer_options.png.compression_level = options.png_compression;
  DatasetWriter writer(options.out, simulator, scene_yaml, writer_options);
  for (const auto& [source, name] : meshes) {
    make_directories(options.out / "targets");
    std::error_code ec;
    fs::copy_file(source, options.out / "targets" / name, fs::copy_options::overwrite_existing, ec);
    if (ec) {
      throw sim::RuntimeFailure((options.out / "targets" / name).string() +
                                ": cannot copy the mesh target: " + ec.message());
    }
  }

  // Every output in time order: ground truth samples and each sensor's frames.
  struct Event {
    sim::Stamp t;
    int stream;  // -1 = ground truth, else depth sensor index
    int64_t index;
  };
  std::vector<Event> events;
  const int64_t gt_count = simulator.ground_truth_count();
  for (int64_t i = 0; i < gt_count; ++i) events.push_back({simulator.ground_truth_time(i), -1, i});
  int64_t total_frames = 0;
  const auto& sensors = simulator.depth_sensors();
  for (size_t s = 0; s < sensors.size(); ++s) {
    for (int64_t i = 0; i < sensors[s].frame_count; ++i) {
      const std::optional<sim::Stamp> t = simulator.depth_frame_time(s, i);
      if (!t) continue;  // dropped before it reached the host
      events.push_back({*t, static_cast<int>(s), i});
      ++total_frames;
    }
  }
  const auto& scalars = simulator.scalar_sensors();
  constexpr int kScalarBase = 1 << 20;  // stream ids of scalar sensors: kScalarBase + index
  for (size_t s = 0; s < scalars.size(); ++s) {
    for (int64_t i = 0; i < scalars[s].reading_count; ++i) {
      events.push_back({simulator.scalar_time(s, i), kScalarBase + static_cast<int>(s), i});
    }
  }
  const auto& rgbs = simulator.rgb_sensors();
  constexpr int kRgbBase = 1 << 21;  // stream ids of RGB cameras: kRgbBase + index
  for (size_t s = 0; s < rgbs.size(); ++s) {
    for (int64_t i = 0; i < rgbs[s].frame_count; ++i) {
      events.push_back({simulator.rgb_frame_time(s, i), kRgbBase + static_cast<int>(s), i});
      ++total_frames;
    }
  }
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    return a.t != b.t ? a.t < b.t : a.stream < b.stream;
  });

  Progress progress(options.progress, total_frames);
  sim::MotionState state;
  sim::ScalarReading reading;
  sim::RgbFrame rgb_frame;
  FramePipeline pipeline(writer, options.threads);
  int64_t frames_done = 0;
  for (const Event& e : events) {
    if (e.stream < 0) {
      simulator.motion_at(e.t, state);
      writer.write_ground_truth(e.t, state);
      continue;
    }
    if (e.stream >= kRgbBase) {
      const auto s = static_cast<size_t>(e.stream - kRgbBase);
      simulator.render_rgb_frame(s, e.index, rgb_frame, writer.rgb_wants_preview(s, e.index));
      writer.write_rgb_frame(s, rgb_frame);
      progress.update(
          ++frames_done,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      continue;
    }
    if (e.stream >= kScalarBase) {
      simulator.read_scalar(static_cast<size_t>(e.stream - kScalarBase), e.index, reading);
      writer.write_scalar_reading(static_cast<size_t>(e.stream - kScalarBase), reading);
      continue;
    }
    sim::DepthFrame& frame = pipeline.acquire();
    simulator.render_depth_frame(static_cast<size_t>(e.stream), e.index, frame);
    pipeline.submit(static_cast<size_t>(e.stream));
    ++frames_done;
    progress.update(
        frames_done,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  pipeline.finish();
  const std::vector<sim::GaitEvent> gait_events = simulator.gait_events();
  writer.write_gait(gait_events, simulator.strides(gait_events));
  writer.finish();

  GenerateSummary summary;
  summary.out = options.out;
  summary.scene = simulator.scene().name;
  summary.seed = simulator.scene().seed;
  summary.duration_s = simulator.scene().duration_s;
  summary.ground_truth_samples = gt_count;
  for (size_t s = 0; s < sensors.size(); ++s) {
    summary.frames.emplace_back(sensors[s].id, writer.frames_written(s));
  }
  for (const auto& s : scalars) summary.readings.emplace_back(s.id, s.reading_count);
  for (size_t s = 0; s < rgbs.size(); ++s) {
    summary.keypoint_frames.emplace_back(rgbs[s].id, writer.rgb_frames_written(s));
  }
  summary.bytes = directory_bytes(options.out);
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace gaitbench::datasets
