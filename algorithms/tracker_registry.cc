#include "algorithms/tracker_registry.h"

#include <stdexcept>

#include "algorithms/legs_feet_kinect/legs_feet_kinect_tracker.h"

namespace gaitbench::algorithms {

void TrackerRegistry::add(TrackerInfo info) {
  if (info.name.empty()) throw std::invalid_argument("tracker name is empty");
  if (find(info.name) != nullptr) {
    throw std::invalid_argument("tracker '" + info.name + "' is registered twice");
  }
  if (!info.make) throw std::invalid_argument("tracker '" + info.name + "' has no factory");
  trackers_.push_back(std::move(info));
}

const TrackerInfo* TrackerRegistry::find(const std::string& name) const {
  for (const TrackerInfo& info : trackers_) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

void register_builtin_trackers(TrackerRegistry& registry) {
  registry.add(legs_feet_kinect::tracker_info());
}

}  // namespace gaitbench::algorithms
