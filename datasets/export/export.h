#pragma once
// `gaitbench export DIR --to FORMAT --out DIR2`: a complete dataset in a format other tools read.
//   fakenect    a Kinect stream as a libfreenect fakenect recording (fakenect_export.h)
//   pcd         organised point clouds per frame, PCL's format (pcd_export.h)
//   bvh         the ground-truth motion as a BVH skeleton animation (bvh_export.h)
//   trc         OpenSim .trc markers and .mot coordinates (opensim_export.h)
//   webdataset  tar shards of depth, labels and per-frame ground truth (webdataset_export.h)
// DIR2 must be new or empty. Every file is written under a temporary name and renamed into place,
// and DIR2/export.json (what was exported from where) is written last: a directory without it is
// an interrupted export. A failed export removes what it wrote.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gaitbench::datasets {

class DatasetReader;
struct SensorCalibration;

enum class ExportFormat { kFakenect, kPcd, kBvh, kTrc, kWebDataset };

// "fakenect" -> kFakenect ...; nullopt for an unknown name.
std::optional<ExportFormat> export_format_from_name(std::string_view name);
std::string_view export_format_name(ExportFormat format);

struct ExportOptions {
  std::optional<std::string> sensor;     // --sensor: the one sensor to export
  uint64_t shard_bytes = 1'000'000'000;  // webdataset: a shard is closed before it passes this
  bool progress = false;                 // frames done on stderr
};

struct ExportSummary {
  std::filesystem::path out;
  std::string format;
  std::vector<std::string> sensors;  // exported sensors (image formats)
  int64_t items = 0;                 // frames, or ground-truth samples for bvh and trc
  std::vector<std::string> files;    // the main files, relative to out (not every frame file)
  int64_t file_count = 0;            // every file written
  uintmax_t bytes = 0;               // their total size
  double wall_s = 0.0;

  std::string brief() const;  // one line
};

// Throws sim::InputError for a bad dataset, a bad --sensor, a format that does not apply (no
// Kinect for fakenect, no subject for bvh) or a DIR2 that is not new or empty; sim::RuntimeFailure
// when writing fails.
ExportSummary export_dataset(const std::filesystem::path& dataset, ExportFormat format,
                             const std::filesystem::path& out, const ExportOptions& options = {});

// Helpers shared by the exporters.
namespace export_detail {

// The image sensors to export: the one named by --sensor (checked against `types`, empty = any
// image sensor), else every image sensor of those types. Throws InputError when none applies.
std::vector<const SensorCalibration*> image_sensors(const DatasetReader& reader,
                                                    const ExportOptions& options,
                                                    const std::vector<std::string>& types,
                                                    std::string_view format);

// Counts a written file into the summary.
void count_file(ExportSummary& summary, const std::filesystem::path& path);

// Frames done, on stderr, when options.progress is set.
void progress(const ExportOptions& options, int64_t done, int64_t total);

}  // namespace export_detail

}  // namespace gaitbench::datasets
