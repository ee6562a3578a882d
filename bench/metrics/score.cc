#include "bench/metrics/score.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <sstream>

#include "sim/core/errors.h"
#include "sim/core/units.h"

namespace gaitbench::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// Linear-interpolated quantile of sorted values (type 7, as numpy's default).
double quantile_sorted(const std::vector<double>& s, double q) {
  if (s.empty()) return kNaN;
  const double pos = q * static_cast<double>(s.size() - 1);
  const auto lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, s.size() - 1);
  return s[lo] + (pos - static_cast<double>(lo)) * (s[hi] - s[lo]);
}

// Angle differences wrap to (-180, 180]: a bearing of 179 against -179 is 2 degrees off.
double wrap_deg(double d) {
  d = std::fmod(d + 180.0, 360.0);
  if (d <= 0.0) d += 360.0;
  return d - 180.0;
}

int side_of_angle(std::string_view name) {
  if (name.ends_with("_l")) return 0;
  if (name.ends_with("_r")) return 1;
  return -1;
}

// Fixed decimals ("%.*f"); decimals < 0: shortest ("%g").
std::string fmt(int decimals, double v) {
  char buf[64];
  if (decimals < 0) {
    std::snprintf(buf, sizeof buf, "%g", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  return buf;
}

// Where each estimate row falls among the truth frames.
std::vector<int> match_rows_to_frames(const TrackerRun& run, const ScoreOptions& options) {
  const auto& frames = run.truth.frames;
  std::vector<int> row_frame(run.estimates.rows.size(), -1);
  std::vector<int> frame_row(frames.size(), -1);
  const auto tol_ns = static_cast<int64_t>(std::llround(options.frame_time_tolerance_s * 1e9));
  for (size_t r = 0; r < run.estimates.rows.size(); ++r) {
    const sim::Stamp t = run.estimates.rows[r].stamp;
    const auto it = std::lower_bound(frames.begin(), frames.end(), t,
                                     [](const TruthFrame& f, sim::Stamp s) { return f.stamp < s; });
    int best = -1;
    int64_t best_gap = std::numeric_limits<int64_t>::max();
    for (auto c : {it, it == frames.begin() ? frames.end() : std::prev(it)}) {
      if (c == frames.end()) continue;
      const int64_t gap = std::llabs(c->stamp.ns - t.ns);
      if (gap < best_gap) {
        best_gap = gap;
        best = static_cast<int>(c - frames.begin());
      }
    }
    const std::string row = "estimates row " + std::to_string(r + 2) + ": t_s " + t.str();
    if (best < 0) throw sim::InputError(row + ": the sequence has no frames to score against");
    if (best_gap > tol_ns) {
      throw sim::InputError(row + " is no frame time of sensor " + run.truth.sensor_id +
                            " (nearest " + frames[static_cast<size_t>(best)].stamp.str() +
                            ", tolerance " + fmt(-1, options.frame_time_tolerance_s * 1e3) +
                            " ms)");
    }
    if (frame_row[static_cast<size_t>(best)] >= 0) {
      throw sim::InputError(
          row + ": frame " + std::to_string(frames[static_cast<size_t>(best)].frame) +
          " already estimated by row " + std::to_string(frame_row[static_cast<size_t>(best)] + 2));
    }
    frame_row[static_cast<size_t>(best)] = static_cast<int>(r);
    row_frame[r] = best;
  }
  return frame_row;
}

// A joint's position at time t from frame samples (linear between the two frames around t, each
// estimated); nullopt when either is missing or t is outside.
using Track = std::vector<std::optional<Eigen::Vector3d>>;
std::optional<Eigen::Vector3d> track_at(const std::vector<double>& t_s, const Track& track,
                                        double t) {
  if (t_s.empty() || t < t_s.front() || t > t_s.back()) return std::nullopt;
  const auto it = std::upper_bound(t_s.begin(), t_s.end(), t);
  const size_t i = it == t_s.begin() ? 0 : static_cast<size_t>(it - t_s.begin()) - 1;
  if (i + 1 >= t_s.size()) return track[i];
  if (!track[i] || !track[i + 1]) return std::nullopt;
  const double w = (t - t_s[i]) / (t_s[i + 1] - t_s[i]);
  return (1.0 - w) * *track[i] + w * *track[i + 1];
}

struct Stride {
  int side;
  double t_start, t_end;
};

std::vector<Stride> strides_from_events(const std::vector<sim::GaitEvent>& events) {
  std::vector<Stride> out;
  for (int side = 0; side < 2; ++side) {
    std::vector<double> hs;
    for (const sim::GaitEvent& e : events) {
      if (e.side == side && e.kind == sim::GaitEventKind::kHeelStrike) hs.push_back(e.t_s);
    }
    std::sort(hs.begin(), hs.end());
    for (size_t i = 0; i + 1 < hs.size(); ++i) out.push_back({side, hs[i], hs[i + 1]});
  }
  std::sort(out.begin(), out.end(),
            [](const Stride& a, const Stride& b) { return a.t_start < b.t_start; });
  return out;
}

// The truth's gait cycles: gt strides (or strides from gt events), first and last per foot
// dropped.
std::array<std::vector<Stride>, 2> truth_cycles(const SequenceTruth& truth,
                                                const ScoreOptions& options) {
  std::vector<Stride> all;
  if (!truth.strides.empty()) {
    for (const sim::StrideRecord& s : truth.strides)
      all.push_back({s.side, s.t_start_s, s.t_end_s});
  } else {
    all = strides_from_events(truth.events);
  }
  std::array<std::vector<Stride>, 2> out;
  for (int side = 0; side < 2; ++side) {
    std::vector<Stride> own;
    for (const Stride& s : all) {
      if (s.side == side) own.push_back(s);
    }
    std::sort(own.begin(), own.end(),
              [](const Stride& a, const Stride& b) { return a.t_start < b.t_start; });
    const auto first = static_cast<size_t>(std::max(0, options.drop_first_strides));
    const auto last = static_cast<size_t>(std::max(0, options.drop_last_strides));
    for (size_t i = first; i + last < own.size(); ++i)
      out[static_cast<size_t>(side)].push_back(own[i]);
  }
  return out;
}

}  // namespace

bool latency_budget_met(double median_ms, double p99_ms, double budget_ms) {
  if (!std::isfinite(median_ms) || !std::isfinite(p99_ms)) return true;  // nothing timed
  if (!(budget_ms > 0.0)) return true;
  return median_ms <= budget_ms && p99_ms <= 3.0 * budget_ms;
}

namespace {

void fill_latency(const TrackerRun& run, ScoreReport& report) {
  std::vector<double> ms;
  ms.reserve(run.latency.size());
  for (const LatencySample& s : run.latency) ms.push_back(s.ms);
  LatencyScore& l = report.latency_ms;
  l.n = static_cast<int>(ms.size());
  std::sort(ms.begin(), ms.end());
  l.mean = mean_of(ms);
  l.median = quantile_sorted(ms, 0.5);
  l.p95 = quantile_sorted(ms, 0.95);
  l.p99 = quantile_sorted(ms, 0.99);
  l.max = ms.empty() ? kNaN : ms.back();
  report.budget_ms = run.budget_ms;
  report.budget_met = latency_budget_met(l.median, l.p99, run.budget_ms);
}

}  // namespace

void ScoreOptions::validate() const {
  if (!(event_tolerance_s > 0.0)) throw sim::ParamError("event_tolerance_s", "must be > 0");
  if (!(frame_time_tolerance_s >= 0.0)) {
    throw sim::ParamError("frame_time_tolerance_s", "must be >= 0");
  }
  if (!(pck_thresholds_mm[0] > 0.0 && pck_thresholds_mm[1] > 0.0)) {
    throw sim::ParamError("pck_thresholds_mm", "must be > 0");
  }
  if (drop_first_strides < 0 || drop_last_strides < 0) {
    throw sim::ParamError("drop_first_strides", "must be >= 0");
  }
  if (!(stride_match_tolerance_s > 0.0)) {
    throw sim::ParamError("stride_match_tolerance_s", "must be > 0");
  }
  if (!(zeni_window_s > 0.0)) throw sim::ParamError("zeni_window_s", "must be > 0");
}

ErrorStats error_stats(std::vector<double> values) {
  ErrorStats s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) {
    s.mean = s.std = s.rmse = s.median = s.p95 = s.max = kNaN;
    return s;
  }
  std::sort(values.begin(), values.end());
  s.mean = mean_of(values);
  double ss = 0.0, sq = 0.0;
  for (double v : values) {
    ss += (v - s.mean) * (v - s.mean);
    sq += v * v;
  }
  const auto n = static_cast<double>(values.size());
  s.std = std::sqrt(ss / n);
  s.rmse = std::sqrt(sq / n);
  s.median = quantile_sorted(values, 0.5);
  s.p95 = quantile_sorted(values, 0.95);
  s.max = values.back();
  return s;
}

