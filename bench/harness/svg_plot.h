#pragma once
// A small SVG plotting module for the report (bench/harness/report.h): line plots with axes, ticks,
// grid and legend; histograms; box plots. Each render() returns one self-contained <svg> element
// (presentation attributes inline, no script, no external reference), so it shows the same pasted
// into any HTML page or saved as a .svg file. All text is XML-escaped. Output is a pure function of
// the input: numbers are printed with fixed decimals through the C locale, so the same plot gives
// the same bytes on every run.
//
// Non-finite values (NaN, inf) are data that is not there: a line breaks at them, histograms and
// box plots leave them out.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gaitbench::bench::svg {

// Escapes & < > " ' for XML text and attribute values; drops the control characters XML 1.0
// forbids (everything below 0x20 except tab, newline and carriage return).
std::string escape_xml(std::string_view text);

// `value` with `decimals` digits after the point ("%.*f" in the C locale); never "-0".
std::string format_number(double value, int decimals);

// Axis ticks: "nice" steps of 1, 2 or 5 times a power of ten, about `target` of them covering
// [lo, hi]. `lo`/`hi` are the axis limits widened to whole steps; `decimals` is what the tick
// labels need for the step.
struct Ticks {
  std::vector<double> values;
  double step = 1.0;
  double lo = 0.0;
  double hi = 1.0;
  int decimals = 0;
};
// A degenerate range (lo == hi, or not finite) is widened around its value first.
Ticks nice_ticks(double lo, double hi, int target = 5);

// Okabe-Ito, safe for the common colour blindnesses; index wraps.
const char* palette(int index);
inline constexpr const char* kTruthColour = "#222222";

// What every plot has: a title, axis labels, size and optional fixed limits.
struct PlotFrame {
  std::string title;
  std::string x_label;
  std::string y_label;
  int width_px = 460;
  int height_px = 240;
  std::optional<double> x_min, x_max, y_min, y_max;  // unset: from the data, widened to ticks
};

// A straight line across the plot at x = value (vertical) or y = value, labelled at its end
// ("budget 11.1 ms").
struct ReferenceLine {
  bool vertical = true;
  double value = 0.0;
  std::string label;
  std::string colour = "#c0392b";
  bool dashed = true;
};

struct LineSeries {
  std::string name;          // legend text; empty: not in the legend
  std::vector<double> x, y;  // same length; a non-finite y breaks the line
  std::string colour = "#0072B2";
  double width_px = 1.5;
  bool dashed = false;
};

struct LinePlot {
  PlotFrame frame;
  std::vector<LineSeries> series;
  std::vector<ReferenceLine> lines;
};

struct HistogramSeries {
  std::string name;
  std::vector<double> values;
  std::string colour = "#0072B2";
};

// Counts in equal bins shared by every series (drawn as translucent overlaid bars).
struct Histogram {
  PlotFrame frame;
  std::vector<HistogramSeries> series;
  int bins = 30;                     // over the data range (and the reference lines)
  std::vector<ReferenceLine> lines;  // vertical only
};

struct BoxGroup {
  std::string label;  // under the box
  std::vector<double> values;
  std::string colour = "#0072B2";
};

// Tukey's box: quartiles (linear interpolation between order statistics), whiskers at the most
// extreme data within 1.5 IQR of the box, the rest outliers.
struct BoxStats {
  int n = 0;
  double q1 = 0.0, median = 0.0, q3 = 0.0;
  double whisker_lo = 0.0, whisker_hi = 0.0;
  std::vector<double> outliers;  // ascending
};
BoxStats box_stats(std::vector<double> values);

struct BoxPlot {
  PlotFrame frame;  // x_label under the group labels; y limits as in the other plots
  std::vector<BoxGroup> groups;
  std::vector<ReferenceLine> lines;  // horizontal only
  int max_outliers = 40;             // drawn per group (the most extreme); the rest are counted
};

std::string render(const LinePlot& plot);
std::string render(const Histogram& plot);
std::string render(const BoxPlot& plot);

}  // namespace gaitbench::bench::svg
