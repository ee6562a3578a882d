#pragma once
// Sharp GP2Y0A02YK0F infrared ranger (PSD triangulation, 20-150 cm, analogue output) read through
// a 10-bit ADC: the distances the Simulator's ray casts found turned into what a program on the
// walker reads, the voltage, the distance the usual inverse fit makes of it, and a valid flag, at
// the sensor's own irregular update times.
//
// Model.
// - Beam: a narrow cone of rays in the sensor body frame B (x forward along the beam, y left,
//   z up; origin at the sensor): one on the axis and `ring_rays` evenly around a ring at
//   beam_half_angle_rad, with weights (centre_weight on the axis, the rest shared by the ring)
//   standing for the share of the emitter's power each carries. The Simulator casts each ray up
//   to ray_length_m() and hands back the hit distances in rays() order (kNoHit where none).
// - Combining: the PSD reports the centroid of the light spot on it, and in a triangulating
//   ranger a spot from distance d sits at a position proportional to 1/d. So the rays combine in
//   inverse distance, each weighted by the power it returns, w_i / d_i^2:
//     1 / d_eff = sum(w_i d_i^-3) / sum(w_i d_i^-2)
//   A ranger half on an ankle and half on the wall behind reads in between, pulled toward the
//   nearer, brighter return. No ray hitting anything is "no target".
// - Voltage: the Webots table (REFERENCES.md), interpolated by a monotone piecewise-cubic Hermite
//   (Fritsch and Carlson 1980, with Fritsch and Butland 1984 slopes), so the curve passes through
//   every table point, never overshoots and falls strictly with distance. Beyond the last point
//   (1.5 m) it decays exponentially toward no_target_voltage_v, continuous in value and slope;
//   no target at all reads no_target_voltage_v. Below peak_distance_m (the table's maximum,
//   0.15 m) the voltage falls again, linearly to contact_voltage_v at 0 m (the fold-back: a very
//   near target reads as far; the datasheet curve's shape there is not in a stored source).
// - Noise: Gaussian, noise_fraction of the voltage (REFERENCES.md: about 1.5 %), independent per
//   update. Then the ADC: round(V / Vref * (2^bits - 1)) counts, one count = Vref / (2^bits - 1).
// - Distance: the common fit d_cm = 60.374 V^-1.16 of the quantised voltage (REFERENCES.md); it
//   is not the inverse of the table (it reads 9 % short at 0.3 m, 7 % at 0.4, 0.5 and 1.0 m), as
//   it is not on the real device either. Valid when that distance is within [0.2, 1.5] m.
// - Timing: the datasheet's measuring cycle 38.3 +- 9.6 ms is a tolerance band; the model keeps
//   every period inside it with the mean at 38.3 ms: update i (the i-th new output) comes at
//     t_i = t_start + (i + 1) * period_mean_s + j_i,  j_i uniform on +-period_tolerance_s / 2,
//   so consecutive periods span exactly 38.3 +- 9.6 ms (triangular, sigma = 9.6 / sqrt(6) =
//   3.9 ms), are strictly increasing, and t_i is a pure function of (seed, i). t_start, uniform
//   on [0, period_mean_s), desynchronises sensors. The output at t_i reports the measurement of
//   the cycle that ends there: cast the rays at measurement_time(i), the middle of that cycle.
// Not modelled: the spot's size on the target beyond the ray cone, surface colour and incidence
// (the triangulation is built to ignore them), ambient light, device-to-device curve spread
// (datasheet: 0.25-0.55 V at 150 cm), the emitter-detector baseline (rays start at the origin).
//
// Randomness (sim/core/random.h), for component prefix P (the Simulator passes "sensors.<id>"):
// voltage noise from stream (seed, P + ".voltage", i), update jitter from (seed, P + ".timing",
// i), the start phase from (seed, P + ".phase", 0).

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "sim/core/stamp.h"
#include "sim/core/units.h"

namespace gaitbench::sim {

// Each effect by name; all on by default. The `noise` flag of IrSharpParams gates the first two
// (the random ones); the others are the device's behaviour and stay as set.
struct IrSharpEffects {
  bool voltage_noise = true;     // Gaussian noise, noise_fraction of the voltage
  bool timing_jitter = true;     // periods spread over the tolerance band, random start phase
  bool beam_spread = true;       // the weighted cone of rays; off: the axis ray alone
  bool fold_back = true;         // the voltage falls below peak_distance_m; off: held at the peak
  bool adc_quantisation = true;  // the ADC's counts; off: the analogue voltage as is