std::vector<Eigen::Vector3d> similarity_align(const std::vector<Eigen::Vector3d>& estimate,
                                              const std::vector<Eigen::Vector3d>& truth) {
  const auto n = static_cast<Eigen::Index>(estimate.size());
  Eigen::Matrix3Xd X(3, n), Y(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    X.col(i) = estimate[static_cast<size_t>(i)];
    Y.col(i) = truth[static_cast<size_t>(i)];
  }
  // Umeyama (1991): least-squares similarity Y ~ s R X + t.
  const Eigen::Vector3d mx = X.rowwise().mean();
  const Eigen::Vector3d my = Y.rowwise().mean();
  const Eigen::Matrix3Xd Xc = X.colwise() - mx;
  const Eigen::Matrix3Xd Yc = Y.colwise() - my;
  const double var_x = Xc.squaredNorm() / static_cast<double>(n);
  std::vector<Eigen::Vector3d> out(estimate.size());
  if (!(var_x > 0.0)) {  // all estimate points coincide: only the translation is defined
    for (size_t i = 0; i < out.size(); ++i) out[i] = my;
    return out;
  }
  const Eigen::Matrix3d sigma = Yc * Xc.transpose() / static_cast<double>(n);
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(sigma, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(2, 2) = -1.0;
  const Eigen::Matrix3d R = svd.matrixU() * S * svd.matrixV().transpose();
  const double scale = (svd.singularValues().asDiagonal() * S).trace() / var_x;
  const Eigen::Vector3d t = my - scale * R * mx;
  for (size_t i = 0; i < out.size(); ++i) out[i] = scale * R * estimate[i] + t;
  return out;
}

Agreement agreement(const std::vector<double>& truth, const std::vector<double>& estimate) {
  Agreement a;
  const size_t n = std::min(truth.size(), estimate.size());
  a.n = static_cast<int>(n);
  a.bias = a.sd = a.loa_low = a.loa_high = a.icc = kNaN;
  if (n == 0) return a;
  std::vector<double> d(n);
  for (size_t i = 0; i < n; ++i) d[i] = estimate[i] - truth[i];
  a.bias = mean_of(d);
  if (n < 2) return a;
  double ss = 0.0;
  for (double v : d) ss += (v - a.bias) * (v - a.bias);
  a.sd = std::sqrt(ss / static_cast<double>(n - 1));
  a.loa_low = a.bias - 1.96 * a.sd;
  a.loa_high = a.bias + 1.96 * a.sd;
  // ICC(2,1), two-way random effects, absolute agreement, single rater (McGraw & Wong 1996):
  // (MSR - MSE) / (MSR + (k-1) MSE + k (MSC - MSE) / n), k = 2 raters (truth, estimate).
  const double k = 2.0;
  const auto nd = static_cast<double>(n);
  double grand = 0.0;
  for (size_t i = 0; i < n; ++i) grand += truth[i] + estimate[i];
  grand /= k * nd;
  const double mean_t =
      mean_of(std::vector<double>(truth.begin(), truth.begin() + static_cast<std::ptrdiff_t>(n)));
  const double mean_e = mean_of(
      std::vector<double>(estimate.begin(), estimate.begin() + static_cast<std::ptrdiff_t>(n)));
  double ssr = 0.0, sst = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double row = 0.5 * (truth[i] + estimate[i]);
    ssr += k * (row - grand) * (row - grand);
    sst += (truth[i] - grand) * (truth[i] - grand) + (estimate[i] - grand) * (estimate[i] - grand);
  }
  const double ssc =
      nd * ((mean_t - grand) * (mean_t - grand) + (mean_e - grand) * (mean_e - grand));
  const double sse = std::max(0.0, sst - ssr - ssc);
  const double msr = ssr / (nd - 1.0);
  const double msc = ssc / (k - 1.0);
  const double mse = sse / ((nd - 1.0) * (k - 1.0));
  const double denom = msr + (k - 1.0) * mse + k * (msc - mse) / nd;
  // Values that do not vary (a synthetic subject's identical strides) leave the ICC to rounding:
  // 1 when the two agree to a millionth, else undefined.
  const double scale = std::max(std::abs(grand), 1e-12);
  if (sst <= 1e-12 * scale * scale * nd) {
    double worst = 0.0;
    for (double v : d) worst = std::max(worst, std::abs(v));
    a.icc = worst <= 1e-6 * scale ? 1.0 : kNaN;
  } else {
    a.icc = denom > 0.0 ? (msr - mse) / denom : kNaN;
  }
  return a;
}

