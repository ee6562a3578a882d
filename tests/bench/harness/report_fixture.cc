#include "report_fixture.h"

#include <algorithm>
#include <cmath>

#include "sim/core/random.h"
#include "sim/motion/joint_angles.h"
#include "sim/scene/scene_loader.h"
#include "sim/scene/simulator.h"

namespace gaitbench::bench {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

nlohmann::json stats_json(std::vector<double> e) {
  nlohmann::json j;
  j["n"] = e.size();
  if (e.empty()) return j;
  std::sort(e.begin(), e.end());
  double sum = 0, sq = 0;
  for (double v : e) sum += v, sq += v * v;
  const double n = static_cast<double>(e.size());
  const double mean = sum / n;
  j["mean_mm"] = mean;
  j["std_mm"] = std::sqrt(std::max(0.0, sq / n - mean * mean));
  j["rmse_mm"] = std::sqrt(sq / n);
  j["median_mm"] = e[e.size() / 2];
  j["p95_mm"] = e[static_cast<size_t>(0.95 * (n - 1))];
  return j;
}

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
  std::vector<std::vector<double>> errors(sim::kJointCount);
  int expected = 0, given = 0;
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
      if (t.visible[ju]) ++expected;
      if (dropped) continue;
      row.p_RJ[ju] = t.p_RJ[ju] + noise;
      if (t.visible[ju]) {
        ++given;
        errors[ju].push_back(noise.norm() * 1000.0);
      }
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

  // results.json in the contract's shape (figures from the noise drawn above).
  nlohmann::json& r = entry.results;
  r["tracker"] = o.tracker;
  r["reference"] = o.reference;
  r["scene"] = scene.name;
  r["seed"] = scene.seed;
  r["sensor"] = info.id;
  r["gaitbench_version"] = "test";
  r["frames"] = {{"total", run.truth.frames.size()},
                 {"estimated", run.estimates.rows.size()},
                 {"detection_rate", expected > 0 ? double(given) / expected : 0.0}};
  std::vector<double> all;
  for (int j = 0; j < sim::kJointCount; ++j) {
    const auto& e = errors[static_cast<size_t>(j)];
    if (e.empty()) continue;
    r["joints"][std::string(sim::joint_name(static_cast<sim::Joint>(j)))] = stats_json(e);
    all.insert(all.end(), e.begin(), e.end());
  }
  const nlohmann::json a = stats_json(all);
  r["mpjpe_mm"] = a.value("mean_mm", 0.0);
  r["pa_mpjpe_mm"] = a.value("mean_mm", 0.0) * 0.8;
  const auto within = [&](double mm) {
    return all.empty()
               ? 0.0
               : double(std::count_if(all.begin(), all.end(), [&](double v) { return v <= mm; })) /
                     double(all.size());
  };
  r["pck"] = {{"50mm", within(50)}, {"100mm", within(100)}};
  for (const char* angle : {"knee_flexion_l", "knee_flexion_r", "ankle_dorsiflexion_l"}) {
    r["angles"][angle] = {{"n", run.truth.frames.size()},
                          {"mae_deg", 1.6},
                          {"rmse_deg", 2.0},
                          {"bias_deg", 0.5},
                          {"cycles",
                           {{"n", 2},
                            {"max_mae_deg", 1.1},
                            {"min_mae_deg", 0.9},
                            {"rom_mae_deg", 1.4},
                            {"max_signed_deg", 0.6},
                            {"min_signed_deg", 0.4},
                            {"rom_signed_deg", nullptr}}}};
  }
  r["gait"]["step_length_m"] = {{"n", 3}, {"mae", 0.012}, {"bias", -0.004}};
  r["events"]["heel_strike"] = {{"n", 4}, {"recall", 1.0}, {"precision", 1.0}, {"mae_ms", 8.0}};
  std::vector<double> ms;
  for (const LatencySample& l : run.latency) ms.push_back(l.ms);
  std::sort(ms.begin(), ms.end());
  const auto q = [&](double p) { return ms[static_cast<size_t>(p * double(ms.size() - 1))]; };
  r["latency_ms"] = {{"n", ms.size()}, {"mean", q(0.5)}, {"median", q(0.5)},
                     {"p95", q(0.95)}, {"p99", q(0.99)}, {"max", ms.back()}};
  r["budget_ms"] = run.budget_ms;
  return entry;
}

}  // namespace gaitbench::bench
