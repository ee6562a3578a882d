#include "algorithms/tracker_params.h"

#include <cmath>
#include <cstdlib>

#include "sim/core/errors.h"

namespace gaitbench::algorithms {

TrackerSpec parse_tracker_spec(const std::string& text) {
  TrackerSpec spec;
  const size_t colon = text.find(':');
  spec.name = text.substr(0, colon);
  if (spec.name.empty()) throw sim::InputError("--tracker " + text + ": no tracker name");
  if (colon == std::string::npos) return spec;
  const std::string rest = text.substr(colon + 1);
  size_t begin = 0;
  while (begin <= rest.size()) {
    size_t end = rest.find(',', begin);
    if (end == std::string::npos) end = rest.size();
    const std::string pair = rest.substr(begin, end - begin);
    const size_t eq = pair.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw sim::InputError("--tracker " + text + ": '" + pair + "' is not KEY=VALUE");
    }
    const std::string key = pair.substr(0, eq);
    if (!spec.params.emplace(key, pair.substr(eq + 1)).second) {
      throw sim::InputError("--tracker " + text + ": " + key + " given twice");
    }
    begin = end + 1;
  }
  return spec;
}

double param_double(const TrackerParams& params, const std::string& tracker,
                    const std::string& key) {
  const auto it = params.find(key);
  if (it == params.end()) throw sim::InputError("tracker " + tracker + ": " + key + ": not set");
  const char* begin = it->second.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (it->second.empty() || end == begin || *end != '\0' || !std::isfinite(value)) {
    throw sim::InputError("tracker " + tracker + ": " + key + ": not a number, got '" + it->second +
                          "'");
  }
  return value;
}

}  // namespace gaitbench::algorithms
