// A results directory written and read back gives the same run and the same figures.

#include "bench/metrics/results_dir.h"

#include <gtest/gtest.h>

#include "../../datasets/test_dir.h"
#include "bench/metrics/results_json.h"
#include "sim/core/errors.h"
#include "synthetic_run.h"

namespace gaitbench::bench {
namespace {

using gaitbench::testing::TestDir;

TEST(ResultsDirTest, RoundTripsRunAndResults) {
  TestDir dir;
  TrackerRun run = testing::synthetic_run(90);
  run.reference = true;
  run.estimates.rows[3].p_RJ[5].reset();
  run.estimates.events = run.truth.events;
  run.truth.strides.push_back({0, 0.3, 1.5, 1.0, 0.5, 0.2, 1.2, 0.6, 100.0});
  for (int i = 0; i < 10; ++i) run.latency.push_back({i, sim::Stamp::of_frame(i, 30.0), 2.5 + i});
  run.budget_ms = 11.1;
  StripFrame s;
  s.frame = 42;
  s.stamp = sim::Stamp::of_frame(42, 30.0);
  s.depth_mm = sim::DepthImageMm(8, 6, 1234);
  s.X_RC.translation() = Eigen::Vector3d(0.45, 0, 0.75);
  run.strip.push_back(s);
  const ScoreReport report = score(run);
  write_results_dir(dir / "out", run, report);
  for (const char* f :
       {"results.json", "estimates.csv", "events.csv", "truth.csv", "truth.json", "gt_events.csv",
        "gt_strides.csv", "latency.csv", "strip/000042.png", "strip/strip.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
  }
  nlohmann::json written;
  const TrackerRun back = read_results_dir(dir / "out", &written);
  EXPECT_EQ(written, results_to_json(report));
  EXPECT_EQ(back.tracker, "test");
  EXPECT_TRUE(back.reference);
  EXPECT_EQ(back.truth.frames.size(), 90u);
  EXPECT_EQ(back.truth.events.size(), run.truth.events.size());
  ASSERT_EQ(back.truth.strides.size(), 1u);
  EXPECT_DOUBLE_EQ(back.truth.strides[0].cadence_spm, 100.0);
  EXPECT_FALSE(back.estimates.rows[3].p_RJ[5]);
  ASSERT_TRUE(back.estimates.events);
  EXPECT_EQ(back.latency.size(), 10u);
  ASSERT_EQ(back.strip.size(), 1u);
  EXPECT_EQ(back.strip[0].depth_mm.at(7, 5), 1234);
  EXPECT_NEAR(back.strip[0].X_RC.translation().z(), 0.75, 1e-12);
  // Scoring the run read back gives the same figures, to the files' precision (positions to a
  // micrometre, angles to a microdegree).
  const ScoreReport again = score(back);
  EXPECT_NEAR(again.mpjpe_mm, report.mpjpe_mm, 1e-3);
  EXPECT_NEAR(again.angles.at("knee_flexion_l").mae_deg, 0.0, 1e-5);
  EXPECT_EQ(again.latency_ms.p95, report.latency_ms.p95);
  EXPECT_EQ(again.events.at("heel_strike").matched, report.events.at("heel_strike").matched);
  // And results.json reads back into the same report.
  EXPECT_EQ(results_to_json(results_from_json(written)), written);

  EXPECT_THROW(read_results_dir(dir / "nothing"), sim::InputError);
}

}  // namespace
}  // namespace gaitbench::bench