EventScore match_events(const std::vector<double>& truth_s, const std::vector<double>& estimate_s,
                        double tolerance_s) {
  EventScore s;
  s.n = static_cast<int>(truth_s.size());
  s.detected = static_cast<int>(estimate_s.size());
  // All candidate pairs within the window, taken greedily from the smallest gap: one-to-one.
  struct Pair {
    double gap;
    size_t t, e;
  };
  std::vector<Pair> pairs;
  for (size_t i = 0; i < truth_s.size(); ++i) {
    for (size_t j = 0; j < estimate_s.size(); ++j) {
      const double gap = std::abs(estimate_s[j] - truth_s[i]);
      if (gap <= tolerance_s) pairs.push_back({gap, i, j});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.gap < b.gap || (a.gap == b.gap && (a.t < b.t || (a.t == b.t && a.e < b.e)));
  });
  std::vector<bool> used_t(truth_s.size()), used_e(estimate_s.size());
  double abs_sum = 0.0, signed_sum = 0.0;
  for (const Pair& p : pairs) {
    if (used_t[p.t] || used_e[p.e]) continue;
    used_t[p.t] = used_e[p.e] = true;
    ++s.matched;
    abs_sum += p.gap;
    signed_sum += estimate_s[p.e] - truth_s[p.t];
  }
  s.recall = s.n > 0 ? static_cast<double>(s.matched) / s.n : kNaN;
  s.precision = s.detected > 0 ? static_cast<double>(s.matched) / s.detected : kNaN;
  s.mae_ms = s.matched > 0 ? 1e3 * abs_sum / s.matched : kNaN;
  s.bias_ms = s.matched > 0 ? 1e3 * signed_sum / s.matched : kNaN;
  return s;
}

