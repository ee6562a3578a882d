#pragma once
// WebDataset shards, the tar format PyTorch training pipelines stream: DIR2/<scene>-000000.tar,
// -000001.tar, ..., each closed before it would pass ExportOptions::shard_bytes (about 1 GB by
// default; a sample never spans two shards). A sample is one frame of one image sensor, its
// members grouped and sharing the key: with one sensor exported "000123.depth.png" (16-bit mm,
// the dataset's own PNG bytes), "000123.labels.png" (8-bit part labels), "000123.amplitude.png"
// (time of flight only) and "000123.json" (the frame's ground truth: joints in the rollator
// frame and their visibility, the angles and the rollator pose interpolated to the frame time,
// camera intrinsics and the sensor's pose); with several, the key is "<sensor>/000123".
// DIR2/<scene>-shards.json, written last, lists the shards with their sample counts (the wids
// shard index, webdataset's indexed reader) and the label map.

#include <cstdint>
#include <filesystem>

#include "datasets/export/export.h"
#include "datasets/generate.h"

namespace gaitbench::datasets {

void export_webdataset(const DatasetReader& reader, const std::filesystem::path& out,
                       const ExportOptions& options, ExportSummary& summary);

// `gaitbench generate --format webdataset`: generates the directory format into
// options.out/.dataset (hidden), packs it into shards in options.out, copies scene.yaml beside
// them, and removes the staging directory once the shard index is written. A failed run removes
// the shards it wrote; one killed leaves no shard index (the shards it wrote are whole, each
// renamed into place) and the staging dataset without its manifest.
GenerateSummary generate_webdataset(sim::Scene scene, const GenerateOptions& options,
                                    uint64_t shard_bytes);

}  // namespace gaitbench::datasets
