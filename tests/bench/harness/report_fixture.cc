#include "report_fixture.h"

#include <cmath>

#include "bench/metrics/results_json.h"
#include "bench/metrics/score.h"
#include "sim/core/random.h"
#include "sim/motion/joint_angles.h"
#include "sim/scene/scene_loader.h"
#include "sim/scene/simulator.h"

namespace gaitbench::bench {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

}  // namespace

ReportEntry simulated_entry(const FixtureOptions& o) {
  sim::Scene scene = sim::load_scene(std::string(GAITBENCH_SOURCE_DIR) + "/scenes/" + o.scene,
                                     {"duration_s=" + std::to_string(o.duration_s)});
  sim::Simulator simulator(scene);
  const sim::DepthSensorInfo& info = simulator.depth_sensors().at(0);

  ReportEntry entry;
  TrackerRun& run = entry.run;
  run.tracker = o.tracker;
  run.reference = o.reference;
  run.truth.scene = scene.name;
  run.truth.seed = scene.seed;
  run.truth.sensor_id = info.id;
  run.truth.sensor_type = info.type;
  run.truth.rate_hz = info.rate_hz;
  run.budget_ms = 1000.0 / info.rate_hz / 3.0;
  run.truth.events = simulator.gait_events();
  run.truth.strides = simulator.strides(run.truth.events);

  sim::DepthFrame frame;
  sim::MotionState state;
  for (int64_t i = 0; i < info.frame_count; ++i) {
    const auto stamp = simulator.depth_frame_time(0, i);
    if (!stamp) continue;
    simulator.render_depth_frame(0, i, frame);
    TruthFrame t;
    t.frame = i;
    t.stamp = frame.stamp;
    t.p_RJ = frame.p_RJ;
    t.visible = frame.visible;
    simulator.motion_at(frame.stamp, state);
    sim::compute_joint_angles(state.body, state.X_WR, t.angles_rad);
    run.truth.frames.push_back(t);

    sim::RandomStream rng(o.seed, "report_fixture:" + o.tracker, static_cast<uint64_t>(i));
    EstimateRow row;
    row.stamp = frame.stamp;
    for (int j = 0; j < sim::kJointCount; ++j) {
      const auto ju = static_cast<size_t>(j);
      const bool dropped = rng.bernoulli(o.dropout);
      const Eigen::Vector3d noise(rng.normal(0, o.sigma_m), rng.normal(0, o.sigma_m),
                                  rng.normal(0, o.sigma_m));
      if (dropped) continue;
      row.p_RJ[ju] = t.p_RJ[ju] + noise;
    }
    for (int a = 0; a < sim::kAngleCount; ++a) {
      row.angles_deg[static_cast<size_t>(a)] =
          t.angles_rad[static_cast<size_t>(a)] * kRadToDeg + rng.normal(0.5, o.angle_sigma_deg);
    }
    run.estimates.rows.push_back(row);
    // Latency: log-normal about the median, a rare slow call.
    const double ms = o.latency_ms * std::exp(rng.normal(0, 0.25)) * (rng.bernoulli(0.02) ? 3 : 1);
    run.latency.push_back({i, frame.stamp, ms});
    if (i % o.strip_every == 0) {
      StripFrame s;
      s.frame = i;
      s.stamp = frame.stamp;
      s.camera = info.camera;
      s.X_RC = info.X_MC;
      s.depth_mm = frame.depth_mm;
      run.strip.push_back(std::move(s));
    }
  }

  // results.json as `gaitbench run` writes it: the real scorer on this run.
  entry.results = results_to_json(score(run));
  return entry;
}

}  // namespace gaitbench::bench