namespace {

// Peaks (sign +1) or troughs (-1) of a sampled signal with gaps: a sample that is the extreme of
// every sample within +-window (and beyond the signal's mean), refined by a parabola through its
// neighbours.
std::vector<double> extrema(const std::vector<double>& t, const std::vector<double>& v, double sign,
                            double window_s) {
  std::vector<double> out;
  double sum = 0.0;
  int count = 0;
  for (double x : v) {
    if (std::isfinite(x)) {
      sum += x;
      ++count;
    }
  }
  if (count < 3) return out;
  const double mean = sum / count;
  for (size_t i = 1; i + 1 < v.size(); ++i) {
    const double x = sign * v[i];
    if (!std::isfinite(x) || !(x > sign * mean)) continue;
    if (!std::isfinite(v[i - 1]) || !std::isfinite(v[i + 1])) continue;
    bool extreme = true;
    for (size_t j = i; j-- > 0 && t[i] - t[j] <= window_s;) {
      if (std::isfinite(v[j]) && sign * v[j] > x) extreme = false;
    }
    for (size_t j = i + 1; j < v.size() && t[j] - t[i] <= window_s; ++j) {
      if (std::isfinite(v[j]) && sign * v[j] >= x) extreme = false;
    }
    if (!extreme) continue;
    // Parabolic refinement (uniform spacing assumed locally).
    const double a = sign * v[i - 1], b = x, c = sign * v[i + 1];
    const double den = a - 2.0 * b + c;
    double offset = den < 0.0 ? 0.5 * (a - c) / den : 0.0;
    offset = std::clamp(offset, -0.5, 0.5);
    const double dt = offset < 0 ? t[i] - t[i - 1] : t[i + 1] - t[i];
    out.push_back(t[i] + offset * dt);
  }
  return out;
}

}  // namespace

std::vector<sim::GaitEvent> zeni_events(const std::vector<double>& t_s,
                                        const std::array<std::vector<double>, 2>& heel_rel_x,
                                        const std::array<std::vector<double>, 2>& toe_rel_x,
                                        double window_s) {
  std::vector<sim::GaitEvent> events;
  for (int side = 0; side < 2; ++side) {
    for (double t : extrema(t_s, heel_rel_x[static_cast<size_t>(side)], 1.0, window_s)) {
      events.push_back({t, side, sim::GaitEventKind::kHeelStrike});
    }
    for (double t : extrema(t_s, toe_rel_x[static_cast<size_t>(side)], -1.0, window_s)) {
      events.push_back({t, side, sim::GaitEventKind::kToeOff});
    }
  }
  std::sort(events.begin(), events.end(),
            [](const sim::GaitEvent& a, const sim::GaitEvent& b) { return a.t_s < b.t_s; });
  return events;
}

