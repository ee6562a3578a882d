#include "sim/sensors/sensor_catalog.h"

#include <array>

#include "sim/sensors/ir_sharp.h"
#include "sim/sensors/keypoint_detector.h"
#include "sim/sensors/kinect_v1.h"
#include "sim/sensors/tof_sr4000.h"
#include "sim/sensors/wheel_odometer.h"

namespace gaitbench::sim {
namespace {

constexpr std::array<SensorTypeInfo, 5> kSensorTypes = {{
    {"kinect_v1",
     "Kinect v1 structured-light depth camera: 640x480 or 320x240 at 30 Hz, f = 580 px, range "
     "0.8-4.0 m (near mode 0.4-3.0 m); depth in mm and part labels",
     true},
    {"tof_sr4000",
     "SwissRanger SR4000 time-of-flight camera: 176x144, 43.6 x 34.6 deg, 30 MHz (5 m wrap), "
     "amplitude-dependent noise, mixed pixels; depth in mm and amplitude",
     true},
    {"ir_sharp",
     "Sharp GP2Y0A02YK0F infrared ranger: 20-150 cm, voltage curve with fold-back, 10-bit ADC, "
     "38 ms period; a cone of rays into the Bullet world",
     true},
    {"rgb_camera",
     "RGB webcam with an OpenPose-like BODY_25 keypoint detector: 1280x720 at 60 Hz, lens "
     "distortion; keypoints (u, v, confidence) with occlusion drops, misses and left/right swaps, "
     "flat-shaded colour previews",
     true},
    {"wheel_odometer",
     "Rear-wheel encoders of the rollator: ticks left and right from the wheels' rotation, "
     "1024 counts per revolution",
     true},
}};

}  // namespace

std::span<const SensorTypeInfo> sensor_types() { return kSensorTypes; }

const SensorTypeInfo* find_sensor_type(std::string_view type) {
  for (const SensorTypeInfo& info : kSensorTypes) {
    if (info.type == type) return &info;
  }
  return nullptr;
}

std::span<const std::string_view> noise_effect_names(std::string_view type) {
  if (type == "kinect_v1") return KinectV1Noise::kNames;
  if (type == "tof_sr4000") return TofSr4000Effects::kNames;
  if (type == "ir_sharp") return IrSharpEffects::kNames;
  if (type == "wheel_odometer") return wheel_odometer_noise_effects();
  if (type == "rgb_camera") return KeypointDetectorEffects::kNames;
  return {};
}

}  // namespace gaitbench::sim
