#pragma once
// `gaitbench info DIR` on a sweep's directory: the index (sequences, subjects, splits) checked
// against what is on disk, every sequence inspected as a dataset (dataset_info.h). Shards that
// have not run yet show as sequences not generated; damage is reported, never crashed on.

#include <filesystem>
#include <string>
#include <vector>

#include "datasets/dataset_info.h"

namespace gaitbench::datasets {

struct SweepSequenceInfo {
  std::string id;
  std::string subject;
  std::string split;
  bool generated = false;  // its directory is there
  DatasetInfo dataset;     // when generated
};

struct SweepInfo {
  std::filesystem::path dir;
  std::vector<SweepSequenceInfo> sequences;
  std::vector<std::pair<std::string, size_t>> splits;  // name, subjects
  std::vector<std::string> problems;                   // of the index itself
  size_t complete = 0;
  bool all_complete() const { return problems.empty() && complete == sequences.size(); }
  std::string report() const;
};

// True when `dir` holds a sweep index (index.json).
bool is_sweep_dir(const std::filesystem::path& dir);

SweepInfo inspect_sweep(const std::filesystem::path& dir, const InspectOptions& options = {});

}  // namespace gaitbench::datasets
