#pragma once
// What a dataset directory holds and whether it is whole: the manifest's account checked against
// the files themselves (every frame file listed exists and decodes, CSV rows have their header's
// columns, counts agree, the small files match the manifest's checksums). A damaged dataset is
// described, never crashed on.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace gaitbench::datasets {

struct SensorSummary {
  std::string id;
  std::string type;
  int64_t frames = 0;  // rows of frames.csv or readings.csv
};

struct DatasetInfo {
  std::filesystem::path dir;
  bool has_manifest = false;
  bool complete = false;  // the manifest says so and every check passed
  std::string scene;
  uint64_t seed = 0;
  double duration_s = 0.0;
  int64_t ground_truth_samples = 0;
  std::vector<SensorSummary> sensors;
  std::vector<std::string> problems;  // one line each: "sensors/k/depth/000003.png: damaged PNG"

  std::string report() const;
};

struct InspectOptions {
  // Decode every frame PNG (slow on big datasets; catches any damage through PNG's CRCs). When
  // false, only that each one is there and ends whole (truncation).
  bool decode_images = true;
};

// Throws sim::InputError when `dir` is not a dataset directory at all.
DatasetInfo inspect_dataset(const std::filesystem::path& dir, const InspectOptions& options = {});

}  // namespace gaitbench::datasets
