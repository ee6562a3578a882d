#include "bench/harness/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace gaitbench::bench::svg {
namespace {

// Plot area margins, px: room for the title above, tick labels and axis label left and below.
constexpr double kLeft = 60.0;
constexpr double kRight = 14.0;
constexpr double kTop = 30.0;
constexpr double kBottom = 44.0;
constexpr double kFontPx = 11.0;
constexpr double kCharPx = 6.4;  // mean advance of an 11 px sans-serif glyph, for legend boxes
constexpr const char* kFont = "font-family=\"DejaVu Sans,Helvetica,Arial,sans-serif\"";

bool finite(double v) { return std::isfinite(v); }

std::string num(double v) { return format_number(v, 1); }

// Linear map from data to pixels.
struct Scale {
  double d0, d1, p0, p1;
  double operator()(double v) const { return p0 + (v - d0) / (d1 - d0) * (p1 - p0); }
};

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!finite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

// An axis: its limits (fixed or from the ticks) and the tick values inside them.
struct Axis {
  double lo = 0.0, hi = 1.0;
  std::vector<double> ticks;
  int decimals = 0;
};

Axis make_axis(Range data, std::optional<double> fixed_lo, std::optional<double> fixed_hi,
               int target) {
  if (fixed_lo) data.add(*fixed_lo);
  if (fixed_hi) data.add(*fixed_hi);
  if (data.empty()) data = Range{0.0, 1.0};
  double lo = fixed_lo.value_or(data.lo);
  double hi = fixed_hi.value_or(data.hi);
  const Ticks t = nice_ticks(lo, hi, target);
  Axis axis;
  axis.lo = fixed_lo.value_or(t.lo);
  axis.hi = fixed_hi.value_or(t.hi);
  if (!(axis.hi > axis.lo)) {
    axis.lo = t.lo;
    axis.hi = t.hi;
  }
  axis.decimals = t.decimals;
  const double eps = 1e-9 * (axis.hi - axis.lo);
  for (double v : t.values) {
    if (v >= axis.lo - eps && v <= axis.hi + eps) axis.ticks.push_back(v);
  }
  return axis;
}

// Builds one <svg> document fragment.
class Canvas {
 public:
  Canvas(const PlotFrame& frame, const char* kind) : frame_(frame) {
    out_ += "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" data-kind=\"";
    out_ += kind;
    out_ += "\" width=\"" + std::to_string(frame.width_px) + "\" height=\"" +
            std::to_string(frame.height_px) + "\" viewBox=\"0 0 " + std::to_string(frame.width_px) +
            " " + std::to_string(frame.height_px) + "\" role=\"img\" aria-label=\"" +
            escape_xml(frame.title) + "\">";
    out_ += "<title>" + escape_xml(frame.title) + "</title>";
    out_ += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>";
    text(frame.width_px / 2.0, 18.0, frame.title, "middle", 12.5, "font-weight=\"bold\"");
  }

  double left() const { return kLeft; }
  double right() const { return frame_.width_px - kRight; }
  double top() const { return kTop; }
  double bottom() const { return frame_.height_px - kBottom; }

  void raw(const std::string& s) { out_ += s; }

  void line(double x1, double y1, double x2, double y2, const std::string& stroke, double width,
            bool dashed = false) {
    out_ += "<line x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" +
            num(y2) + "\" stroke=\"" + escape_xml(stroke) + "\" stroke-width=\"" +
            format_number(width, 2) + "\"" + (dashed ? " stroke-dasharray=\"5,3\"" : "") + "/>";
  }

  void rect(double x, double y, double w, double h, const std::string& fill,
            const std::string& extra = "") {
    out_ += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(std::max(w, 0.0)) +
            "\" height=\"" + num(std::max(h, 0.0)) + "\" fill=\"" + escape_xml(fill) + "\"" +
            (extra.empty() ? "" : " " + extra) + "/>";
  }

  void text(double x, double y, std::string_view s, const char* anchor, double size = kFontPx,
            const std::string& extra = "") {
    out_ += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"" + anchor +
            "\" font-size=\"" + format_number(size, 1) + "\" " + kFont + " fill=\"#222222\"" +
            (extra.empty() ? "" : " " + extra) + ">" + escape_xml(s) + "</text>";
  }

