#pragma once
// The tracker interface. A tracker keeps its own state between frames, is reset at the start of
// every sequence, and says which sensors it needs so a run can be refused before it starts.

#include <memory>
#include <string>
#include <vector>

#include "algorithms/estimate.h"
#include "algorithms/frame_set.h"

namespace gaitbench::algorithms {

// A sensor a tracker needs. `type` is a sensor type (kinect_v1, tof_sr4000, ir_sharp, rgb_camera,
// wheel_odometer) or a class of them: "depth_camera" (kinect_v1 or tof_sr4000) or "camera" (any
// depth camera or rgb_camera). The first camera requirement names the scored sensor: the run builds
// one FrameSet per frame of the scene's first sensor that meets it.
struct SensorRequirement {
  std::string type;
  int count = 1;  // how many of that type
};

// Whether a sensor of `sensor_type` meets a requirement of `required` (a type or a class above).
inline bool sensor_meets(const std::string& required, const std::string& sensor_type) {
  const bool depth = sensor_type == "kinect_v1" || sensor_type == "tof_sr4000";
  if (required == "depth_camera") return depth;
  if (required == "camera") return depth || sensor_type == "rgb_camera";
  return required == sensor_type;
}
inline bool is_camera_requirement(const std::string& required) {
  return required == "camera" || required == "depth_camera" || required == "kinect_v1" ||
         required == "tof_sr4000" || required == "rgb_camera";
}

class Tracker {
 public:
  virtual ~Tracker() = default;
  virtual std::string name() const = 0;
  virtual std::vector<SensorRequirement> required_sensors() const = 0;
  // Forget everything learnt from the previous sequence.
  virtual void reset() = 0;
  // One estimate per FrameSet. May throw; the harness reports it as a run-time failure.
  virtual Estimate process(const FrameSet& frames) = 0;
};

}  // namespace gaitbench::algorithms
