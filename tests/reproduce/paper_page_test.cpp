// scenarios/reproduce/paper_page.h: paper.html's sections, tables and plots from a reproduction made by hand, and
// the page rendered in headless Chromium (every chart drawn with data, no script error).
#include "scenarios/reproduce/paper_page.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "engine/core/output.h"
#include "scenarios/reproduce/measure.h"
#include "tests/scenarios/chromium.h"
#include "tests/test_tmpdir.h"

namespace {

using namespace ped::reproduce;
using ::testing::HasSubstr;

constexpr const char* kPaper = R"(name: p
title: "A paper"
sections:
  - {id: figure10, title: "Figure 10: the swing", text: "The swing."}
  - {id: figure13, title: "Figure 13: HIC", text: "HIC."}
items:
  - {id: a, section: figure10, quantity: "peak time, hybrid", unit: ms, paper: 150, source: x, ours: swing.hybrid.peak_time_ms, agree: {ratio_within: 2}, why: "slower"}
  - {id: b, section: figure13, quantity: "HIC15, hybrid", unit: "-", paper: 120.7, source: x, ours: impact.hybrid.hic15, agree: {ratio_within: 2}, why: "the bonnet"}
  - {id: c, section: figure13, quantity: "HIC15, 1d", unit: "-", paper: 216.8, source: x, ours: impact.1d.hic15, agree: {ratio_within: 2}, why: "not <run>"}
)";

Reproduction sample(const ped::test::TempDir& tmp) {
  const std::string file = tmp / "p.yaml";
  std::ofstream(file) << kPaper;
  Reproduction r;
  r.paper = load_paper(file);
  ped::scenarios::RunResult swing;
  swing.status = ped::output::kNormal;
  swing.run.struck_side = "right";
  ped::scenarios::SwingFacts s;
  s.peak_time_s = 0.08;
  s.knee_at_peak_deg = 167.0;
  swing.swing = s;
  swing.traces.t_s = {0.0, 0.05, 0.1};
  swing.traces.series["swing_knee_included"] = {120.0, 160.0, 150.0};
  swing.traces.series["swing_hip_included"] = {160.0, 150.0, 155.0};
  r.runs.swings["hybrid"].result = swing;
  ped::scenarios::RunResult impact;
  impact.status = ped::output::kNormal;
  impact.run.struck_side = "right";
  ped::scenarios::HeadFacts h;
  h.t_s = {0.1, 0.2, 0.3};
  h.assessment.resultant_g = {1.0, 50.0, 2.0};
  h.assessment.hic15 = {150.0, 0.19, 0.205, 0, 1, true};
  r.runs.impacts["hybrid"].result = impact;
  r.runs.impacts["hybrid"].result->head = h;
  r.runs.impacts["hybrid"].result->traces.t_s = {0.1, 0.2, 0.3};
  r.runs.records.push_back({"swing-hybrid", "gait swing", "", ped::output::kNormal, "", 1.0});
  r.measured = measure(r.runs);
  r.outcomes = evaluate(r.paper, r.measured);
  return r;
}

TEST(PaperPage, OneSectionPerPaperSectionWithItsItemsAndMarks) {
  const ped::test::TempDir tmp;
  const Reproduction r = sample(tmp);
  const auto rep = paper_report(r);
  ASSERT_EQ(rep.sections.size(), 2u);
  EXPECT_EQ(rep.sections[0].title, "Figure 10: the swing");
  ASSERT_EQ(rep.sections[0].table.size(), 2u);  // header + item a
  EXPECT_EQ(rep.sections[0].table[1][0], "peak time, hybrid");
  EXPECT_EQ(rep.sections[0].table[1][3], "80");
  EXPECT_EQ(rep.sections[0].table[1][4], "-70 (-47 %)");
  EXPECT_EQ(rep.sections[0].row_class, std::vector<std::string>{"yes"});
  EXPECT_EQ(rep.sections[0].table[1].back(), "") << "no reason shown where they agree";
  ASSERT_EQ(rep.sections[1].table.size(), 3u);
  EXPECT_EQ(rep.sections[1].row_class, (std::vector<std::string>{"yes", "na"}));  // 150 within 2 x 120.7; 1d not run
  EXPECT_EQ(rep.sections[1].table[2][3], "n/a");
  EXPECT_EQ(rep.sections[1].table[2].back(), "not <run>");
  EXPECT_EQ(rep.sections[0].plots.size(), 2u);  // knee and hip
  EXPECT_EQ(rep.sections[1].plots.size(), 1u);  // head acceleration
}

TEST(PaperPage, RendersInHeadlessChromiumWithEveryChartDrawn) {
  if (!ped::test::have_chromium()) GTEST_SKIP() << ped::test::kNoChromium;
  if (!ped::test::have_chartjs()) GTEST_SKIP() << ped::test::kNoChartJs;
  const ped::test::TempDir tmp;
  const std::string page = tmp / "paper.html";
  write_paper_html(sample(tmp), page);
  std::ifstream in(page);
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("not &lt;run&gt;"), std::string::npos) << "the reason, escaped";
  const auto rr = ped::test::render_in_chromium(page, tmp / "profile");
  ASSERT_TRUE(rr.error.empty()) << rr.error;
  EXPECT_TRUE(rr.status["errors"].empty()) << rr.status.dump();
  ASSERT_EQ(rr.status["charts"].size(), 3u) << rr.status.dump();
  for (const auto& c : rr.status["charts"]) EXPECT_GT(c["points"].get<int>(), 0) << c.dump();
}

}  // namespace