  // Grid, ticks, tick labels, axis labels and the frame round the plot area. `x_ticks` false: the
  // caller labels the x axis itself (box plots).
  void axes(const Axis& x, const Axis& y, bool x_ticks = true) {
    const Scale sx{x.lo, x.hi, left(), right()};
    const Scale sy{y.lo, y.hi, bottom(), top()};
    for (double v : y.ticks) {
      const double py = sy(v);
      line(left(), py, right(), py, "#e3e3e3", 1.0);
      line(left() - 4, py, left(), py, "#444444", 1.0);
      text(left() - 7, py + 3.5, format_number(v, y.decimals), "end");
    }
    if (x_ticks) {
      for (double v : x.ticks) {
        const double px = sx(v);
        line(px, top(), px, bottom(), "#efefef", 1.0);
        line(px, bottom(), px, bottom() + 4, "#444444", 1.0);
        text(px, bottom() + 16, format_number(v, x.decimals), "middle");
      }
    }
    rect(left(), top(), right() - left(), bottom() - top(), "none",
         "stroke=\"#444444\" stroke-width=\"1\"");
    if (!frame_.x_label.empty()) {
      text((left() + right()) / 2.0, frame_.height_px - 8.0, frame_.x_label, "middle");
    }
    if (!frame_.y_label.empty()) {
      const double cy = (top() + bottom()) / 2.0;
      text(14.0, cy, frame_.y_label, "middle", kFontPx,
           "transform=\"rotate(-90 14 " + num(cy) + ")\"");
    }
  }

  // Opens a viewport over the plot area that clips what is drawn inside (nested <svg> clips by
  // default, and needs no id that could clash with another plot on the page).
  void begin_clip() {
    out_ += "<svg x=\"" + num(left()) + "\" y=\"" + num(top()) + "\" width=\"" +
            num(right() - left()) + "\" height=\"" + num(bottom() - top()) + "\" viewBox=\"" +
            num(left()) + " " + num(top()) + " " + num(right() - left()) + " " +
            num(bottom() - top()) + "\" overflow=\"hidden\">";
  }
  void end_clip() { out_ += "</svg>"; }

  void reference_lines(const std::vector<ReferenceLine>& lines, const Scale& sx, const Scale& sy) {
    for (const ReferenceLine& r : lines) {
      if (!finite(r.value)) continue;
      if (r.vertical) {
        const double px = sx(r.value);
        if (px < left() - 0.5 || px > right() + 0.5) continue;
        line(px, top(), px, bottom(), r.colour, 1.5, r.dashed);
        text(px - 3, top() + 11, r.label, "end", 10.0, "fill-opacity=\"0.9\"");
      } else {
        const double py = sy(r.value);
        if (py < top() - 0.5 || py > bottom() + 0.5) continue;
        line(left(), py, right(), py, r.colour, 1.5, r.dashed);
        text(right() - 3, py - 3, r.label, "end", 10.0);
      }
    }
  }

  struct LegendItem {
    std::string text;
    std::string colour;
    bool dashed = false;
    bool box = false;  // a filled square (histograms) rather than a line
  };
  void legend(const std::vector<LegendItem>& items) {
    if (items.empty()) return;
    size_t longest = 0;
    for (const LegendItem& i : items) longest = std::max(longest, i.text.size());
    const double w = 30.0 + kCharPx * static_cast<double>(longest);
    const double h = 6.0 + 14.0 * static_cast<double>(items.size());
    const double x0 = right() - w - 6.0;
    const double y0 = top() + 6.0;
    rect(x0, y0, w, h, "#ffffff", "fill-opacity=\"0.85\" stroke=\"#bbbbbb\" stroke-width=\"0.8\"");
    for (size_t k = 0; k < items.size(); ++k) {
      const double yk = y0 + 13.0 + 14.0 * static_cast<double>(k);
      if (items[k].box) {
        rect(x0 + 6, yk - 8, 14, 9, items[k].colour,
             "fill-opacity=\"0.5\" stroke=\"" + escape_xml(items[k].colour) + "\"");
      } else {
        line(x0 + 5, yk - 4, x0 + 21, yk - 4, items[k].colour, 2.0, items[k].dashed);
      }
      text(x0 + 25, yk, items[k].text, "start", 10.5);
    }
  }

