#include "datasets/sweep_generate.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "datasets/file_util.h"
#include "sim/core/errors.h"

namespace gaitbench::datasets {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Atomic, under a temporary name no other process uses (shards may share a file system).
void write_shared_file(const fs::path& path, const std::string& content) {
  char host[256] = "host";
  gethostname(host, sizeof(host) - 1);
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + "." + host + "." +
                                             std::to_string(getpid()) + ".tmp");
  {
    StdioFile file(std::fopen(tmp.c_str(), "wb"));
    if (!file) {
      throw sim::RuntimeFailure(path.string() + ": cannot write: " + std::strerror(errno));
    }
    const bool ok = std::fwrite(content.data(), 1, content.size(), file.get()) == content.size();
    if (!ok) {
      const int error = errno;
      file.reset();
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw sim::RuntimeFailure(path.string() + ": cannot write: " + std::strerror(error));
    }
    close_and_rename(std::move(file), tmp, path, /*sync=*/true);
  }
}

}  // namespace

std::string SweepSummary::brief() const {
  char line[320];
  std::snprintf(line, sizeof(line),
                "sweep: %zu of %zu sequences in this shard: %zu generated, %zu already complete; "
                "%lld frames, %.2f s simulated in %.2f s, in %s",
                owned, variations, generated, already_complete, static_cast<long long>(frames),
                simulated_s, wall_s, out.string().c_str());
  return line;
}

std::string sweep_index_json(const Sweep& sweep, const std::vector<sim::Scene>& scenes,
                             const SweepOptions& options) {
  const GenerateOptions& g = options.generate;
  ordered_json generation = {{"set", options.cli_overrides}, {"noise", g.noise}};
  generation["seed"] = options.cli_seed ? ordered_json(*options.cli_seed) : ordered_json();
  generation["duration_s"] = g.duration_s ? ordered_json(*g.duration_s) : ordered_json();
  generation["frames"] = g.frames ? ordered_json(*g.frames) : ordered_json();

  ordered_json splits = ordered_json::object();
  for (const SweepSplit& split : sweep.splits) {
    ordered_json subjects = ordered_json::array();
    int64_t sequences = 0;
    for (const SweepVariation& v : sweep.variations) {
      if (v.split != split.name) continue;
      ++sequences;
      if (std::find(subjects.begin(), subjects.end(), v.subject) == subjects.end()) {
        subjects.push_back(v.subject);
      }
    }
    splits[split.name] = {
        {"fraction", split.fraction}, {"subjects", subjects}, {"sequences", sequences}};
  }
  ordered_json sequences = ordered_json::array();
  for (size_t i = 0; i < sweep.variations.size(); ++i) {
    const SweepVariation& v = sweep.variations[i];
    ordered_json overrides = ordered_json::object();
    for (const SweepOverride& o : v.overrides) overrides[o.key] = o.value;
    sequences.push_back({{"id", v.id},
                         {"subject", v.subject},
                         {"split", v.split},
                         {"scene", scenes[i].name},
                         {"seed", scenes[i].seed},
                         {"overrides", overrides}});
  }
  const ordered_json index = {{"format", "gaitbench sweep index"},
                              {"format_version", 1},
                              {"gaitbench_version", GAITBENCH_VERSION},
                              {"sweep", sweep.file.filename().string()},
                              {"base", sweep.base_as_written},
                              {"varied", sweep.varied_keys},
                              {"generation", generation},
                              {"splits", splits},
                              {"sequences", sequences}};
  return index.dump(2) + "\n";
}

SweepSummary generate_sweep(const Sweep& sweep, const SweepOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path& root = options.generate.out;
  std::vector<sim::Scene> scenes;
  scenes.reserve(sweep.variations.size());
  for (const SweepVariation& v : sweep.variations) {
    scenes.push_back(load_variation(sweep, v, options.cli_overrides, options.cli_seed));
  }
  const std::string index = sweep_index_json(sweep, scenes, options);
  std::error_code ec;
  if (fs::exists(root, ec) && !fs::is_directory(root, ec)) {
    throw sim::InputError(root.string() + ": exists and is not a directory");
  }
  if (fs::exists(root / kSweepIndexFile, ec) && read_all(root / kSweepIndexFile) != index) {
    throw sim::InputError((root / kSweepIndexFile).string() +
                          ": holds another sweep, or this one with other options (--set, --seed, "
                          "--duration, --frames, --no-noise); every shard must be run alike");
  }
  SweepSummary summary;
  summary.out = root;
  summary.variations = sweep.variations.size();
  for (size_t i = 0; i < sweep.variations.size(); ++i) {
    if (!options.shard.owns(i)) continue;
    ++summary.owned;
    const fs::path dir = root / sweep.variations[i].id;
    if (!options.generate.resume && fs::exists(dir, ec) && !fs::is_empty(dir, ec)) {
      throw sim::InputError(dir.string() +
                            ": already there; run with --resume to finish the sweep (complete "
                            "sequences are kept), or choose another --out");
    }
  }
  make_directories(root);
  if (!fs::exists(root / kSweepIndexFile, ec)) write_shared_file(root / kSweepIndexFile, index);

  size_t position = 0;
  for (size_t i = 0; i < sweep.variations.size(); ++i) {
    if (!options.shard.owns(i)) continue;
    ++position;
    GenerateOptions g = options.generate;
    g.out = root / sweep.variations[i].id;
    g.progress_label = std::to_string(position) + "/" + std::to_string(summary.owned) + " " +
                       sweep.variations[i].id;
    const GenerateSummary s = generate_dataset(scenes[i], g);
    if (s.already_complete) {
      ++summary.already_complete;
    } else {
      ++summary.generated;
    }
    for (const auto& [id, n] : s.frames) summary.frames += n;
    summary.simulated_s += s.duration_s;
  }
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace gaitbench::datasets
