#include "bench/harness/svg_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <regex>

namespace gaitbench::bench::svg {
namespace {

int count(const std::string& haystack, const std::string& needle) {
  int n = 0;
  for (size_t at = haystack.find(needle); at != std::string::npos;
       at = haystack.find(needle, at + needle.size())) {
    ++n;
  }
  return n;
}

TEST(SvgPlotTest, NiceTicksStepInOneTwoFive) {
  const Ticks t = nice_ticks(0.0, 10.0, 5);
  EXPECT_DOUBLE_EQ(t.step, 2.0);
  EXPECT_EQ(t.values, (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(t.decimals, 0);

  const Ticks small = nice_ticks(-0.013, 0.087, 5);
  EXPECT_DOUBLE_EQ(small.step, 0.02);
  EXPECT_NEAR(small.lo, -0.02, 1e-12);
  EXPECT_NEAR(small.hi, 0.1, 1e-12);
  EXPECT_EQ(small.decimals, 2);
  // Zero is exactly zero, not -1e-17, so its label is "0.00".
  EXPECT_NE(std::find(small.values.begin(), small.values.end(), 0.0), small.values.end());

  const Ticks big = nice_ticks(3.0, 47000.0, 4);
  EXPECT_DOUBLE_EQ(big.step, 20000.0);
  EXPECT_DOUBLE_EQ(big.lo, 0.0);
  EXPECT_DOUBLE_EQ(big.hi, 60000.0);
}

TEST(SvgPlotTest, NiceTicksWidenADegenerateRange) {
  const Ticks flat = nice_ticks(5.0, 5.0, 5);
  EXPECT_LT(flat.lo, 5.0);
  EXPECT_GT(flat.hi, 5.0);
  EXPECT_GE(flat.values.size(), 3u);
  const Ticks zero = nice_ticks(0.0, 0.0, 5);
  EXPECT_LT(zero.lo, 0.0);
  EXPECT_GT(zero.hi, 0.0);
  const Ticks nan = nice_ticks(std::nan(""), 1.0, 5);
  EXPECT_TRUE(std::isfinite(nan.lo) && std::isfinite(nan.hi));
}

TEST(SvgPlotTest, FormatNumberHasNoNegativeZero) {
  EXPECT_EQ(format_number(-0.04, 1), "0.0");
  EXPECT_EQ(format_number(-0.0, 0), "0");
  EXPECT_EQ(format_number(-0.06, 1), "-0.1");
  EXPECT_EQ(format_number(1234.5678, 2), "1234.57");
  EXPECT_EQ(format_number(std::nan(""), 2), "NaN");
}

TEST(SvgPlotTest, EscapesMarkupAndDropsControlCharacters) {
  EXPECT_EQ(escape_xml("a<b>&\"c\"'d'"), "a&lt;b&gt;&amp;&quot;c&quot;&#39;d&#39;");
  EXPECT_EQ(escape_xml(std::string("x\x01y\tz", 5)), "xy\tz");
  // Titles, labels and legends all go through it.
  LinePlot plot;
  plot.frame.title = "<script>alert(1)</script>";
  plot.frame.x_label = "t & s";
  plot.series.push_back({"a \"quoted\" <name>", {0, 1}, {0, 1}});
  const std::string svg = render(plot);
  EXPECT_EQ(svg.find("<script>"), std::string::npos);
  EXPECT_NE(svg.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(svg.find("t &amp; s"), std::string::npos);
  EXPECT_NE(svg.find("a &quot;quoted&quot; &lt;name&gt;"), std::string::npos);
}

TEST(SvgPlotTest, LinePlotHasAxesLegendAndBreaksAtMissingData) {
  LinePlot plot;
  plot.frame.title = "ankle_l z";
  plot.frame.x_label = "time, s";
  plot.frame.y_label = "z, m";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  plot.series.push_back({"truth", {0, 1, 2, 3, 4}, {0.0, 0.1, 0.2, 0.1, 0.0}, "#222222"});
  plot.series.push_back({"estimate", {0, 1, 2, 3, 4}, {0.0, nan, 0.2, 0.1, nan}, "#0072B2"});
  const std::string svg = render(plot);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(count(svg, "class=\"plot\""), 1);
  EXPECT_EQ(count(svg, "data-kind=\"line\""), 1);
  // Two series: the truth one stroke, the estimate broken in two at the NaN.
  std::smatch m;
  std::vector<std::string> paths;
  const std::regex path_re("<path d=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path_re);
       it != std::sregex_iterator(); ++it) {
    paths.push_back((*it)[1]);
  }
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(count(paths[0], "M"), 1);
  EXPECT_EQ(count(paths[0], "L"), 4);
  EXPECT_EQ(count(paths[1], "M"), 2);
  EXPECT_EQ(count(paths[1], "L"), 1);
  // Tick labels for 0..4 s and 0.00..0.20 m (step 0.05), legend entries and axis labels.
  for (const char* label : {">0<", ">1<", ">4<", ">0.00<", ">0.20<", ">truth<", ">estimate<",
                            ">time, s<", ">z, m<", ">ankle_l z<"}) {
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  }
}

TEST(SvgPlotTest, FixedLimitsClipAndNoDataIsSaid) {
  LinePlot plot;
  plot.frame.y_min = 0.0;
  plot.frame.y_max = 1.0;
  plot.series.push_back({"s", {0, 1}, {5, 5}});
  const std::string svg = render(plot);
  EXPECT_NE(svg.find("overflow=\"hidden\""), std::string::npos);
  EXPECT_NE(svg.find(">1.0<"), std::string::npos);
  EXPECT_EQ(svg.find(">5<"), std::string::npos);

  LinePlot empty;
  empty.series.push_back({"s", {}, {}});
  EXPECT_NE(render(empty).find(">no data<"), std::string::npos);
  Histogram h;
  EXPECT_NE(render(h).find(">no data<"), std::string::npos);
  BoxPlot b;
  EXPECT_NE(render(b).find(">no data<"), std::string::npos);
}

TEST(SvgPlotTest, HistogramCountsEveryValueOnce) {
  Histogram h;
  h.bins = 4;
  h.series.push_back({"latency", {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0}});
  h.lines.push_back({true, 3.5, "budget"});
  const std::string svg = render(h);
  EXPECT_NE(svg.find(">latency (n=8)<"), std::string::npos);
  EXPECT_NE(svg.find(">budget<"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  // Bins [0,1) [1,2) [2,3) [3,4]: 2, 2, 2, 2 -> four bars (the legend swatch is a fifth rect
  // with fill-opacity 0.5).
  EXPECT_EQ(count(svg, "fill-opacity=\"0.45\""), 4);
}

TEST(SvgPlotTest, BoxStatsAreTukeys) {
  const BoxStats s = box_stats({1, 2, 3, 4, 5, 6, 7, 8, 9, 100, std::nan("")});
  EXPECT_EQ(s.n, 10);
  EXPECT_DOUBLE_EQ(s.median, 5.5);
  EXPECT_DOUBLE_EQ(s.q1, 3.25);
  EXPECT_DOUBLE_EQ(s.q3, 7.75);
  EXPECT_DOUBLE_EQ(s.whisker_lo, 1.0);
  EXPECT_DOUBLE_EQ(s.whisker_hi, 9.0);
  EXPECT_EQ(s.outliers, std::vector<double>{100.0});
  EXPECT_EQ(box_stats({}).n, 0);
}

TEST(SvgPlotTest, BoxPlotDrawsOneBoxPerGroupAndCapsOutliers) {
  BoxPlot b;
  std::vector<double> many(200, 1.0);
  for (int k = 0; k < 60; ++k) many.push_back(50.0 + k);
  b.groups.push_back({"knee_l", {1, 2, 3, 4, 5}});
  b.groups.push_back({"ankle_l", many});
  b.groups.push_back({"toe_l", {}});
  b.max_outliers = 10;
  const std::string svg = render(b);
  EXPECT_EQ(count(svg, "fill-opacity=\"0.35\""), 2);
  EXPECT_EQ(count(svg, "<circle"), 10);
  for (const char* label : {">knee_l<", ">ankle_l<", ">toe_l<"}) {
    EXPECT_NE(svg.find(label), std::string::npos);
  }
}

TEST(SvgPlotTest, SameInputSameBytes) {
  LinePlot plot;
  plot.frame.title = "x";
  std::vector<double> x, y;
  for (int i = 0; i < 500; ++i) {
    x.push_back(i * 0.033);
    y.push_back(std::sin(i * 0.1) * 0.3);
  }
  plot.series.push_back({"s", x, y});
  EXPECT_EQ(render(plot), render(plot));
}

}  // namespace
}  // namespace gaitbench::bench::svg
