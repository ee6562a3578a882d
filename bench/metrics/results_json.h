#pragma once
// ScoreReport <-> results.json (CONTRACTS.md "results.json": keys fixed, more beside them). NaN
// figures are written as null and read back as NaN. Additions beside the contract: "reference",
// "all_joints", per joint "detection_rate"/"expected"/"estimated", "pa_frames", per angle
// "cycles" as in the contract, "gait_source"/"gait_note", "agreement" {<gait param>: {n, bias,
// sd, loa_low, loa_high, icc}}, per event "detected"/"matched"/"bias_ms", "budget_met",
// "message".

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/metrics/score.h"

namespace gaitbench::bench {

nlohmann::json results_to_json(const ScoreReport& report);
// Throws sim::InputError naming `name` (a file) and the key when a contract key is missing or of
// the wrong type.
ScoreReport results_from_json(const nlohmann::json& j, const std::string& name = "results.json");

// Reads / writes a results.json file (atomic write; InputError on a missing or bad file).
nlohmann::json read_results_json(const std::filesystem::path& path);
void write_results_json(const std::filesystem::path& path, const ScoreReport& report);

}  // namespace gaitbench::bench