ScoreReport score(const TrackerRun& run, const ScoreOptions& options) {
  options.validate();
  const SequenceTruth& truth = run.truth;
  const auto& frames = truth.frames;
  for (size_t i = 1; i < frames.size(); ++i) {
    if (!(frames[i - 1].stamp < frames[i].stamp)) {
      throw sim::InputError("ground truth of sensor " + truth.sensor_id +
                            ": frame times must increase (frame " +
                            std::to_string(frames[i].frame) + ")");
    }
  }
  ScoreReport report;
  report.tracker = run.tracker;
  report.reference = run.reference;
  report.scene = truth.scene;
  report.seed = truth.seed;
  report.sensor = truth.sensor_id;
  report.gaitbench_version = GAITBENCH_VERSION;
  report.all_joints = options.all_joints;
  report.frames_total = static_cast<int>(frames.size());

  const std::vector<int> frame_row = match_rows_to_frames(run, options);
  auto row_of = [&](size_t f) -> const EstimateRow* {
    const int r = frame_row[f];
    return r < 0 ? nullptr : &run.estimates.rows[static_cast<size_t>(r)];
  };
  // Frames the harness corrupted are scored apart (outlier_score.h), not in the accuracy.
  const std::vector<bool> injected = injected_truth_frames(run);
  report.outliers = score_outliers(run);

  // --- Joints ---
  std::array<std::vector<double>, sim::kJointCount> joint_errors;
  // Per joint and axis: sum and sum of squares of the signed error, mm.
  std::array<std::array<double, 6>, sim::kJointCount> axis_sums{};
  std::array<int, sim::kJointCount> expected{}, estimated{};
  std::vector<double> all_errors, pa_errors;
  std::vector<Eigen::Vector3d> est_pts, true_pts;
  for (size_t f = 0; f < frames.size(); ++f) {
    const TruthFrame& tf = frames[f];
    const EstimateRow* row = row_of(f);
    if (row != nullptr) {
      bool any = false;
      for (const auto& p : row->p_RJ) any = any || p.has_value();
      for (const auto& a : row->angles_deg) any = any || a.has_value();
      if (any) ++report.frames_estimated;
    }
    if (injected[f]) continue;  // counted as estimated, not scored
    est_pts.clear();
    true_pts.clear();
    for (size_t j = 0; j < static_cast<size_t>(sim::kJointCount); ++j) {
      if (!tf.p_RJ[j].allFinite()) continue;
      if (!options.all_joints && !tf.visible[j]) continue;
      ++expected[j];
      if (row == nullptr || !row->p_RJ[j]) continue;
      ++estimated[j];
      const Eigen::Vector3d d_mm = 1000.0 * (*row->p_RJ[j] - tf.p_RJ[j]);
      for (int a = 0; a < 3; ++a) {
        axis_sums[j][static_cast<size_t>(a)] += d_mm[a];
        axis_sums[j][static_cast<size_t>(3 + a)] += d_mm[a] * d_mm[a];
      }
      const double e = sim::m_to_mm((*row->p_RJ[j] - tf.p_RJ[j]).norm());
      joint_errors[j].push_back(e);
      all_errors.push_back(e);
      est_pts.push_back(*row->p_RJ[j]);
      true_pts.push_back(tf.p_RJ[j]);
    }
    if (est_pts.size() >= 3) {
      ++report.pa_frames;
      const auto aligned = similarity_align(est_pts, true_pts);
      for (size_t k = 0; k < aligned.size(); ++k) {
        pa_errors.push_back(sim::m_to_mm((aligned[k] - true_pts[k]).norm()));
      }
    }
  }
  int expected_total = 0, estimated_total = 0;
  for (size_t j = 0; j < static_cast<size_t>(sim::kJointCount); ++j) {
    expected_total += expected[j];
    estimated_total += estimated[j];
    if (expected[j] == 0 && estimated[j] == 0) continue;
    JointScore js;
    js.expected = expected[j];
    js.estimated = estimated[j];
    js.error_mm = error_stats(joint_errors[j]);
    js.n = js.error_mm.n;
    js.detection_rate = expected[j] > 0 ? static_cast<double>(estimated[j]) / expected[j] : kNaN;
    for (size_t a = 0; a < 3; ++a) {
      const double n = static_cast<double>(js.n);
      js.axis_bias_mm[a] = js.n > 0 ? axis_sums[j][a] / n : kNaN;
      js.axis_sd_mm[a] = js.n > 0
                             ? std::sqrt(std::max(0.0, axis_sums[j][3 + a] / n -
                                                           js.axis_bias_mm[a] * js.axis_bias_mm[a]))
                             : kNaN;
    }
    report.joints[std::string(sim::joint_name(static_cast<sim::Joint>(j)))] = js;
  }
  report.detection_rate =
      expected_total > 0 ? static_cast<double>(estimated_total) / expected_total : kNaN;
  report.mpjpe_mm = mean_of(all_errors);
  report.pa_mpjpe_mm = mean_of(pa_errors);
  for (double threshold : options.pck_thresholds_mm) {
    const std::string key = fmt(-1, threshold) + "mm";
    if (all_errors.empty()) {
      report.pck[key] = kNaN;
      continue;
    }
    const auto within = std::count_if(all_errors.begin(), all_errors.end(),
                                      [&](double e) { return e <= threshold; });
    report.pck[key] = static_cast<double>(within) / static_cast<double>(all_errors.size());
  }

  // --- Angles ---
  const auto cycles = truth_cycles(truth, options);
  for (int a = 0; a < sim::kAngleCount; ++a) {
    const auto ai = static_cast<size_t>(a);
    std::vector<double> diffs;
    for (size_t f = 0; f < frames.size(); ++f) {
      if (injected[f]) continue;
      const EstimateRow* row = row_of(f);
      const double t = sim::rad_to_deg(frames[f].angles_rad[ai]);
      if (row == nullptr || !row->angles_deg[ai] || !std::isfinite(t)) continue;
      diffs.push_back(wrap_deg(*row->angles_deg[ai] - t));
    }
    if (diffs.empty()) continue;
    AngleScore s;
    s.n = static_cast<int>(diffs.size());
    double abs_sum = 0.0, sq = 0.0;
    for (double d : diffs) {
      abs_sum += std::abs(d);
      sq += d * d;
    }
    s.mae_deg = abs_sum / s.n;
    s.rmse_deg = std::sqrt(sq / s.n);
    s.bias_deg = mean_of(diffs);
    s.within_5deg = static_cast<double>(std::count_if(diffs.begin(), diffs.end(),
                                                      [](double d) { return std::abs(d) < 5.0; })) /
                    s.n;
    // Cycles of the angle's own foot; unsided angles (pelvis, trunk) take both feet's cycles.
    const std::string_view name = sim::angle_name(a);
    const int side = side_of_angle(name);
    std::vector<double> dmax, dmin, drom;
    for (int cs = 0; cs < 2; ++cs) {
      if (side >= 0 && cs != side) continue;
      for (const Stride& c : cycles[static_cast<size_t>(cs)]) {
        double tmax = -INFINITY, tmin = INFINITY, emax = -INFINITY, emin = INFINITY;
        int in_cycle = 0, with_estimate = 0;
        for (size_t f = 0; f < frames.size(); ++f) {
          const double ts = frames[f].stamp.seconds();
          if (ts < c.t_start || ts > c.t_end || injected[f]) continue;
          const double t = sim::rad_to_deg(frames[f].angles_rad[ai]);
          if (!std::isfinite(t)) continue;
          ++in_cycle;
          tmax = std::max(tmax, t);
          tmin = std::min(tmin, t);
          const EstimateRow* row = row_of(f);
          if (row == nullptr || !row->angles_deg[ai]) continue;
          // The estimate unwrapped next to the truth, so a wrap at +-180 does not fake a ROM.
          const double e = t + wrap_deg(*row->angles_deg[ai] - t);
          ++with_estimate;
          emax = std::max(emax, e);
          emin = std::min(emin, e);
        }
        // A cycle counts when the tracker covered at least half of its frames.
        if (in_cycle < 3 || 2 * with_estimate < in_cycle) continue;
        dmax.push_back(emax - tmax);
        dmin.push_back(emin - tmin);
        drom.push_back((emax - emin) - (tmax - tmin));
      }
    }
    CycleScore& cyc = s.cycles;
    cyc.n = static_cast<int>(dmax.size());
    auto mae = [](const std::vector<double>& v) {
      if (v.empty()) return kNaN;
      double sum = 0.0;
      for (double x : v) sum += std::abs(x);
      return sum / static_cast<double>(v.size());
    };
    cyc.max_mae_deg = mae(dmax);
    cyc.min_mae_deg = mae(dmin);
    cyc.rom_mae_deg = mae(drom);
    cyc.max_signed_deg = mean_of(dmax);
    cyc.min_signed_deg = mean_of(dmin);
    cyc.rom_signed_deg = mean_of(drom);
    report.angles[std::string(name)] = s;
  }

  // --- Gait: the tracker's events, or Zeni's from its trajectories ---
  std::vector<double> t_s(frames.size());
  for (size_t f = 0; f < frames.size(); ++f) t_s[f] = frames[f].stamp.seconds();
  auto est_track = [&](sim::Joint j) {
    Track track(frames.size());
    for (size_t f = 0; f < frames.size(); ++f) {
      if (injected[f]) continue;
      if (const EstimateRow* row = row_of(f))
        track[f] = row->p_RJ[static_cast<size_t>(sim::index(j))];
    }
    return track;
  };
  auto true_track = [&](sim::Joint j) {
    Track track(frames.size());
    for (size_t f = 0; f < frames.size(); ++f) {
      const Eigen::Vector3d& p = frames[f].p_RJ[static_cast<size_t>(sim::index(j))];
      if (p.allFinite()) track[f] = p;
    }
    return track;
  };
  const std::array<Track, 2> est_ankle = {est_track(sim::Joint::kAnkleL),
                                          est_track(sim::Joint::kAnkleR)};
  const std::array<Track, 2> true_ankle = {true_track(sim::Joint::kAnkleL),
                                           true_track(sim::Joint::kAnkleR)};
  std::vector<sim::GaitEvent> est_events;
  if (run.estimates.events) {
    est_events = *run.estimates.events;
    report.gait_source = "events";
    report.gait_note = "gait events given by the tracker";
  } else {
    const Track pelvis = est_track(sim::Joint::kPelvis);
    const bool has_pelvis =
        std::any_of(pelvis.begin(), pelvis.end(), [](const auto& p) { return p.has_value(); });
    const std::array<Track, 2> heel = {est_track(sim::Joint::kHeelL),
                                       est_track(sim::Joint::kHeelR)};
    const std::array<Track, 2> toe = {est_track(sim::Joint::kToeL), est_track(sim::Joint::kToeR)};
    std::array<std::vector<double>, 2> heel_x, toe_x;
    bool any = false;
    for (size_t s = 0; s < 2; ++s) {
      heel_x[s].assign(frames.size(), kNaN);
      toe_x[s].assign(frames.size(), kNaN);
      for (size_t f = 0; f < frames.size(); ++f) {
        if (has_pelvis && !pelvis[f]) continue;
        const double ref = has_pelvis ? pelvis[f]->x() : 0.0;
        if (heel[s][f]) heel_x[s][f] = heel[s][f]->x() - ref;
        if (toe[s][f]) toe_x[s][f] = toe[s][f]->x() - ref;
        any = any || heel[s][f] || toe[s][f];
      }
    }
    if (any) {
      est_events = zeni_events(t_s, heel_x, toe_x, options.zeni_window_s);
      report.gait_source = "zeni";
      report.gait_note = has_pelvis
                             ? "events by Zeni (2008) from the estimated heel and toe relative to "
                               "the estimated pelvis"
                             : "events by Zeni (2008) from the estimated heel and toe relative to "
                               "the rollator frame origin (no pelvis estimated; the rollator moves "
                               "with the subject, so this stands in for the pelvis)";
    } else {
      report.gait_source = "none";
      report.gait_note = "no events and no heel or toe estimated: no gait figures";
    }
  }
  // Events.
  for (int k = 0; k < 2; ++k) {
    const auto kind = static_cast<sim::GaitEventKind>(k);
    EventScore total;
    std::vector<double> tt_all, te_all;
    int n = 0, detected = 0, matched = 0;
    double abs_sum = 0.0, signed_sum = 0.0;
    for (int side = 0; side < 2; ++side) {  // matched per side, pooled
      std::vector<double> tt, te;
      for (const sim::GaitEvent& e : truth.events) {
        if (e.kind == kind && e.side == side) tt.push_back(e.t_s);
      }
      for (const sim::GaitEvent& e : est_events) {
        if (e.kind == kind && e.side == side) te.push_back(e.t_s);
      }
      const EventScore s = match_events(tt, te, options.event_tolerance_s);
      n += s.n;
      detected += s.detected;
      matched += s.matched;
      if (s.matched > 0) {
        abs_sum += s.mae_ms * s.matched;
        signed_sum += s.bias_ms * s.matched;
      }
    }
    total.n = n;
    total.detected = detected;
    total.matched = matched;
    total.recall = n > 0 ? static_cast<double>(matched) / n : kNaN;
    total.precision = detected > 0 ? static_cast<double>(matched) / detected : kNaN;
    total.mae_ms = matched > 0 ? abs_sum / matched : kNaN;
    total.bias_ms = matched > 0 ? signed_sum / matched : kNaN;
    report.events[kEventNames[static_cast<size_t>(k)]] = total;
  }
  // Strides: each true stride matched to the tracker's stride of the same foot whose heel
  // strike is nearest (within the tolerance), one to one.
  {
    std::vector<Stride> true_strides;
    std::vector<const sim::StrideRecord*> true_records;
    if (!truth.strides.empty()) {
      for (const sim::StrideRecord& s : truth.strides) {
        true_strides.push_back({s.side, s.t_start_s, s.t_end_s});
        true_records.push_back(&s);
      }
    } else {
      true_strides = strides_from_events(truth.events);
      true_records.assign(true_strides.size(), nullptr);
    }
    const std::vector<Stride> est_strides = strides_from_events(est_events);
    std::vector<bool> used(est_strides.size());
    std::array<GaitParamScore, 4> params;
    // Step length and width at a heel strike, from both ankles in the rollator frame (its x is
    // the direction of progression): the same estimator on truth and estimate, so a perfect
    // tracker scores zero whatever the footprint definition of gt/strides.csv.
    auto step = [](const std::array<Track, 2>& ankle, const std::vector<double>& t, int side,
                   double at) -> std::optional<Eigen::Vector2d> {
      const auto own = track_at(t, ankle[static_cast<size_t>(side)], at);
      const auto other = track_at(t, ankle[static_cast<size_t>(1 - side)], at);
      if (!own || !other) return std::nullopt;
      return Eigen::Vector2d(own->x() - other->x(), std::abs(own->y() - other->y()));
    };
    for (size_t i = 0; i < true_strides.size(); ++i) {
      const Stride& ts = true_strides[i];
      int best = -1;
      double best_gap = options.stride_match_tolerance_s;
      for (size_t j = 0; j < est_strides.size(); ++j) {
        if (used[j] || est_strides[j].side != ts.side) continue;
        const double gap = std::abs(est_strides[j].t_start - ts.t_start);
        if (gap <= best_gap) {
          best_gap = gap;
          best = static_cast<int>(j);
        }
      }
      if (best < 0) continue;
      used[static_cast<size_t>(best)] = true;
      const Stride& es = est_strides[static_cast<size_t>(best)];
      const double true_time =
          true_records[i] != nullptr ? true_records[i]->stride_time_s : ts.t_end - ts.t_start;
      const double est_time = es.t_end - es.t_start;
      params[2].truth.push_back(true_time);
      params[2].estimate.push_back(est_time);
      params[3].truth.push_back(true_records[i] != nullptr ? true_records[i]->cadence_spm
                                                           : 120.0 / true_time);
      params[3].estimate.push_back(120.0 / est_time);
      const auto st = step(true_ankle, t_s, ts.side, ts.t_start);
      const auto se = step(est_ankle, t_s, es.side, es.t_start);
      if (st && se) {
        params[0].truth.push_back(st->x());
        params[0].estimate.push_back(se->x());
        params[1].truth.push_back(st->y());
        params[1].estimate.push_back(se->y());
      }
    }
    for (size_t p = 0; p < params.size(); ++p) {
      GaitParamScore& g = params[p];
      g.n = static_cast<int>(g.truth.size());
      std::vector<double> d(g.truth.size()), ad(g.truth.size());
      for (size_t i = 0; i < d.size(); ++i) {
        d[i] = g.estimate[i] - g.truth[i];
        ad[i] = std::abs(d[i]);
      }
      g.mae = mean_of(ad);
      g.bias = mean_of(d);
      g.agreement = agreement(g.truth, g.estimate);
      report.gait[kGaitParamNames[p]] = std::move(g);
    }
  }

  fill_latency(run, report);

  // --- Message ---
  std::ostringstream m;
  m << (run.reference ? "reference tracker " : "tracker ") << run.tracker << " on " << truth.scene
    << " (sensor " << truth.sensor_id << "): " << report.frames_estimated << " of "
    << report.frames_total << " frames estimated";
  if (expected_total == 0) m << "; no joint was expected (none visible)";
  if (!report.budget_met) m << "; latency over budget";
  if (report.outliers) {
    m << "; " << report.outliers->injected << " corrupted frames (" << report.outliers->kind << " "
      << fmt(-1, 1000.0 * report.outliers->depth_m)
      << " mm) scored apart and left out of the accuracy figures";
  }
  report.message = m.str();
  return report;
}