  void note(const std::string& s) {
    text((left() + right()) / 2.0, (top() + bottom()) / 2.0, s, "middle", 12.0,
         "fill-opacity=\"0.6\"");
  }

  std::string finish() {
    out_ += "</svg>";
    return std::move(out_);
  }

 private:
  const PlotFrame& frame_;
  std::string out_;
};

// About one tick per 80 px across and per 40 px up: labels never crowd, grids stay readable.
int x_tick_target(double pixels) { return std::clamp(static_cast<int>(pixels / 80.0), 3, 10); }
int y_tick_target(double pixels) { return std::clamp(static_cast<int>(pixels / 40.0), 3, 8); }

}  // namespace

std::string escape_xml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') break;
        out += c;
    }
  }
  return out;
}

std::string format_number(double value, int decimals) {
  if (!finite(value)) return std::isnan(value) ? "NaN" : (value > 0 ? "inf" : "-inf");
  decimals = std::clamp(decimals, 0, 12);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s(buf);
  // "-0.0" -> "0.0": a rounded negative zero is no sign.
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

Ticks nice_ticks(double lo, double hi, int target) {
  if (!finite(lo) || !finite(hi)) lo = 0.0, hi = 1.0;
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double pad = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
  target = std::max(target, 2);
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double mantissa = 10.0;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * mag >= raw * (1.0 - 1e-9)) {
      mantissa = m;
      break;
    }
  }
  Ticks t;
  t.step = mantissa * mag;
  const double first = std::floor(lo / t.step + 1e-9);
  const double last = std::ceil(hi / t.step - 1e-9);
  t.lo = first * t.step;
  t.hi = last * t.step;
  for (double k = first; k <= last + 0.5; k += 1.0) {
    const double v = k * t.step;
    t.values.push_back(std::abs(v) < t.step * 1e-9 ? 0.0 : v);
  }
  t.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(t.step) + 1e-9)));
  return t;
}

const char* palette(int index) {
  static const char* const kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                         "#E69F00", "#56B4E9", "#8C6D1F", "#F0E442"};
  constexpr int n = static_cast<int>(sizeof kColours / sizeof kColours[0]);
  return kColours[((index % n) + n) % n];
}

BoxStats box_stats(std::vector<double> values) {
  std::erase_if(values, [](double v) { return !finite(v); });
  BoxStats s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.q1 = s.median = s.q3 = s.whisker_lo = s.whisker_hi = nan;
    return s;
  }
  std::sort(values.begin(), values.end());
  const auto quantile = [&](double q) {
    const double pos = q * static_cast<double>(values.size() - 1);
    const size_t i = static_cast<size_t>(std::floor(pos));
    const size_t j = std::min(i + 1, values.size() - 1);
    return values[i] + (pos - static_cast<double>(i)) * (values[j] - values[i]);
  };
  s.q1 = quantile(0.25);
  s.median = quantile(0.5);
  s.q3 = quantile(0.75);
  const double iqr = s.q3 - s.q1;
  const double fence_lo = s.q1 - 1.5 * iqr;
  const double fence_hi = s.q3 + 1.5 * iqr;
  s.whisker_lo = s.q1;
  s.whisker_hi = s.q3;
  for (double v : values) {
    if (v < fence_lo || v > fence_hi) {
      s.outliers.push_back(v);
    } else {
      s.whisker_lo = std::min(s.whisker_lo, v);
      s.whisker_hi = std::max(s.whisker_hi, v);
    }
  }
  return s;
}