  static constexpr std::array<std::string_view, 5> kNames = {
      "voltage_noise", "timing_jitter", "beam_spread", "fold_back", "adc_quantisation"};
  // The flag called `name` (one of kNames); nullptr when there is no such effect.
  bool* find(std::string_view name);
};

struct IrSharpParams {
  // rad, ring of the ray cone: a model choice (the datasheet gives no beam angle).
  double beam_half_angle_rad = deg_to_rad(2.5);
  int ring_rays = 6;              // rays on the ring, besides the axis ray (a model choice)
  double centre_weight = 0.4;     // share of the beam on the axis ray, the rest on the ring (ditto)
  double max_ray_m = 5.0;         // m, length of the casts: beyond, a surface counts as no hit
  double peak_distance_m = 0.15;  // m, the voltage maximum (REFERENCES.md Webots table: 0.15 m)
  double contact_voltage_v = 0.35;  // V at 0 m, the foot of the fold-back: a model choice
  // V with no target in range: a model choice in the 0.3-0.4 V such sensors give with nothing in
  // view (not in a stored source; REFERENCES.md: 0.25-0.55 V at 150 cm).
  double no_target_voltage_v = 0.35;
  double noise_fraction = 0.015;       // of the voltage, 1 sigma (REFERENCES.md: about 1.5 %)
  double adc_reference_v = 5.0;        // V, ADC full scale (REFERENCES.md: 10-bit ADC at 5 V)
  int adc_bits = 10;                   // (REFERENCES.md: 10-bit ADC at 5 V)
  double period_mean_s = 0.0383;       // s (REFERENCES.md: update period 38.3 +- 9.6 ms)
  double period_tolerance_s = 0.0096;  // s, half-width of the band (REFERENCES.md)
  double fit_coefficient_cm = 60.374;  // d_cm = 60.374 V^-1.16 (REFERENCES.md: a common fit)
  double fit_exponent = -1.16;         // (REFERENCES.md: a common fit)
  double valid_min_m = 0.2;  // m, valid range of the fitted distance (REFERENCES.md: 20-150 cm)
  double valid_max_m = 1.5;  // m
  bool noise = true;         // false: no voltage noise, no timing jitter (see effects)
  IrSharpEffects effects;

  void validate() const;  // throws ParamError naming the field
};

struct IrRay {
  Eigen::Vector3d direction_B = Eigen::Vector3d::UnitX();  // unit, sensor body frame
  double weight = 1.0;  // share of the beam; the weights of rays() sum to 1
};

// Per-run state of one sensor: its random-stream keys and start phase. Made by
// IrSharp::make_state; immutable during the run.
struct IrSharpState {
  uint64_t seed = 0;
  uint64_t voltage_key = 0;  // stable_hash(P + ".voltage")
  uint64_t timing_key = 0;   // stable_hash(P + ".timing")
  double start_s = 0.0;      // t_start, s
};

// What the program on the walker reads at one update.
struct IrSharpReading {
  double distance_m = 0.0;  // the inverse fit of voltage_v; finite (voltage floored at one count)
  double voltage_v = 0.0;   // V at the ADC: quantised (unless adc_quantisation is off)
  uint16_t adc_code = 0;    // counts, 0 .. 2^bits - 1
  bool valid = false;       // distance_m within [valid_min_m, valid_max_m]
};

class IrSharp {
 public:
  // A ray that hit nothing within ray_length_m(). Any non-finite, non-positive or longer distance
  // is taken the same way.
  static constexpr double kNoHit = std::numeric_limits<double>::infinity();

  // Throws ParamError (params.validate()).
  explicit IrSharp(const IrSharpParams& params);

  const IrSharpParams& params() const { return params_; }
  // The rays to cast, in the order read() expects their distances.
  std::span<const IrRay> rays() const { return rays_; }
  double ray_length_m() const { return params_.max_ray_m; }

  // The sensor's state for a run: `component` is the random-stream prefix ("sensors.<id>").
  IrSharpState make_state(uint64_t seed, std::string_view component) const;
  // When update i (i >= 0) appears at the output: strictly increasing in i.
  Stamp update_time(const IrSharpState& state, int64_t i) const;
  // The middle of the measuring cycle that update i reports: when to cast its rays.
  Stamp measurement_time(const IrSharpState& state, int64_t i) const;
  // Updates whose time falls within [0, duration_s).
  int64_t update_count(const IrSharpState& state, double duration_s) const;

  // The reading of update i from the hit distances of rays() (same order and count). Throws
  // InputError for a wrong count or a negative update. Allocates nothing.
  IrSharpReading read(std::span<const double> hit_distances_m, const IrSharpState& state,
                      int64_t update) const;

  // The pure pieces of read(), for tests and calibration tools.
  // The beam's effective distance (see the model); kNoHit when no ray hit.
  double effective_distance(std::span<const double> hit_distances_m) const;
  // Noise-free analogue voltage at a target distance (kNoHit: no target).
  double voltage_at(double distance_m) const;
  // The inverse fit: metres from volts (voltage floored at one ADC count).
  double fitted_distance(double voltage_v) const;
  // The ADC: counts for an analogue voltage, clamped to the range.
  uint16_t adc_code(double voltage_v) const;
  double adc_step_v() const;  // one count, V

 private:
  double table_voltage(double d) const;  // the interpolated curve without fold-back

  IrSharpParams params_;
  std::vector<IrRay> rays_;
  std::vector<double> slopes_;  // V/m at each table point (monotone Hermite)
  double far_decay_m_ = 0.0;    // decay length beyond the table
  double peak_voltage_v_ = 0.0;
};

}  // namespace gaitbench::sim
