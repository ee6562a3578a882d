#include "bench/metrics/outlier_score.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "sim/core/units.h"

namespace gaitbench::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Rows by exact stamp (the harness writes both tables at the truth's frame times).
std::map<int64_t, const EstimateRow*> by_stamp(const EstimateTable& table) {
  std::map<int64_t, const EstimateRow*> out;
  for (const EstimateRow& row : table.rows) out[row.stamp.ns] = &row;
  return out;
}

const EstimateRow* at(const std::map<int64_t, const EstimateRow*>& rows, int64_t ns) {
  const auto it = rows.find(ns);
  return it == rows.end() ? nullptr : it->second;
}

size_t truth_index(const SequenceTruth& truth, sim::Stamp t) {
  const auto it = std::lower_bound(truth.frames.begin(), truth.frames.end(), t,
                                   [](const TruthFrame& f, sim::Stamp s) { return f.stamp < s; });
  if (it == truth.frames.end() || it->stamp != t) return truth.frames.size();
  return static_cast<size_t>(it - truth.frames.begin());
}

}  // namespace

std::vector<bool> injected_truth_frames(const TrackerRun& run) {
  std::vector<bool> out(run.truth.frames.size(), false);
  if (!run.outliers) return out;
  for (const InjectedFrame& f : run.outliers->frames) {
    const size_t i = truth_index(run.truth, f.stamp);
    if (i < out.size()) out[i] = true;
  }
  return out;
}

std::optional<OutlierScore> score_outliers(const TrackerRun& run) {
  if (!run.outliers) return std::nullopt;
  const OutlierInjection& inj = *run.outliers;
  OutlierScore s;
  s.kind = inj.kind;
  s.depth_m = inj.depth_m;
  s.follow_fraction = inj.follow_fraction;
  s.disturb_fraction = inj.disturb_fraction;
  s.follow_window = inj.follow_window;
  s.max_jump_mm = kNaN;
  s.max_ratio = kNaN;
  const auto main = by_stamp(run.estimates);
  const auto twin = by_stamp(inj.clean);
  const auto& frames = run.truth.frames;

  for (const InjectedFrame& f : inj.frames) {
    ++s.injected;
    OutlierFrameScore fs;
    fs.frame = f.frame;
    fs.t_s = f.stamp.seconds();
    fs.jump_mm = fs.ratio = fs.along_ratio = fs.displacement_mm = kNaN;
    fs.error_mm = fs.clean_error_mm = kNaN;
    const size_t i = truth_index(run.truth, f.stamp);
    const EstimateRow* now = at(main, f.stamp.ns);
    if (now != nullptr) {
      for (const auto& p : now->p_RJ) fs.estimated = fs.estimated || p.has_value();
      fs.extras = now->extra_scalars;
    }
    bool displaced = false;
    for (double d : f.displacement_m) displaced = displaced || d > 0.0;

    const EstimateRow* main_before =
        i > 0 && i < frames.size() ? at(main, frames[i - 1].stamp.ns) : nullptr;
    const EstimateRow* twin_before =
        i > 0 && i < frames.size() ? at(twin, frames[i - 1].stamp.ns) : nullptr;
    double error_sum = 0.0, clean_sum = 0.0;
    int error_n = 0;
    const bool spikes = inj.kind == "spikes";
    double best = -1.0;  // the larger of the joint's two ratios, to name the joint
    for (size_t j = 0; j < static_cast<size_t>(sim::kJointCount); ++j) {
      const double disp = f.displacement_m[j];
      if (!(disp > 0.0)) continue;
      Eigen::Vector3d before = Eigen::Vector3d::Zero();
      if (main_before != nullptr && twin_before != nullptr && main_before->p_RJ[j] &&
          twin_before->p_RJ[j]) {
        before = *main_before->p_RJ[j] - *twin_before->p_RJ[j];
      }
      double move = -1.0, along = -std::numeric_limits<double>::infinity();
      for (int w = 0; w <= inj.follow_window && i < frames.size(); ++w) {
        const size_t k = i + static_cast<size_t>(w);
        if (k >= frames.size()) break;
        const EstimateRow* m = at(main, frames[k].stamp.ns);
        const EstimateRow* c = at(twin, frames[k].stamp.ns);
        if (m == nullptr || c == nullptr || !m->p_RJ[j] || !c->p_RJ[j]) continue;
        const Eigen::Vector3d added = *m->p_RJ[j] - *c->p_RJ[j] - before;
        double cap = std::numeric_limits<double>::infinity();
        if (frames[k].p_RJ[j].allFinite()) {
          cap = std::max(0.0, (*m->p_RJ[j] - frames[k].p_RJ[j]).norm() -
                                  (*c->p_RJ[j] - frames[k].p_RJ[j]).norm());
        }
        move = std::max(move, std::min(added.norm(), cap));
        along = std::max(along, std::min(spikes ? added.norm() : added.dot(f.direction_R[j]), cap));
        if (w == 0 && frames[k].p_RJ[j].allFinite()) {
          error_sum += (*m->p_RJ[j] - frames[k].p_RJ[j]).norm();
          clean_sum += (*c->p_RJ[j] - frames[k].p_RJ[j]).norm();
          ++error_n;
        }
      }
      if (move < 0.0) continue;
      ++fs.judged_joints;
      const double ratio = move / disp, along_ratio = along / disp;
      if (!(sim::m_to_mm(move) <= fs.jump_mm)) fs.jump_mm = sim::m_to_mm(move);  // NaN first
      if (!(ratio <= fs.ratio)) fs.ratio = ratio;
      if (!(along_ratio <= fs.along_ratio)) fs.along_ratio = along_ratio;
      if (std::max(ratio, along_ratio) > best) {
        best = std::max(ratio, along_ratio);
        fs.displacement_mm = sim::m_to_mm(disp);
        fs.joint = std::string(sim::joint_name(static_cast<sim::Joint>(j)));
      }
    }
    if (error_n > 0) {
      fs.error_mm = sim::m_to_mm(error_sum / error_n);
      fs.clean_error_mm = sim::m_to_mm(clean_sum / error_n);
    }
    if (!displaced) {
      fs.outcome = "unaffected";
      ++s.unaffected;
    } else if (fs.judged_joints > 0 && fs.along_ratio > inj.follow_fraction) {
      fs.outcome = "followed";
      ++s.followed;
    } else if (fs.judged_joints > 0 && fs.ratio > inj.disturb_fraction) {
      fs.outcome = "disturbed";
      ++s.disturbed;
    } else {
      fs.outcome = "rejected";
      ++s.rejected;
    }
    if (fs.judged_joints > 0) {
      if (!(fs.jump_mm <= s.max_jump_mm)) s.max_jump_mm = fs.jump_mm;
      if (!(fs.ratio <= s.max_ratio)) s.max_ratio = fs.ratio;
    }
    s.frames.push_back(std::move(fs));
  }
  return s;
}

}  // namespace gaitbench::bench
