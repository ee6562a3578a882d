#pragma once
// estimates.csv and events.csv (CONTRACTS.md "Estimates"): what any tracker, in any language,
// hands to gaitbench score.
//   estimates.csv: t_s, then any of <joint>_x, _y, _z (rollator frame, m; all three or none) and
//                  any angle by name (deg); an empty cell = not estimated in that frame.
//   events.csv:    t_s, side (l|r), event (heel_strike|toe_off).
// Errors are one-line sim::InputErrors naming file:line (and the column): an unknown column, a
// joint with only some of its axes, a bad number, a duplicate t_s, a joint half empty in a row.

#include <filesystem>
#include <string>
#include <vector>

#include "bench/metrics/sequence.h"

namespace gaitbench::bench {

// `name` is how messages call the file (default: the path).
std::vector<EstimateRow> read_estimates_csv(const std::filesystem::path& path,
                                            const std::string& name = "");
std::vector<sim::GaitEvent> read_events_csv(const std::filesystem::path& path,
                                            const std::string& name = "");

// Writes the joints and angles any row estimated (columns in CONTRACTS.md order), t_s with 9
// decimals, positions with 6 (a micrometre), angles with 6; atomic. Throws sim::RuntimeFailure on a
// write error.
void write_estimates_csv(const std::filesystem::path& path, const std::vector<EstimateRow>& rows);
void write_events_csv(const std::filesystem::path& path, const std::vector<sim::GaitEvent>& events);

}  // namespace gaitbench::bench
