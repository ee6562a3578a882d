#pragma once
// The resolved scene: every key of a scene file (CONTRACTS.md), defaults filled in, validated.
// scene_loader.h turns YAML into this; scene_writer.h turns it back into YAML, such that loading
// the written YAML gives the same Scene (and so the same dataset, bit for bit).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/motion/gait_path.h"

namespace gaitbench::sim {

struct SubjectSpec {
  bool present = true;       // false for sensor checks: a sensor and its targets, nobody there
  std::string sex = "male";  // male | female (de Leva 1996 tables)
  double height_m = 1.75;    // body height, m
  double mass_kg = 75.0;     // body mass, kg

  bool operator==(const SubjectSpec&) const = default;  // field by field (tests, round trips)
};

struct MotionSpec {
  // rollator_walk | overground_walk | treadmill_walk | treadmill_run | seated_reach | static
  std::string type = "rollator_walk";
  double speed_mps = 0.8;             // m/s; walker users 0.5-1.1 (Lindemann 2016)
  std::optional<double> cadence_spm;  // steps/min; derived from speed and height when absent
  double step_width_m = 0.12;         // m, between the ankle centres
  std::string pattern = "normal";     // one of the ten patterns of CONTRACTS.md, or normal
  double severity = 1.0;              // 0..1, strength of the pattern
  double variability = 0.0;           // stride-to-stride coefficient of variation
  // The path walked overground, from the start along +x: a list of {straight_m} and
  // {turn_deg, radius_m} segments (sim/motion/gait_path.h); empty = straight on.
  std::vector<PathSegment> path;

  bool operator==(const MotionSpec&) const = default;  // field by field (tests, round trips)
};

struct RollatorSpec {
  bool present = true;
  double length_m = 0.62;         // rear to front wheel axle distance
  double width_m = 0.58;          // between the wheel mid-planes (track)
  double handle_height_m = 0.88;  // handle grip centre above the floor
  double wheel_radius_m = 0.10;   // all four wheels
  double tube_radius_m = 0.0125;  // frame tube (25 mm tube)
  // Distance from the rollator frame origin (between the rear wheels) back to the subject's pelvis.
  double subject_distance_m = 0.30;

  bool operator==(const RollatorSpec&) const = default;  // field by field (tests, round trips)
};

struct SensorSpec {
  std::string id;  // the key under sensors:
  std::string type =
      "kinect_v1";  // kinect_v1 | tof_sr4000 | ir_sharp | rgb_camera | wheel_odometer
  std::string mount = "rollator";          // rollator | world
  std::array<double, 3> xyz_m{0, 0, 0};    // position of the sensor body frame in the mount frame
  std::array<double, 3> rpy_deg{0, 0, 0};  // orientation of the body frame (x looks along the view)
  std::array<int, 2> resolution{640, 480};  // px; the sensor's default when absent
  double rate_hz = 30.0;                    // frames per second
  bool noise = true;                        // false: the clean signal (range limits still apply)
  std::optional<double> fx_px;              // focal lengths, px; the sensor's default when absent
  std::optional<double> fy_px;
  std::optional<double> cx_px;  // principal point, px; the image centre when absent
  std::optional<double> cy_px;
  std::optional<std::string> mode;               // kinect_v1: default | near
  std::optional<std::array<double, 2>> range_m;  // min, max reading; the mode's when absent
  // The error of the "calibrated" pose trackers are handed (the ground truth keeps the true one):
  // calibrated X_MB = true X_MB * error, the error in the sensor body frame.
  std::array<double, 3> calibration_error_xyz_m{0, 0, 0};
  std::array<double, 3> calibration_error_rpy_deg{0, 0, 0};

  bool operator==(const SensorSpec&) const = default;  // field by field (tests, round trips)
};

struct TargetSpec {
  std::string type = "plane";   // plane | box | sphere | mesh
  std::string frame = "world";  // world, or a sensor id: pose in that sensor's body frame
  double distance_m = 2.0;      // plane: along the sensor's view axis (frame = a sensor)
  double angle_deg = 0.0;       // plane: turned about the sensor's vertical axis
  std::array<double, 2> plane_size_m{6.0, 6.0};  // plane: edge lengths
  std::array<double, 3> size_m{0.2, 0.2, 0.2};   // box: edges
  double radius_m = 0.1;                         // sphere
  std::string file;                              // mesh: OBJ file, relative to the scene file
  double scale = 1.0;                            // mesh
  std::array<double, 3> xyz_m{0, 0, 0};          // box, sphere, mesh: position in `frame`
  std::array<double, 3> rpy_deg{0, 0, 0};

  bool operator==(const TargetSpec&) const = default;  // field by field (tests, round trips)
};

struct Scene {
  std::string name = "unnamed";
  std::string source_file;  // where it was loaded from ("" when built in code); not written
  uint64_t seed = 1;
  double duration_s = 10.0;   // s
  double gt_rate_hz = 100.0;  // Hz, ground-truth sampling
  bool floor = true;          // a floor plane at z = 0
  SubjectSpec subject;
  MotionSpec motion;
  RollatorSpec rollator;
  std::vector<SensorSpec> sensors;  // in file order
  std::vector<TargetSpec> targets;

  const SensorSpec* find_sensor(const std::string& id) const;

  // Field by field, source_file included (compare a copy with it cleared to ignore it).
  bool operator==(const Scene&) const = default;
};

}  // namespace gaitbench::sim