std::string render(const LinePlot& plot) {
  Canvas c(plot.frame, "line");
  Range xr, yr;
  size_t points = 0;
  for (const LineSeries& s : plot.series) {
    for (size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!finite(s.x[i]) || !finite(s.y[i])) continue;
      xr.add(s.x[i]);
      yr.add(s.y[i]);
      ++points;
    }
  }
  for (const ReferenceLine& r : plot.lines) (r.vertical ? xr : yr).add(r.value);
  const Axis x = make_axis(xr, plot.frame.x_min, plot.frame.x_max,
                           x_tick_target(plot.frame.width_px - kLeft - kRight));
  const Axis y = make_axis(yr, plot.frame.y_min, plot.frame.y_max,
                           y_tick_target(plot.frame.height_px - kTop - kBottom));
  c.axes(x, y);
  const Scale sx{x.lo, x.hi, c.left(), c.right()};
  const Scale sy{y.lo, y.hi, c.bottom(), c.top()};
  c.begin_clip();
  std::vector<Canvas::LegendItem> legend;
  for (const LineSeries& s : plot.series) {
    std::string d;
    bool pen_down = false;
    for (size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!finite(s.x[i]) || !finite(s.y[i])) {
        pen_down = false;
        continue;
      }
      d += pen_down ? " L" : (d.empty() ? "M" : " M");
      d += num(sx(s.x[i])) + "," + num(sy(s.y[i]));
      pen_down = true;
    }
    if (!d.empty()) {
      c.raw("<path d=\"" + d + "\" fill=\"none\" stroke=\"" + escape_xml(s.colour) +
            "\" stroke-width=\"" + format_number(s.width_px, 2) +
            "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"" +
            (s.dashed ? " stroke-dasharray=\"5,3\"" : "") + "/>");
    }
    if (!s.name.empty()) legend.push_back({s.name, s.colour, s.dashed, false});
  }
  c.end_clip();
  c.reference_lines(plot.lines, sx, sy);
  if (points == 0) c.note("no data");
  c.legend(legend);
  return c.finish();
}

std::string render(const Histogram& plot) {
  Canvas c(plot.frame, "histogram");
  Range data;
  size_t total = 0;
  for (const HistogramSeries& s : plot.series) {
    for (double v : s.values) {
      if (!finite(v)) continue;
      data.add(v);
      ++total;
    }
  }
  Range xr = data;
  for (const ReferenceLine& r : plot.lines) xr.add(r.value);
  const int bins = std::max(plot.bins, 1);
  double lo = data.empty() ? 0.0 : data.lo;
  double hi = data.empty() ? 1.0 : data.hi;
  if (!(hi > lo)) {
    const double pad = lo == 0.0 ? 0.5 : std::abs(lo) * 0.05;
    lo -= pad;
    hi += pad;
  }
  const double w = (hi - lo) / bins;
  std::vector<std::vector<int>> counts(plot.series.size(), std::vector<int>(bins, 0));
  int max_count = 0;
  for (size_t k = 0; k < plot.series.size(); ++k) {
    for (double v : plot.series[k].values) {
      if (!finite(v)) continue;
      const int b = std::clamp(static_cast<int>(std::floor((v - lo) / w)), 0, bins - 1);
      max_count = std::max(max_count, ++counts[k][static_cast<size_t>(b)]);
    }
  }
  xr.add(lo);
  xr.add(hi);
  const Axis x = make_axis(xr, plot.frame.x_min, plot.frame.x_max,
                           x_tick_target(plot.frame.width_px - kLeft - kRight));
  Range yr;
  yr.add(0.0);
  yr.add(std::max(max_count, 1));
  Axis y =
      make_axis(yr, 0.0, plot.frame.y_max, y_tick_target(plot.frame.height_px - kTop - kBottom));
  // Counts are whole: no fractional tick labels.
  std::erase_if(y.ticks, [](double v) { return std::abs(v - std::round(v)) > 1e-9; });
  y.decimals = 0;
  c.axes(x, y);
  const Scale sx{x.lo, x.hi, c.left(), c.right()};
  const Scale sy{y.lo, y.hi, c.bottom(), c.top()};
  c.begin_clip();
  std::vector<Canvas::LegendItem> legend;
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const HistogramSeries& s = plot.series[k];
    const std::string colour = escape_xml(s.colour);
    for (int b = 0; b < bins; ++b) {
      const int n = counts[k][static_cast<size_t>(b)];
      if (n == 0) continue;
      const double x0 = sx(lo + b * w);
      const double x1 = sx(lo + (b + 1) * w);
      const double y1 = sy(n);
      c.rect(x0, y1, x1 - x0, c.bottom() - y1, s.colour,
             "fill-opacity=\"0.45\" stroke=\"" + colour + "\" stroke-width=\"0.8\"");
    }
    if (!s.name.empty()) {
      int n = 0;
      for (double v : s.values) n += finite(v) ? 1 : 0;
      legend.push_back({s.name + " (n=" + std::to_string(n) + ")", s.colour, false, true});
    }
  }
  c.end_clip();
  c.reference_lines(plot.lines, sx, sy);
  if (total == 0) c.note("no data");
  c.legend(legend);
  return c.finish();
}