std::string ScoreReport::brief() const {
  std::ostringstream o;
  o << (reference ? "[reference] " : "") << tracker << " on " << scene << "/" << sensor << ": "
    << frames_estimated << "/" << frames_total << " frames, detection "
    << fmt(1, 100.0 * detection_rate) << " %, MPJPE " << fmt(1, mpjpe_mm) << " mm, PA-MPJPE "
    << fmt(1, pa_mpjpe_mm) << " mm";
  if (!angles.empty()) {
    double sum = 0.0;
    int n = 0;
    for (const auto& [name, a] : angles) {
      sum += a.mae_deg;
      ++n;
    }
    o << ", angle MAE " << fmt(2, sum / n) << " deg (" << n << " angles)";
  }
  if (latency_ms.n > 0) {
    o << ", latency median " << fmt(2, latency_ms.median) << " / p99 " << fmt(2, latency_ms.p99)
      << " ms (budget median <= " << fmt(1, budget_ms) << ", p99 <= " << fmt(1, period_ms()) << ": "
      << (budget_met ? "met" : "NOT met") << ")";
  }
  if (outliers) {
    o << ", outliers " << outliers->injected << " injected: " << outliers->followed << " followed, "
      << outliers->disturbed << " disturbed, " << outliers->rejected << " rejected";
    if (outliers->unaffected > 0) o << ", " << outliers->unaffected << " unaffected";
    if (std::isfinite(outliers->max_jump_mm))
      o << " (max jump " << fmt(1, outliers->max_jump_mm) << " mm)";
  }
  return o.str();
}

