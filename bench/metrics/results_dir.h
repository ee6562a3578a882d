#pragma once
// A results directory: one tracker on one sequence, everything the report draws.
//   results.json     the figures (results_json.h)
//   estimates.csv    what the tracker said (estimates_csv.h)
//   events.csv       the tracker's gait events, if it gave any
//   truth.csv        frame, t_s, <joint>_x/_y/_z, <joint>_vis, every angle (deg): the ground truth
//                    at the scored frames
//   gt_events.csv    t_s, side, event: the true events
//   gt_strides.csv   the true strides (gt/strides.csv columns)
//   truth.json       scene, seed, sensor, sensor_type, rate_hz, tracker, reference
//   latency.csv      frame, t_s, latency_ms (gaitbench run only)
//   strip/NNNNNN.png + strip/strip.json  depth frames with intrinsics and X_RC per frame (run only)
// Every file is written atomically; results.json last.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "bench/metrics/score.h"
#include "bench/metrics/sequence.h"

namespace gaitbench::bench {

// Creates `dir` (and parents) and writes the files above. Throws sim::RuntimeFailure on a write
// error.
void write_results_dir(const std::filesystem::path& dir, const TrackerRun& run,
                       const ScoreReport& report);

// Reads a results directory back (the report's input). With `results`, also hands back
// results.json as written. Throws sim::InputError naming the file when one is missing or bad.
TrackerRun read_results_dir(const std::filesystem::path& dir, nlohmann::json* results = nullptr);

}  // namespace gaitbench::bench
