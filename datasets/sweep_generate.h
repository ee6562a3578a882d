#pragma once
// `gaitbench generate SWEEP.yaml --out DIR [--shard I/N] [--resume]`: one sequence per variation
// in DIR/<variation id>/, and DIR/index.json, the sweep's plan: every variation with its subject,
// split, seed and overrides, and the options it was generated with. The index is a pure function
// of the sweep file and the options, so every shard writes the same bytes (atomically, under a
// temporary name of its own): N machines make one dataset without talking, and a shard started
// with other options than the index's is refused. Whether a sequence is done is its manifest's
// business; `gaitbench info DIR` reads the index and checks each one.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "datasets/generate.h"
#include "datasets/sweep.h"

namespace gaitbench::datasets {

inline constexpr const char* kSweepIndexFile = "index.json";

struct SweepOptions {
  GenerateOptions generate;  // out = the sweep's directory; resume, threads, ...
  Shard shard;
  std::vector<std::string> cli_overrides;  // --set
  std::optional<uint64_t> cli_seed;        // --seed
};

struct SweepSummary {
  std::filesystem::path out;
  size_t variations = 0;  // in the whole sweep
  size_t owned = 0;       // this shard's
  size_t generated = 0;
  size_t already_complete = 0;  // --resume found them done
  int64_t frames = 0;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  std::string brief() const;
};

// The text of index.json for `sweep` expanded with these options (the scenes already loaded).
std::string sweep_index_json(const Sweep& sweep, const std::vector<sim::Scene>& scenes,
                             const SweepOptions& options);

// Loads every variation first (bad input throws sim::InputError before anything is written),
// refuses sequences that already exist unless options.generate.resume, then writes the index and
// this shard's sequences. Failures while writing throw sim::RuntimeFailure.
SweepSummary generate_sweep(const Sweep& sweep, const SweepOptions& options);

}  // namespace gaitbench::datasets
