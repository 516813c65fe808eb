// report.html: the page is self-contained, and it renders in headless Chromium with no script error and data in
// every plot (Chromium is installed by apps/quickstart.sh).
#include "scenarios/report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "tests/scenarios/chromium.h"
#include "tests/test_tmpdir.h"

using ::testing::HasSubstr;
using namespace ped::scenarios;

namespace {

Report sample_report() {
  Report r;
  r.title = "FCR 40 km/h <passive>";
  r.subtitle = "test page";
  r.facts = {{"HIC15", "512.3"}, {"head impact time", "121.4 ms"}};
  ReportPlot acc{"Head acceleration", "t [ms]", "a [g]", {}, std::pair{80.0, 95.0}, "HIC15 window", false};
  ReportSeries s{"resultant", {}, {}, false, ""};
  for (int i = 0; i < 5000; ++i) {
    s.x.push_back(i * 0.04);
    s.y.push_back(100.0 * std::exp(-std::pow((i * 0.04 - 88.0) / 4.0, 2)));
  }
  acc.series.push_back(s);
  r.plots.push_back(acc);
  ReportPlot traj{"Trajectories", "x [m]", "z [m]", {}, std::nullopt, "", true};
  traj.series.push_back({"HC", {0.0, 0.2, 0.5}, {1.6, 1.5, 1.0}, false, ""});
  traj.series.push_back({"head contact", {0.5}, {1.0}, true, "#000"});
  r.plots.push_back(traj);
  ReportPlot snap{"t = 0 ms", "x [m]", "z [m]", {}, std::nullopt, "", true};
  snap.series.push_back({"body", {0.0, 0.0}, {0.0, 1.7}, false, ""});
  r.snapshots.push_back(snap);
  return r;
}

}  // namespace

TEST(Report, DecimateKeepsPeaksAndBoundsSize) {
  ReportSeries s{"x", {}, {}, false, ""};
  for (int i = 0; i < 100000; ++i) {
    s.x.push_back(i);
    s.y.push_back(i == 51234 ? 9.0 : 0.0);
  }
  const auto d = decimate(s, 1000);
  EXPECT_LE(d.x.size(), 1000u);
  EXPECT_DOUBLE_EQ(*std::max_element(d.y.begin(), d.y.end()), 9.0);
}

TEST(Report, PageIsSelfContainedAndEscapesText) {
  if (!ped::test::have_chartjs()) GTEST_SKIP() << ped::test::kNoChartJs;
  const ped::test::TempDir tmp;
  const std::string page = tmp / "report.html";
  write_report(sample_report(), page);
  std::ifstream in(page);
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(html, HasSubstr("FCR 40 km/h &lt;passive&gt;"));
  EXPECT_THAT(html, HasSubstr("Chart"));          // the library is inlined
  EXPECT_THAT(html, ::testing::Not(HasSubstr("src=\"http")));  // nothing loaded from the network
}

TEST(Report, MissingChartJsNamesThePackage) {
  const ped::test::TempDir tmp;
  try {
    write_report(sample_report(), tmp / "x.html", "/nonexistent/chart.min.js");
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("install the Debian package libjs-chart.js"));
  }
}

TEST(Report, RendersInHeadlessChromiumWithDataInEveryPlot) {
  if (!ped::test::have_chromium()) GTEST_SKIP() << ped::test::kNoChromium;
  if (!ped::test::have_chartjs()) GTEST_SKIP() << ped::test::kNoChartJs;
  const ped::test::TempDir tmp;
  const std::string page = tmp / "report.html";
  write_report(sample_report(), page);
  const auto r = ped::test::render_in_chromium(page, tmp / "profile");
  ASSERT_TRUE(r.error.empty()) << r.error;
  const auto& status = r.status;
  EXPECT_TRUE(status["errors"].empty()) << status.dump();
  ASSERT_EQ(status["charts"].size(), 3u) << status.dump();
  for (const auto& c : status["charts"]) EXPECT_GT(c["points"].get<int>(), 0) << c.dump();
}

// Sections (ReportSection): heading, paragraph, a table whose "agree" column carries the row's mark, and a plot
// container filled by the script; the page renders with the section's chart drawn.
TEST(Report, SectionsHaveTheirTableMarksAndPlots) {
  if (!ped::test::have_chartjs()) GTEST_SKIP() << ped::test::kNoChartJs;
  const ped::test::TempDir tmp;
  Report r = sample_report();
  ReportSection sec{"Figure 13 <HIC>", "Head acceleration.", {{"quantity", "agree"}, {"HIC15", "no"}, {"peak", "yes"}},
                    {"no", "yes"}, {}};
  ReportPlot p{"section plot", "t [ms]", "a [g]", {}, std::nullopt, "", false};
  p.series.push_back({"a", {0.0, 1.0, 2.0}, {0.0, 5.0, 1.0}, false, ""});
  sec.plots.push_back(p);
  r.sections.push_back(sec);
  const std::string page = tmp / "report.html";
  write_report(r, page);
  std::ifstream in(page);
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("<h2>Figure 13 &lt;HIC&gt;</h2>"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"no\"><td>HIC15</td><td class=\"mark\">no</td></tr>"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"yes\"><td>peak</td><td class=\"mark\">yes</td></tr>"), std::string::npos);
  EXPECT_NE(html.find("id=\"sec0\""), std::string::npos);
  if (!ped::test::have_chromium()) GTEST_SKIP() << ped::test::kNoChromium;
  const auto rr = ped::test::render_in_chromium(page, tmp / "profile");
  ASSERT_TRUE(rr.error.empty()) << rr.error;
  EXPECT_TRUE(rr.status["errors"].empty()) << rr.status.dump();
  ASSERT_EQ(rr.status["charts"].size(), 4u) << rr.status.dump();  // 2 plots, 1 snapshot, 1 in the section
  EXPECT_EQ(rr.status["charts"][3]["title"], "section plot");
}
