#pragma once
// Tracker parameters from the command line: `--tracker NAME:KEY=VALUE,KEY=VALUE` (CONTRACTS.md).
// The registry checks the keys against the tracker's declared TrackerParamInfo list (an unknown key
// is an InputError listing the tracker's parameters), fills the defaults, and hands the complete
// map to the tracker's factory, which reads its values with the helpers below.

#include <map>
#include <string>

namespace gaitbench::algorithms {

using TrackerParams = std::map<std::string, std::string>;  // key -> value, as typed

struct TrackerSpec {
  std::string name;
  TrackerParams params;  // only what the user set
};

// "perturbed_oracle:sigma_m=0.02,dropout=0.1" -> {perturbed_oracle, {sigma_m: 0.02, dropout: 0.1}}.
// Throws sim::InputError for an empty name, a pair without '=', or a key given twice.
TrackerSpec parse_tracker_spec(const std::string& text);

// The value of `key` as a number; sim::InputError naming the tracker and key when missing or not a
// number.
double param_double(const TrackerParams& params, const std::string& tracker,
                    const std::string& key);

}  // namespace gaitbench::algorithms
