#include "bench/metrics/dataset_truth.h"

#include "sim/core/errors.h"

namespace gaitbench::bench {

SequenceTruth truth_from_dataset(const datasets::DatasetReader& reader,
                                 const std::string& sensor_id) {
  std::string id = sensor_id;
  if (id.empty()) {
    for (const datasets::SensorCalibration& s : reader.sensors()) {
      if (s.has_images) {
        id = s.id;
        break;
      }
    }
    if (id.empty()) {
      throw sim::InputError(reader.dir().string() + ": no image sensor to score against");
    }
  }
  const datasets::SensorCalibration& sensor = reader.sensor(id);
  SequenceTruth truth;
  truth.scene = reader.name();
  truth.seed = reader.seed();
  truth.sensor_id = id;
  truth.sensor_type = sensor.type;
  truth.rate_hz = sensor.rate_hz;
  const std::vector<datasets::FrameRecord> frames = reader.read_frames(id);  // throws if none
  const datasets::GroundTruth gt = reader.read_ground_truth();
  truth.frames.resize(frames.size());
  for (size_t i = 0; i < frames.size(); ++i) {
    TruthFrame& f = truth.frames[i];
    f.frame = frames[i].index;
    f.stamp = frames[i].t;
    f.p_RJ = frames[i].p_RJ;
    f.visible = frames[i].visible;
    if (gt.size() > 0) f.angles_rad = datasets::angles_at(gt, f.stamp);
  }
  truth.events = reader.read_events();
  truth.strides = reader.read_strides();
  return truth;
}

}  // namespace gaitbench::bench
