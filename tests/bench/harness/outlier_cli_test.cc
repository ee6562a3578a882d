// `gaitbench run --inject-outliers` through the real program: results.json's "outliers" block, the
// same corrupted frames and verdicts from a recorded dataset as live, the summary line and the
// report, and bad options refused with exit 2.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "../../datasets/test_dir.h"
#include "../run_gaitbench.h"

namespace gaitbench::bench {
namespace {

using gaitbench::testing::run;
using gaitbench::testing::slurp;
using gaitbench::testing::TestDir;
using nlohmann::json;

json results(const std::filesystem::path& dir) { return json::parse(slurp(dir / "results.json")); }

TEST(OutlierCliTest, DatasetRunCorruptsAndJudgesTheSameFramesAsLive) {
  TestDir dir;
  auto r = run(
      dir, "generate rollator_kinect_feet --duration 2.5 --quiet --out " + (dir / "data").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string trackers =
      " --tracker legs_feet_kinect --tracker legs_feet_kinect:gate_chi2=1e12 --tracker oracle"
      " --inject-outliers 3 --out ";
  r = run(dir, "run --dataset " + (dir / "data").string() + trackers + (dir / "rec").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run(dir, "run rollator_kinect_feet --duration 2.5" + trackers + (dir / "live").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("outliers 3 injected: "), std::string::npos) << r.out;
  for (const char* t : {"legs_feet_kinect", "legs_feet_kinect_2", "oracle"}) {
    const json rec = results(dir / "rec" / t)["outliers"];
    const json live = results(dir / "live" / t)["outliers"];
    ASSERT_TRUE(live.is_object()) << t;
    EXPECT_EQ(live["injected"], 3) << t;
    EXPECT_EQ(live["kind"], "shift");
    EXPECT_EQ(live["depth_m"], 0.08);
    ASSERT_EQ(live["frames"].size(), 3u);
    EXPECT_EQ(live["followed"].get<int>() + live["disturbed"].get<int>() +
                  live["rejected"].get<int>() + live["unaffected"].get<int>(),
              3);
    // Depth PNGs hold the same millimetres the live run hands over: the same verdicts. The jumps
    // agree to the precision of the recorded truth (frames.csv: micrometres), which the rule reads
    // to cap a move at how much worse it made the tracker.
    for (size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(rec["frames"][k]["frame"], live["frames"][k]["frame"]) << t;
      EXPECT_EQ(rec["frames"][k]["outcome"], live["frames"][k]["outcome"]) << t;
      EXPECT_NEAR(rec["frames"][k]["jump_mm"].get<double>(),
                  live["frames"][k]["jump_mm"].get<double>(), 1e-3)
          << t;
    }
  }
  EXPECT_EQ(results(dir / "live/oracle")["outliers"]["followed"], 0);
  // The report shows them.
  const std::string html = slurp(dir / "live/report.html");
  EXPECT_NE(html.find("Corrupted frames"), std::string::npos);
  EXPECT_NE(html.find("outliers followed"), std::string::npos);
}

TEST(OutlierCliTest, ListedFramesAndTheOtherKindsRun) {
  TestDir dir;
  auto r = run(dir,
               "run rollator_kinect_feet --duration 2 --tracker oracle --inject-outlier-frames "
               "35,45 --outlier-kind region --outlier-depth-m 0.15 --quiet --out " +
                   (dir / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json o = results(dir / "o/oracle")["outliers"];
  EXPECT_EQ(o["kind"], "region");
  EXPECT_EQ(o["depth_m"], 0.15);
  ASSERT_EQ(o["frames"].size(), 2u);
  EXPECT_EQ(o["frames"][0]["frame"], 35);
  EXPECT_EQ(o["frames"][1]["frame"], 45);
  r = run(dir,
          "run rollator_kinect_feet --duration 2 --tracker oracle --inject-outliers 2 "
          "--outlier-kind spikes --quiet --out " +
              (dir / "s").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(results(dir / "s/oracle")["outliers"]["kind"], "spikes");
  // Without injection there is no block.
  r = run(dir, "run rollator_kinect_feet --duration 1 --tracker oracle --quiet --out " +
                   (dir / "n").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(results(dir / "n/oracle").contains("outliers"));
}

TEST(OutlierCliTest, BadOptionsAreExitTwoWithOneLine) {
  TestDir dir;
  const std::string base =
      "run rollator_kinect_feet --duration 2 --tracker oracle --out " + (dir / "o").string() + " ";
  for (const std::string& bad :
       {std::string("--outlier-kind noise --inject-outliers 1"),
        std::string("--inject-outlier-frames 40,41"), std::string("--inject-outlier-frames 4000"),
        std::string("--inject-outlier-frames 40,x"), std::string("--inject-outliers 400"),
        std::string("--inject-outliers 1 --inject-outlier-frames 40"),
        std::string("--inject-outliers 1 --outlier-depth-m 0")}) {
    const auto r = run(dir, base + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << bad << ": " << r.err;
  }
}

}  // namespace
}  // namespace gaitbench::bench
