#pragma once
// Tracker runs for the report tests: the real simulator on a shipped scene gives the truth and the
// depth frames; the "tracker" is the truth plus seeded Gaussian noise and dropout (what
// perturbed_oracle does), with seeded latencies, so every section of the report has data.

#include <nlohmann/json.hpp>
#include <string>

#include "bench/harness/report.h"

namespace gaitbench::bench {

struct FixtureOptions {
  std::string scene = "rollator_kinect_feet.yaml";
  double duration_s = 3.0;
  std::string tracker = "perturbed_oracle";
  bool reference = true;
  double sigma_m = 0.02;  // per-axis noise on every joint
  double dropout = 0.05;  // share of joints left empty
  double angle_sigma_deg = 2.0;
  double latency_ms = 4.0;  // median of the seeded latencies
  int strip_every = 20;     // keep every N-th depth frame for the strip
  uint64_t seed = 7;
};

// The run and a results.json of it in the contract's shape.
ReportEntry simulated_entry(const FixtureOptions& options = {});

}  // namespace gaitbench::bench