std::string ScoreReport::full() const {
  std::ostringstream o;
  char line[256];
  o << brief() << "\n" << message << "\n\n";
  o << "frames: total " << frames_total << ", estimated " << frames_estimated << ", detection rate "
    << fmt(4, detection_rate) << (all_joints ? " (all joints)" : " (visible joints)") << "\n";
  o << "MPJPE " << fmt(2, mpjpe_mm) << " mm, PA-MPJPE " << fmt(2, pa_mpjpe_mm) << " mm ("
    << pa_frames << " frames)";
  for (const auto& [k, v] : pck) o << ", PCK@" << k << " " << fmt(4, v);
  o << "\n\n";
  if (!joints.empty()) {
    std::snprintf(line, sizeof line, "%-12s %6s %9s %9s %9s %9s %9s %7s\n", "joint", "n", "mean_mm",
                  "std_mm", "rmse_mm", "median_mm", "p95_mm", "detect");
    o << line;
    for (const auto& [name, j] : joints) {
      std::snprintf(line, sizeof line, "%-12s %6d %9.2f %9.2f %9.2f %9.2f %9.2f %7.3f\n",
                    name.c_str(), j.n, j.error_mm.mean, j.error_mm.std, j.error_mm.rmse,
                    j.error_mm.median, j.error_mm.p95, j.detection_rate);
      o << line;
    }
    o << "\n";
  }
  if (!angles.empty()) {
    std::snprintf(line, sizeof line, "%-22s %6s %8s %8s %8s | %4s %8s %8s %8s %8s %8s %8s\n",
                  "angle", "n", "mae", "rmse", "bias", "cyc", "max_mae", "min_mae", "rom_mae",
                  "max_sgn", "min_sgn", "rom_sgn");
    o << line;
    for (const auto& [name, a] : angles) {
      const CycleScore& c = a.cycles;
      std::snprintf(line, sizeof line,
                    "%-22s %6d %8.3f %8.3f %8.3f | %4d %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f\n",
                    name.c_str(), a.n, a.mae_deg, a.rmse_deg, a.bias_deg, c.n, c.max_mae_deg,
                    c.min_mae_deg, c.rom_mae_deg, c.max_signed_deg, c.min_signed_deg,
                    c.rom_signed_deg);
      o << line;
    }
    o << "\n";
  }
  o << "gait (" << gait_source << "): " << gait_note << "\n";
  for (const char* name : kGaitParamNames) {
    const auto it = gait.find(name);
    if (it == gait.end()) continue;
    const GaitParamScore& g = it->second;
    std::snprintf(line, sizeof line,
                  "  %-14s n %4d  mae %9.4f  bias %9.4f  BA limits [%9.4f, %9.4f]  ICC %7.4f\n",
                  name, g.n, g.mae, g.bias, g.agreement.loa_low, g.agreement.loa_high,
                  g.agreement.icc);
    o << line;
  }
  for (const char* name : kEventNames) {
    const auto it = events.find(name);
    if (it == events.end()) continue;
    const EventScore& e = it->second;
    std::snprintf(line, sizeof line,
                  "  %-14s n %4d  found %4d  recall %6.3f  precision %6.3f  mae %7.2f ms\n", name,
                  e.n, e.detected, e.recall, e.precision, e.mae_ms);
    o << line;
  }
  if (latency_ms.n > 0) {
    std::snprintf(line, sizeof line,
                  "latency: n %d  mean %.3f  median %.3f  p95 %.3f  p99 %.3f  max %.3f ms; budget "
                  "median <= %.2f, p99 <= %.2f ms: %s\n",
                  latency_ms.n, latency_ms.mean, latency_ms.median, latency_ms.p95, latency_ms.p99,
                  latency_ms.max, budget_ms, period_ms(), budget_met ? "met" : "NOT met");
    o << line;
  } else {
    o << "latency: not timed (scored from a file)\n";
  }
  if (outliers) {
    std::snprintf(line, sizeof line,
                  "outliers (%s, %+.0f mm; followed = a joint moved > %.2f of its displacement "
                  "with the corruption, against the clean twin): %d injected, %d followed, %d "
                  "disturbed, %d rejected, %d unaffected\n",
                  outliers->kind.c_str(), 1000.0 * outliers->depth_m, outliers->follow_fraction,
                  outliers->injected, outliers->followed, outliers->disturbed, outliers->rejected,
                  outliers->unaffected);
    o << line;
    for (const OutlierFrameScore& f : outliers->frames) {
      std::snprintf(line, sizeof line,
                    "  frame %6lld t %8.3f s  %-10s jump %7.1f mm  ratio %6.3f along %6.3f (%s, "
                    "displaced %.1f mm)  error %.1f mm vs clean %.1f mm\n",
                    static_cast<long long>(f.frame), f.t_s, f.outcome.c_str(), f.jump_mm, f.ratio,
                    f.along_ratio, f.joint.empty() ? "-" : f.joint.c_str(), f.displacement_mm,
                    f.error_mm, f.clean_error_mm);
      o << line;
    }
  }
  return o.str();
}

}  // namespace gaitbench::bench
