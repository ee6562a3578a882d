#pragma once
// The ground truth of a recorded dataset at the frames of one of its image sensors: joints and
// visibility from sensors/<id>/frames.csv, angles from gt/angles.csv interpolated at the frame
// times, events and strides from gt/.

#include <string>

#include "bench/metrics/sequence.h"
#include "datasets/dataset_reader.h"

namespace gaitbench::bench {

// `sensor_id` empty: the first image sensor of the scene. Throws sim::InputError when there is no
// such sensor or it has no frames.
SequenceTruth truth_from_dataset(const datasets::DatasetReader& reader,
                                 const std::string& sensor_id = "");

}  // namespace gaitbench::bench
