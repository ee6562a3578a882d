#include "bench/harness/report_data.h"

#include <algorithm>
#include <cstdlib>

namespace gaitbench::bench {
namespace {

int64_t tolerance_ns(double tolerance_s) { return static_cast<int64_t>(tolerance_s * 1e9 + 0.5); }

}  // namespace

std::vector<const EstimateRow*> match_estimates(const TrackerRun& run, double tolerance_s) {
  std::vector<const EstimateRow*> sorted;
  sorted.reserve(run.estimates.rows.size());
  for (const EstimateRow& row : run.estimates.rows) sorted.push_back(&row);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const EstimateRow* a, const EstimateRow* b) { return a->stamp < b->stamp; });
  const int64_t tol = tolerance_ns(tolerance_s);
  std::vector<const EstimateRow*> matched(run.truth.frames.size(), nullptr);
  for (size_t i = 0; i < run.truth.frames.size(); ++i) {
    const int64_t t = run.truth.frames[i].stamp.ns;
    auto it = std::lower_bound(sorted.begin(), sorted.end(), t - tol,
                               [](const EstimateRow* r, int64_t v) { return r->stamp.ns < v; });
    const EstimateRow* best = nullptr;
    for (; it != sorted.end() && (*it)->stamp.ns <= t + tol; ++it) {
      if (best == nullptr || std::llabs((*it)->stamp.ns - t) < std::llabs(best->stamp.ns - t)) {
        best = *it;
      }
    }
    matched[i] = best;
  }
  return matched;
}

const TruthFrame* truth_at(const SequenceTruth& truth, sim::Stamp stamp, double tolerance_s) {
  const int64_t tol = tolerance_ns(tolerance_s);
  auto it = std::lower_bound(truth.frames.begin(), truth.frames.end(), stamp.ns - tol,
                             [](const TruthFrame& f, int64_t v) { return f.stamp.ns < v; });
  const TruthFrame* best = nullptr;
  for (; it != truth.frames.end() && it->stamp.ns <= stamp.ns + tol; ++it) {
    if (best == nullptr ||
        std::llabs(it->stamp.ns - stamp.ns) < std::llabs(best->stamp.ns - stamp.ns)) {
      best = &*it;
    }
  }
  return best;
}

std::vector<double> joint_errors_mm(const TrackerRun& run,
                                    const std::vector<const EstimateRow*>& matched, int joint,
                                    bool all_joints) {
  std::vector<double> errors;
  const auto j = static_cast<size_t>(joint);
  for (size_t i = 0; i < matched.size() && i < run.truth.frames.size(); ++i) {
    const TruthFrame& f = run.truth.frames[i];
    if (matched[i] == nullptr || !matched[i]->p_RJ[j]) continue;
    if (!all_joints && !f.visible[j]) continue;
    errors.push_back((*matched[i]->p_RJ[j] - f.p_RJ[j]).norm() * 1000.0);
  }
  return errors;
}

bool estimates_joint(const EstimateTable& estimates, int joint) {
  return std::any_of(estimates.rows.begin(), estimates.rows.end(), [&](const EstimateRow& r) {
    return r.p_RJ[static_cast<size_t>(joint)].has_value();
  });
}

bool estimates_angle(const EstimateTable& estimates, int angle) {
  return std::any_of(estimates.rows.begin(), estimates.rows.end(), [&](const EstimateRow& r) {
    return r.angles_deg[static_cast<size_t>(angle)].has_value();
  });
}

}  // namespace gaitbench::bench
