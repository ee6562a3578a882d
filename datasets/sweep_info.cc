#include "datasets/sweep_info.h"

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "datasets/sweep_generate.h"
#include "sim/core/errors.h"

namespace gaitbench::datasets {

namespace fs = std::filesystem;

bool is_sweep_dir(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / kSweepIndexFile, ec);
}

SweepInfo inspect_sweep(const fs::path& dir, const InspectOptions& options) {
  SweepInfo info;
  info.dir = dir;
  nlohmann::ordered_json index;
  try {
    std::ifstream in(dir / kSweepIndexFile);
    index = nlohmann::ordered_json::parse(in);
    if (!index.contains("sequences") || !index["sequences"].is_array()) {
      throw std::runtime_error("no sequences list");
    }
  } catch (const std::exception& e) {
    info.problems.push_back(std::string(kSweepIndexFile) + ": unreadable: " + e.what());
    return info;
  }
  std::map<std::string, std::set<std::string>> subjects_of_split;
  std::map<std::string, std::string> split_of_subject;
  for (const auto& entry : index["sequences"]) {
    SweepSequenceInfo s;
    const auto text = [&entry](const char* key) {
      return entry.is_object() && entry.contains(key) && entry[key].is_string()
                 ? entry[key].get<std::string>()
                 : std::string();
    };
    s.id = text("id");
    s.subject = text("subject");
    s.split = text("split");
    if (s.id.empty() || s.id.find('/') != std::string::npos || s.id.front() == '.') {
      // Never a path out of the sweep's directory.
      info.problems.push_back(std::string(kSweepIndexFile) + ": a sequence with a bad id '" + s.id +
                              "'");
      continue;
    }
    subjects_of_split[s.split].insert(s.subject);
    const auto [it, fresh] = split_of_subject.emplace(s.subject, s.split);
    if (!fresh && it->second != s.split) {
      info.problems.push_back(std::string(kSweepIndexFile) + ": subject " + s.subject +
                              " is in both " + it->second + " and " + s.split);
    }
    std::error_code ec;
    s.generated = fs::is_directory(dir / s.id, ec) && !fs::is_empty(dir / s.id, ec);
    if (s.generated) {
      try {
        s.dataset = inspect_dataset(dir / s.id, options);
      } catch (const sim::InputError& e) {
        s.dataset.dir = dir / s.id;
        s.dataset.problems.push_back(e.what());
      }
      if (s.dataset.complete) ++info.complete;
    }
    info.sequences.push_back(std::move(s));
  }
  if (index.contains("splits") && index["splits"].is_object()) {
    for (const auto& [name, split] : index["splits"].items()) {
      info.splits.emplace_back(name, subjects_of_split[name].size());
    }
  }
  return info;
}

std::string SweepInfo::report() const {
  std::ostringstream s;
  s << dir.string() << ": sweep of " << sequences.size() << " sequences, " << complete
    << " complete" << (all_complete() ? "" : ", NOT complete") << "\n";
  for (const auto& [name, subjects] : splits) {
    size_t n = 0;
    for (const auto& q : sequences) n += q.split == name ? 1 : 0;
    s << "  split " << name << ": " << n << " sequences of " << subjects << " subjects\n";
  }
  for (const std::string& p : problems) s << "  problem: " << p << "\n";
  // Every sequence of a small sweep; of a large one those that are not complete.
  const bool all = sequences.size() <= 20;
  if (!all && complete > 0) s << "  (" << complete << " complete sequences not listed)\n";
  for (const SweepSequenceInfo& q : sequences) {
    if (!all && q.generated && q.dataset.complete) continue;
    s << "  " << q.id << " (" << q.split << ", subject " << q.subject << "): ";
    if (!q.generated) {
      s << "not generated\n";
      continue;
    }
    int64_t frames = 0;
    for (const auto& sensor : q.dataset.sensors) frames += sensor.frames;
    s << (q.dataset.complete ? "complete" : "NOT complete") << ", " << frames
      << " frames and readings\n";
    for (const std::string& p : q.dataset.problems) s << "    problem: " << p << "\n";
  }
  return s.str();
}

}  // namespace gaitbench::datasets
