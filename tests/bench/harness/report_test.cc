#include "bench/harness/report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "../../datasets/test_dir.h"
#include "bench/harness/report_strip.h"
#include "bench/metrics/results_json.h"
#include "bench/metrics/score.h"
#include "report_fixture.h"
#include "sim/core/errors.h"

namespace gaitbench::bench {
namespace {

namespace fs = std::filesystem;
using gaitbench::testing::TestDir;

int count(const std::string& haystack, const std::string& needle) {
  int n = 0;
  for (size_t at = haystack.find(needle); at != std::string::npos;
       at = haystack.find(needle, at + needle.size())) {
    ++n;
  }
  return n;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The simulated run is costly (a real render per frame): made once for the whole suite.
const ReportEntry& walking_entry() {
  static const ReportEntry entry = simulated_entry();
  return entry;
}

// Per run: 12 trajectories (knee, ankle, toe of both sides, x and z), 8 angles, the joint error
// box plot and the latency histogram; and one comparison box plot per report.
constexpr int kPlotsPerFullRun = 12 + 8 + 1 + 1;

TEST(ReportTest, HasEverySectionOfAFullRun) {
  const ReportEntry& e = walking_entry();
  ASSERT_GE(e.run.truth.frames.size(), 80u);
  ASSERT_GE(e.run.strip.size(), 4u);
  const std::string html = render_report({e});
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(count(html, "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\""),
            1 + kPlotsPerFullRun);
  EXPECT_EQ(count(html, "<img class=\"depth\" src=\"data:image/png;base64,"),
            static_cast<int>(std::min<size_t>(e.run.strip.size(), 8)));
  EXPECT_EQ(count(html, "class=\"overlay\""), count(html, "<img class=\"depth\""));
  for (const char* heading : {">Comparison<", ">Trajectories<", ">Angles<", ">Joint errors<",
                              ">Angle errors and gait cycles<", ">Gait parameters and events<",
                              ">Latency<", ">Depth frames<"}) {
    EXPECT_NE(html.find(heading), std::string::npos) << heading;
  }
  // The reference tracker is labelled in the comparison, its section and the footer's legend.
  EXPECT_GE(count(html, "class=\"badge\""), 3);
  // The per-cycle table with a null figure as a dash, and the budget verdict.
  EXPECT_NE(html.find("MAX MAE"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\">–</td>"), std::string::npos);
  EXPECT_NE(html.find("budget "), std::string::npos);
  // Nothing that would reach the network.
  EXPECT_EQ(html.find("http://", html.find("<body")), html.find("http://www.w3.org/2000/svg"));
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<script src"), std::string::npos);
}

TEST(ReportTest, SameInputSameBytes) {
  const ReportEntry& e = walking_entry();
  ReportEntry other = e;
  other.run.tracker = other.results["tracker"] = "second";
  other.run.reference = false;
  other.results["reference"] = false;
  EXPECT_EQ(render_report({e, other}), render_report({e, other}));
}

TEST(ReportTest, EscapesNamesFromTheResults) {
  ReportEntry e = walking_entry();
  e.results["tracker"] = "<img src=x onerror=alert(1)>";
  e.results["scene"] = "a&b";
  e.results["message"] = "\"quoted\" <b>";
  const std::string html = render_report({e});
  EXPECT_EQ(html.find("<img src=x"), std::string::npos);
  EXPECT_NE(html.find("&lt;img src=x onerror=alert(1)&gt;"), std::string::npos);
  EXPECT_NE(html.find("a&amp;b"), std::string::npos);
  EXPECT_EQ(html.find("<b>"), std::string::npos);
}

// A tracker of ankles only, scored from a file: no angles, no latency, no depth frames. Each
// section says so instead of drawing empty plots.
TEST(ReportTest, SaysWhatATrackerDidNotGive) {
  ReportEntry e = walking_entry();
  for (EstimateRow& row : e.run.estimates.rows) {
    for (int j = 0; j < sim::kJointCount; ++j) {
      if (j != sim::index(sim::Joint::kAnkleL)) row.p_RJ[static_cast<size_t>(j)].reset();
    }
    for (auto& a : row.angles_deg) a.reset();
  }
  e.run.latency.clear();
  e.run.strip.clear();
  e.results.erase("angles");
  e.results.erase("latency_ms");
  const std::string html = render_report({e});
  // Comparison, ankle_l x and z, the error box plot.
  EXPECT_EQ(count(html, "class=\"plot\""), 4);
  EXPECT_NE(html.find("estimates none of knee flexion"), std::string::npos);
  EXPECT_NE(html.find("No angles were scored"), std::string::npos);
  EXPECT_NE(html.find("Not timed"), std::string::npos);
  EXPECT_NE(html.find("No depth frames"), std::string::npos);
  EXPECT_EQ(html.find("<img class=\"depth\""), std::string::npos);
}

TEST(ReportTest, WriteReportIsAtomicAndFailsPlainly) {
  TestDir dir;
  const ReportEntry& e = walking_entry();
  const fs::path html = dir / "sub/report.html";
  write_report(html, {e});
  EXPECT_EQ(slurp(html), render_report({e}));
  for (const auto& entry : fs::directory_iterator(html.parent_path())) {
    EXPECT_EQ(entry.path().filename(), "report.html") << "temporary left: " << entry.path();
  }
  EXPECT_THROW(write_report(dir / "x.html", {}), sim::InputError);
  // A parent that is a file: a run-time failure naming the file, not a crash.
  std::ofstream(dir / "file") << "x";
  try {
    write_report(dir / "file/report.html", {e});
    FAIL() << "no error";
  } catch (const sim::RuntimeFailure& error) {
    EXPECT_NE(std::string(error.what()).find("file"), std::string::npos) << error.what();
  }
}

TEST(ReportStripTest, Base64IsRfc4648) {
  const auto enc = [](std::string s) {
    return base64_encode({reinterpret_cast<const uint8_t*>(s.data()), s.size()});
  };
  EXPECT_EQ(enc(""), "");
  EXPECT_EQ(enc("f"), "Zg==");
  EXPECT_EQ(enc("fo"), "Zm8=");
  EXPECT_EQ(enc("foo"), "Zm9v");
  EXPECT_EQ(enc("foobar"), "Zm9vYmFy");
}

TEST(ReportStripTest, DepthColoursSpanTheRangeAndNoReadingIsBlack) {
  const DepthRange range{1000, 2000};
  EXPECT_EQ(depth_colour(0, range), (sim::Rgb8{0, 0, 0}));
  const sim::Rgb8 near = depth_colour(1000, range);
  const sim::Rgb8 far = depth_colour(2000, range);
  EXPECT_GT(near.r + near.g + near.b, 500);   // light
  EXPECT_LT(far.r + far.g + far.b, 200);      // dark
  EXPECT_EQ(depth_colour(500, range), near);  // clamped
  sim::DepthImageMm depth(4, 2, 0);
  depth.at(0, 0) = 1000;
  depth.at(1, 1) = 2000;
  sim::ColourImage out;
  colourize_depth(depth, range, 2, out);
  ASSERT_EQ(out.width(), 2);
  ASSERT_EQ(out.height(), 1);
  EXPECT_EQ(out.at(1, 0), (sim::Rgb8{0, 0, 0}));       // no reading in the block
  EXPECT_EQ(out.at(0, 0), depth_colour(1500, range));  // mean of the valid ones
}

// ---- headless Chromium
// ---------------------------------------------------------------------------

std::optional<fs::path> find_chromium() {
  for (const char* name : {"chromium", "chromium-browser"}) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path != nullptr ? path : "/usr/bin");
    for (std::string d; std::getline(dirs, d, ':');) {
      const fs::path p = fs::path(d) / name;
      if (::access(p.c_str(), X_OK) == 0) return p;
    }
  }
  return std::nullopt;
}

// Runs Chromium headless on `page` with `mode` (--dump-dom, or --screenshot=FILE) and returns
// what it printed on stdout. Flags as this machine's notes ask: no background networking (the
// network is closed), a fresh profile.
std::string run_chromium(const fs::path& chromium, const fs::path& page, const TestDir& dir,
                         const std::string& mode) {
  const fs::path out = dir / "chromium.out";
  const std::string command =
      "timeout 120 '" + chromium.string() +
      "' --headless --disable-gpu --no-sandbox --no-first-run --disable-background-networking "
      "--disable-component-update --disable-sync --disable-quic --disable-dev-shm-usage "
      "--user-data-dir='" +
      (dir / "profile").string() + "' --window-size=1280,2000 " + mode + " 'file://" +
      fs::absolute(page).string() + "' >'" + out.string() + "' 2>'" +
      (dir / "chromium.err").string() + "'";
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command << "\n" << slurp(dir / "chromium.err");
  return slurp(out);
}

TEST(ReportChromiumTest, PlotsAndDepthFramesRender) {
  const auto chromium = find_chromium();
  if (!chromium) GTEST_SKIP() << "chromium is not installed (Debian package chromium, ci/setup)";
  TestDir dir;
  ReportEntry second = walking_entry();
  second.run.tracker = "noisier";
  second.run.reference = false;
  for (EstimateRow& row : second.run.estimates.rows) {
    for (auto& p : row.p_RJ) {
      if (p) p->z() += 0.03;
    }
  }
  second.results = results_to_json(score(second.run));
  const fs::path html = dir / "report.html";
  write_report(html, {walking_entry(), second});
  const std::string page = slurp(html);
  const int plots = count(page, "class=\"plot\"");
  const int images = count(page, "<img class=\"depth\"");
  ASSERT_EQ(plots, 1 + 2 * kPlotsPerFullRun);
  ASSERT_GT(images, 0);

  const std::string dom = run_chromium(*chromium, html, dir, "--dump-dom");
  std::smatch m;
  const std::regex check(
      "id=\"render-check\">svgs=(\\d+) paths=(\\d+) images=(\\d+)/(\\d+) overlays=(\\d+) ([^<]*)<");
  ASSERT_TRUE(std::regex_search(dom, m, check)) << "no render check in the DOM:\n"
                                                << dom.substr(0, 2000);
  EXPECT_EQ(std::stoi(m[1]), plots);
  // Every line plot draws truth and estimate (and a grey stretch where the joint is hidden).
  EXPECT_GE(std::stoi(m[2]), 2 * (12 + 8) * 2);
  EXPECT_EQ(std::stoi(m[3]), images);
  EXPECT_EQ(std::stoi(m[4]), images);
  EXPECT_EQ(std::stoi(m[5]), images);
  EXPECT_EQ(m[6].str(), "ok");

  // A copy for a person to look at (the README's picture is made from it).
  if (const char* keep = std::getenv("GAITBENCH_REPORT_SAMPLE"))
    fs::copy_file(html, keep, fs::copy_options::overwrite_existing);
}

TEST(ReportChromiumTest, ScreenshotIsNotBlank) {
  const auto chromium = find_chromium();
  if (!chromium) GTEST_SKIP() << "chromium is not installed (Debian package chromium, ci/setup)";
  TestDir dir;
  const fs::path html = dir / "report.html";
  write_report(html, {walking_entry()});
  const fs::path png = dir / "shot.png";
  run_chromium(*chromium, html, dir, "--screenshot='" + png.string() + "'");
  ASSERT_TRUE(fs::exists(png)) << slurp(dir / "chromium.err");
  // A page of plots and depth images compresses far worse than a blank one (a few kB).
  EXPECT_GT(fs::file_size(png), 100'000u);
}

}  // namespace
}  // namespace gaitbench::bench
