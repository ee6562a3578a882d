#include "datasets/export/fakenect_export.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "datasets/dataset_reader.h"
#include "datasets/file_util.h"
#include "sim/core/errors.h"
#include "sim/sensors/kinect_timing.h"
#include "sim/sensors/kinect_v1.h"

namespace gaitbench::datasets {

namespace {
constexpr int kWidth = 640;  // the only mode fakenect 0.5.3 replays
constexpr int kHeight = 480;
}  // namespace

void export_fakenect(const DatasetReader& reader, const std::filesystem::path& out,
                     const ExportOptions& options, ExportSummary& summary) {
  const auto sensors = export_detail::image_sensors(reader, options, {"kinect_v1"}, "fakenect");
  if (sensors.size() != 1) {
    std::string ids;
    for (const SensorCalibration* s : sensors) ids += (ids.empty() ? "" : ", ") + s->id;
    throw sim::InputError(
        "--to fakenect: a recording holds one Kinect; choose one with --sensor (" + ids + ")");
  }
  const SensorCalibration& sensor = *sensors.front();
  const int scale = kWidth / sensor.camera.width;
  if (scale * sensor.camera.width != kWidth || scale * sensor.camera.height != kHeight) {
    throw sim::InputError("--to fakenect: sensor " + sensor.id + " is " +
                          std::to_string(sensor.camera.width) + "x" +
                          std::to_string(sensor.camera.height) +
                          "; fakenect replays 640x480 (or an exact fraction of it, doubled)");
  }
  summary.sensors.push_back(sensor.id);

  // Raw disparity of every millimetre value, from the Kinect model (0 -> 2047).
  std::vector<uint16_t> raw_of_mm(65536);
  for (size_t mm = 0; mm < raw_of_mm.size(); ++mm) {
    raw_of_mm[mm] = sim::kinect_raw_from_depth_mm(static_cast<uint16_t>(mm));
  }
  const std::string header = "P5 640 480 65535\n";
  std::string file(header.size() + sizeof(uint16_t) * kWidth * kHeight, '\0');
  std::memcpy(file.data(), header.data(), header.size());
  std::vector<uint16_t> raw(static_cast<size_t>(kWidth) * kHeight);
  const sim::KinectTimingParams timing;  // the simulator's device clock (start 0, 60 MHz)

  // The accelerometer snapshot fakenect-record interleaves with the frames: libfreenect's
  // freenect_raw_tilt_state (int16 x, y, z in counts, 819 per g; int8 motor tilt in half degrees;
  // int32 tilt status), 12 bytes. The mount is still, so it reads gravity alone: its direction
  // in the sensor, taken on the optical axes (x right, y down, z forward; a level Kinect reads
  // about +819 on y in libfreenect). The motor is level and stopped.
  std::string accel(12, '\0');
  {
    const Eigen::Vector3d down = sensor.X_MS.linear().transpose() * Eigen::Vector3d(0, 0, -1);
    for (int a = 0; a < 3; ++a) {
      const auto counts = static_cast<int16_t>(std::lround(819.0 * down[a]));
      std::memcpy(accel.data() + 2 * a, &counts, sizeof(counts));
    }
  }
  const std::vector<FrameRecord> frames = reader.read_frames(sensor.id);
  const auto period_ns = static_cast<int64_t>(std::llround(1e9 / sensor.rate_hz));
  std::string index;
  sim::DepthImageMm depth;
  int64_t done = 0;
  for (const FrameRecord& frame : frames) {
    reader.read_depth(sensor.id, frame, depth);
    if (depth.width() != sensor.camera.width || depth.height() != sensor.camera.height) {
      throw sim::InputError(reader.depth_path(sensor.id, frame).string() + ": " +
                            std::to_string(depth.width()) + "x" + std::to_string(depth.height()) +
                            ", intrinsics.json says " + std::to_string(sensor.camera.width) + "x" +
                            std::to_string(sensor.camera.height));
    }
    for (int v = 0; v < kHeight; ++v) {
      const uint16_t* src = depth.row(v / scale);
      uint16_t* dst = raw.data() + static_cast<size_t>(v) * kWidth;
      for (int u = 0; u < kWidth; ++u) dst[u] = raw_of_mm[src[u / scale]];
    }
    std::memcpy(file.data() + header.size(), raw.data(), raw.size() * sizeof(uint16_t));
    // fakenect's record names files "%c-%f-%u.%s" and parses them back with "%c-%lf-%u".
    char name[96];
    std::snprintf(name, sizeof(name), "d-%f-%u.pgm", frame.t.seconds(),
                  static_cast<unsigned>(sim::kinect_device_ticks(timing, frame.t)));
    write_file_atomic(out / name, file);
    export_detail::count_file(summary, out / name);
    index += name;
    index += '\n';
    // The snapshot after the frame, half way to the next (a period after the last one, so a
    // program has time to take the last frame before the replay ends).
    const sim::Stamp next =
        &frame != &frames.back() ? (&frame)[1].t : sim::Stamp::from_ns(frame.t.ns + 2 * period_ns);
    const sim::Stamp snapshot = sim::Stamp::from_ns((frame.t.ns + next.ns) / 2);
    std::snprintf(name, sizeof(name), "a-%f-%u.dump", snapshot.seconds(),
                  static_cast<unsigned>(sim::kinect_device_ticks(timing, frame.t)));
    write_file_atomic(out / name, accel);
    export_detail::count_file(summary, out / name);
    index += name;
    index += '\n';
    ++summary.items;
    export_detail::progress(options, ++done, static_cast<int64_t>(frames.size()));
  }
  write_file_atomic(out / "INDEX.txt", index);
  export_detail::count_file(summary, out / "INDEX.txt");
  summary.files.push_back("INDEX.txt");
}

}  // namespace gaitbench::datasets