std::string render(const BoxPlot& plot) {
  Canvas c(plot.frame, "box");
  std::vector<BoxStats> stats;
  Range yr;
  for (const BoxGroup& g : plot.groups) {
    stats.push_back(box_stats(g.values));
    const BoxStats& s = stats.back();
    if (s.n == 0) continue;
    yr.add(s.whisker_lo);
    yr.add(s.whisker_hi);
    for (double v : s.outliers) yr.add(v);
  }
  for (const ReferenceLine& r : plot.lines) {
    if (!r.vertical) yr.add(r.value);
  }
  const Axis y = make_axis(yr, plot.frame.y_min, plot.frame.y_max,
                           y_tick_target(plot.frame.height_px - kTop - kBottom));
  Axis x;
  x.lo = 0.0;
  x.hi = std::max<double>(1.0, static_cast<double>(plot.groups.size()));
  c.axes(x, y, false);
  const Scale sx{x.lo, x.hi, c.left(), c.right()};
  const Scale sy{y.lo, y.hi, c.bottom(), c.top()};
  const double slot = (c.right() - c.left()) / x.hi;
  const double half = std::min(18.0, slot * 0.32);
  const bool slanted = slot < 44.0;
  c.begin_clip();
  for (size_t k = 0; k < plot.groups.size(); ++k) {
    const BoxStats& s = stats[k];
    if (s.n == 0) continue;
    const BoxGroup& g = plot.groups[k];
    const double cx = sx(static_cast<double>(k) + 0.5);
    c.raw("<g><title>" +
          escape_xml(g.label + ": n=" + std::to_string(s.n) + ", median " +
                     format_number(s.median, 1) + ", IQR " + format_number(s.q1, 1) + " to " +
                     format_number(s.q3, 1)) +
          "</title>");
    c.line(cx, sy(s.whisker_lo), cx, sy(s.q1), "#444444", 1.0);
    c.line(cx, sy(s.q3), cx, sy(s.whisker_hi), "#444444", 1.0);
    c.line(cx - half / 2, sy(s.whisker_lo), cx + half / 2, sy(s.whisker_lo), "#444444", 1.0);
    c.line(cx - half / 2, sy(s.whisker_hi), cx + half / 2, sy(s.whisker_hi), "#444444", 1.0);
    c.rect(cx - half, sy(s.q3), 2 * half, sy(s.q1) - sy(s.q3), g.colour,
           "fill-opacity=\"0.35\" stroke=\"" + escape_xml(g.colour) + "\" stroke-width=\"1.2\"");
    c.line(cx - half, sy(s.median), cx + half, sy(s.median), "#111111", 2.0);
    // The most extreme outliers, so the ones that matter are always drawn.
    std::vector<double> shown = s.outliers;
    std::stable_sort(shown.begin(), shown.end(), [&](double a, double b) {
      return std::abs(a - s.median) > std::abs(b - s.median);
    });
    if (static_cast<int>(shown.size()) > plot.max_outliers) {
      shown.resize(static_cast<size_t>(std::max(plot.max_outliers, 0)));
    }
    std::sort(shown.begin(), shown.end());
    for (double v : shown) {
      c.raw("<circle cx=\"" + num(cx) + "\" cy=\"" + num(sy(v)) +
            "\" r=\"2\" fill=\"none\" stroke=\"" + escape_xml(g.colour) + "\"/>");
    }
    c.raw("</g>");
  }
  c.end_clip();
  for (size_t k = 0; k < plot.groups.size(); ++k) {
    const double cx = sx(static_cast<double>(k) + 0.5);
    const std::string& label = plot.groups[k].label;
    if (slanted) {
      const double ty = c.bottom() + 12.0;
      c.text(cx + 3, ty, label, "end", 10.0,
             "transform=\"rotate(-35 " + num(cx + 3) + " " + num(ty) + ")\"");
    } else {
      c.text(cx, c.bottom() + 15.0, label, "middle", 10.5);
    }
  }
  c.reference_lines(plot.lines, sx, sy);
  if (yr.empty()) c.note("no data");
  return c.finish();
}

}  // namespace gaitbench::bench::svg
