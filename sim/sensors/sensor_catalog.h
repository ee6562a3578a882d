#pragma once
// The sensor types gaitbench knows, for `gaitbench list sensors` and for checking scenes.

#include <span>
#include <string_view>

namespace gaitbench::sim {

struct SensorTypeInfo {
  std::string_view type;         // the scene's sensors.<id>.type
  std::string_view description;  // one line
  bool implemented;              // false: accepted by the scene format, not yet simulated
};

std::span<const SensorTypeInfo> sensor_types();
const SensorTypeInfo* find_sensor_type(std::string_view type);

// The noise effects of a sensor type, each switchable by name in a scene
// (sensors.<id>.noise_effects.<name>: false); empty for an unknown type or one without effects.
std::span<const std::string_view> noise_effect_names(std::string_view type);

}  // namespace gaitbench::sim
