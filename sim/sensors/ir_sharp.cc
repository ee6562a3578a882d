#include "sim/sensors/ir_sharp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "sim/core/errors.h"
#include "sim/core/random.h"

namespace gaitbench::sim {
namespace {

struct TablePoint {
  double distance_m;
  double voltage_v;
};

// Typical output voltage against distance (REFERENCES.md: Webots GP2Y0A02YK0F model table).
constexpr std::array<TablePoint, 15> kTable = {{{0.15, 2.75},
                                                {0.2, 2.51},
                                                {0.3, 1.99},
                                                {0.4, 1.52},
                                                {0.5, 1.25},
                                                {0.6, 1.04},
                                                {0.7, 0.87},
                                                {0.8, 0.79},
                                                {0.9, 0.74},
                                                {1.0, 0.69},
                                                {1.1, 0.60},
                                                {1.2, 0.55},
                                                {1.3, 0.50},
                                                {1.4, 0.47},
                                                {1.5, 0.45}}};
constexpr size_t kLast = kTable.size() - 1;

double sign(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

// One-sided three-point end slope, limited to keep the curve monotone (Fritsch and Carlson 1980;
// the usual end condition of monotone piecewise-cubic interpolation). h0, d0: the end interval's
// width and secant; h1, d1: the next one's.
double end_slope(double h0, double h1, double d0, double d1) {
  double m = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
  if (sign(m) != sign(d0)) {
    m = 0.0;
  } else if (sign(d0) != sign(d1) && std::abs(m) > 3.0 * std::abs(d0)) {
    m = 3.0 * d0;
  }
  return m;
}

bool is_hit(double d, double max_m) { return std::isfinite(d) && d > 0.0 && d <= max_m; }

}  // namespace

bool* IrSharpEffects::find(std::string_view name) {
  if (name == "voltage_noise") return &voltage_noise;
  if (name == "timing_jitter") return &timing_jitter;
  if (name == "beam_spread") return &beam_spread;
  if (name == "fold_back") return &fold_back;
  if (name == "adc_quantisation") return &adc_quantisation;
  return nullptr;
}

void IrSharpParams::validate() const {
  if (!(beam_half_angle_rad >= 0 && beam_half_angle_rad <= deg_to_rad(30))) {
    throw ParamError("beam_half_angle_rad", "must be in [0, 30 deg]");
  }
  if (ring_rays < 0 || ring_rays > 64) {
    throw ParamError("ring_rays", "must be in [0, 64], got " + std::to_string(ring_rays));
  }
  if (!(centre_weight > 0 && centre_weight <= 1)) {
    throw ParamError("centre_weight", "must be in (0, 1]");
  }
  if (ring_rays == 0 && centre_weight != 1.0) {
    throw ParamError("centre_weight", "must be 1 when there are no ring rays");
  }
  if (!(max_ray_m > kTable[kLast].distance_m && max_ray_m <= 100)) {
    throw ParamError("max_ray_m", "must be in (1.5, 100]");
  }
  if (!(peak_distance_m > 0.0 && peak_distance_m < kTable[1].distance_m)) {
    throw ParamError("peak_distance_m", "must be in (0, 0.2)");
  }
  if (!(contact_voltage_v >= 0 && contact_voltage_v < kTable[0].voltage_v)) {
    throw ParamError("contact_voltage_v", "must be in [0, 2.75)");
  }
  if (!(no_target_voltage_v >= 0 && no_target_voltage_v < kTable[kLast].voltage_v)) {
    throw ParamError("no_target_voltage_v", "must be in [0, 0.45): below the table's last point");
  }
  if (!(noise_fraction >= 0 && noise_fraction < 1)) {
    throw ParamError("noise_fraction", "must be in [0, 1)");
  }
  if (!(adc_reference_v > 0 && adc_reference_v <= 50)) {
    throw ParamError("adc_reference_v", "must be in (0, 50]");
  }
  if (adc_bits < 1 || adc_bits > 16) {
    throw ParamError("adc_bits", "must be in [1, 16], got " + std::to_string(adc_bits));
  }
  if (!(period_mean_s > 0 && period_mean_s <= 10)) {
    throw ParamError("period_mean_s", "must be in (0, 10]");
  }
  if (!(period_tolerance_s >= 0 && period_tolerance_s < period_mean_s)) {
    throw ParamError("period_tolerance_s", "must be in [0, period_mean_s): periods stay > 0");
  }
  if (!(fit_coefficient_cm > 0 && std::isfinite(fit_coefficient_cm))) {
    throw ParamError("fit_coefficient_cm", "must be > 0");
  }
  if (!(fit_exponent < 0 && std::isfinite(fit_exponent))) {
    throw ParamError("fit_exponent", "must be < 0");
  }
  if (!(valid_min_m > 0 && valid_max_m > valid_min_m && std::isfinite(valid_max_m))) {
    throw ParamError("valid_min_m", "need 0 < valid_min_m < valid_max_m");
  }
}

IrSharp::IrSharp(const IrSharpParams& params) : params_(params) {
  params_.validate();

  // The ray cone in the body frame: the axis, then the ring counter-clockwise from +y seen from
  // behind the sensor.
  rays_.push_back(IrRay{Eigen::Vector3d::UnitX(), params_.centre_weight});
  const double alpha = params_.beam_half_angle_rad;
  for (int k = 0; k < params_.ring_rays; ++k) {
    const double phi = 2.0 * kPi * k / params_.ring_rays;
    const Eigen::Vector3d d(std::cos(alpha), std::sin(alpha) * std::cos(phi),
                            std::sin(alpha) * std::sin(phi));
    rays_.push_back(IrRay{d.normalized(), (1.0 - params_.centre_weight) / params_.ring_rays});
  }

  // Monotone Hermite slopes at the table points: weighted harmonic mean of the neighbouring
  // secants inside (Fritsch and Butland 1984), limited one-sided formulas at the ends.
  std::array<double, kTable.size() - 1> h{};
  std::array<double, kTable.size() - 1> secant{};
  for (size_t i = 0; i < kLast; ++i) {
    h[i] = kTable[i + 1].distance_m - kTable[i].distance_m;
    secant[i] = (kTable[i + 1].voltage_v - kTable[i].voltage_v) / h[i];
  }
  slopes_.assign(kTable.size(), 0.0);
  for (size_t i = 1; i < kLast; ++i) {
    if (secant[i - 1] * secant[i] <= 0.0) continue;
    const double w1 = 2.0 * h[i] + h[i - 1];
    const double w2 = h[i] + 2.0 * h[i - 1];
    slopes_[i] = (w1 + w2) / (w1 / secant[i - 1] + w2 / secant[i]);
  }
  slopes_[0] = end_slope(h[0], h[1], secant[0], secant[1]);
  slopes_[kLast] = end_slope(h[kLast - 1], h[kLast - 2], secant[kLast - 1], secant[kLast - 2]);

  // Beyond the table: V = V_nt + (V_end - V_nt) exp(-(d - d_end) / L), whose slope at d_end,
  // -(V_end - V_nt) / L, matches the curve's end slope.
  const double drop = kTable[kLast].voltage_v - params_.no_target_voltage_v;
  far_decay_m_ = drop / std::max(-slopes_[kLast], 1e-6);
  peak_voltage_v_ = table_voltage(params_.peak_distance_m);
}

double IrSharp::table_voltage(double d) const {
  if (d <= kTable[0].distance_m) {
    // Below the table (a peak set nearer than 0.15 m): straight on along the end slope.
    return kTable[0].voltage_v + slopes_[0] * (d - kTable[0].distance_m);
  }
  if (d >= kTable[kLast].distance_m) {
    const double drop = kTable[kLast].voltage_v - params_.no_target_voltage_v;
    return params_.no_target_voltage_v +
           drop * std::exp(-(d - kTable[kLast].distance_m) / far_decay_m_);
  }
  const auto upper =
      std::upper_bound(kTable.begin(), kTable.end(), d,
                       [](double x, const TablePoint& p) { return x < p.distance_m; });
  const auto i = static_cast<size_t>(upper - kTable.begin()) - 1;
  const double hi = kTable[i + 1].distance_m - kTable[i].distance_m;
  const double t = (d - kTable[i].distance_m) / hi;
  const double t2 = t * t;
  const double t3 = t2 * t;
  const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
  const double h10 = t3 - 2.0 * t2 + t;
  const double h01 = -2.0 * t3 + 3.0 * t2;
  const double h11 = t3 - t2;
  return h00 * kTable[i].voltage_v + h10 * hi * slopes_[i] + h01 * kTable[i + 1].voltage_v +
         h11 * hi * slopes_[i + 1];
}

double IrSharp::voltage_at(double distance_m) const {
  if (!std::isfinite(distance_m)) return params_.no_target_voltage_v;
  const double d = std::max(distance_m, 0.0);
  if (d < params_.peak_distance_m) {
    if (!params_.effects.fold_back) return peak_voltage_v_;
    const double share = d / params_.peak_distance_m;
    return params_.contact_voltage_v + (peak_voltage_v_ - params_.contact_voltage_v) * share;
  }
  return table_voltage(d);
}

double IrSharp::effective_distance(std::span<const double> hit_distances_m) const {
  const size_t n = params_.effects.beam_spread ? rays_.size() : 1;
  double sum_power = 0.0;     // sum w / d^2
  double sum_position = 0.0;  // sum w / d^3: power times spot position (~ 1/d)
  for (size_t i = 0; i < n && i < hit_distances_m.size(); ++i) {
    const double d = hit_distances_m[i];
    if (!is_hit(d, params_.max_ray_m)) continue;
    const double power = rays_[i].weight / (d * d);
    sum_power += power;
    sum_position += power / d;
  }
  if (!(sum_power > 0.0)) return kNoHit;
  return sum_power / sum_position;
}

double IrSharp::adc_step_v() const {
  return params_.adc_reference_v / static_cast<double>((1 << params_.adc_bits) - 1);
}

uint16_t IrSharp::adc_code(double voltage_v) const {
  const double full = static_cast<double>((1 << params_.adc_bits) - 1);
  const double counts = std::clamp(voltage_v / params_.adc_reference_v * full, 0.0, full);
  return static_cast<uint16_t>(std::lround(counts));
}

double IrSharp::fitted_distance(double voltage_v) const {
  const double v = std::max(voltage_v, adc_step_v());
  return 0.01 * params_.fit_coefficient_cm * std::pow(v, params_.fit_exponent);
}

IrSharpState IrSharp::make_state(uint64_t seed, std::string_view component) const {
  const std::string prefix(component);
  IrSharpState state;
  state.seed = seed;
  state.voltage_key = stable_hash(prefix + ".voltage");
  state.timing_key = stable_hash(prefix + ".timing");
  RandomStream phase(seed, prefix + ".phase", 0);
  state.start_s = phase.uniform(0.0, params_.period_mean_s);
  return state;
}

Stamp IrSharp::update_time(const IrSharpState& state, int64_t i) const {
  if (i < 0) throw InputError("ir_sharp: update index must be >= 0");
  const bool jitter = params_.noise && params_.effects.timing_jitter;
  double t = static_cast<double>(i + 1) * params_.period_mean_s;
  if (jitter) {
    RandomStream rng(state.seed, state.timing_key, static_cast<uint64_t>(i));
    t += state.start_s + params_.period_tolerance_s * (rng.uniform() - 0.5);
  }
  return Stamp::from_seconds(t);
}

Stamp IrSharp::measurement_time(const IrSharpState& state, int64_t i) const {
  const Stamp end = update_time(state, i);
  const bool jitter = params_.noise && params_.effects.timing_jitter;
  const Stamp begin =
      i > 0 ? update_time(state, i - 1) : Stamp::from_seconds(jitter ? state.start_s : 0.0);
  return Stamp::from_ns(begin.ns + (end.ns - begin.ns) / 2);
}

int64_t IrSharp::update_count(const IrSharpState& state, double duration_s) const {
  if (!(duration_s > 0.0)) return 0;
  // Every update before i0 is due before duration_s: t_j <= t_start + (j + 1) T + tol / 2.
  const double start = params_.noise && params_.effects.timing_jitter ? state.start_s : 0.0;
  int64_t i = std::max<int64_t>(
      0, static_cast<int64_t>(std::floor((duration_s - start) / params_.period_mean_s)) - 2);
  const Stamp end = Stamp::from_seconds(duration_s);
  while (update_time(state, i) < end) ++i;
  return i;
}

IrSharpReading IrSharp::read(std::span<const double> hit_distances_m, const IrSharpState& state,
                             int64_t update) const {
  if (hit_distances_m.size() != rays_.size()) {
    throw InputError("ir_sharp: expected " + std::to_string(rays_.size()) + " ray distances, got " +
                     std::to_string(hit_distances_m.size()));
  }
  if (update < 0) throw InputError("ir_sharp: update index must be >= 0");
  double v = voltage_at(effective_distance(hit_distances_m));
  if (params_.noise && params_.effects.voltage_noise && params_.noise_fraction > 0.0) {
    RandomStream rng(state.seed, state.voltage_key, static_cast<uint64_t>(update));
    v = std::max(0.0, v * (1.0 + params_.noise_fraction * rng.normal()));
  }
  IrSharpReading reading;
  reading.adc_code = adc_code(v);
  reading.voltage_v = params_.effects.adc_quantisation ? reading.adc_code * adc_step_v() : v;
  reading.distance_m = fitted_distance(reading.voltage_v);
  reading.valid =
      reading.distance_m >= params_.valid_min_m && reading.distance_m <= params_.valid_max_m;
  return reading;
}

}  // namespace gaitbench::sim
