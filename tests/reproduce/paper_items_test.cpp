// scenarios/reproduce/paper_items.h: the paper file's loader (every problem with file:line:column and the key path)
// and the comparison rules, on small files written here and on the shipped data/papers/paper_26-0163.yaml.
#include "scenarios/reproduce/paper_items.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "engine/core/error.h"
#include "tests/test_tmpdir.h"

namespace {

using namespace ped::reproduce;
using ::testing::HasSubstr;
using nlohmann::json;

std::string write(const ped::test::TempDir& tmp, const std::string& stem, const std::string& text) {
  const std::string path = tmp / (stem + ".yaml");
  std::ofstream(path) << text;
  return path;
}

constexpr const char* kHeader = R"(name: p
title: "A paper"
sections:
  - {id: s, title: "S", text: "t"}
items:
)";

std::string load_error(const std::string& path) {
  try {
    load_paper(path);
  } catch (const ped::InputError& e) {
    return e.what();
  }
  return "";
}

Paper paper_with(const ped::test::TempDir& tmp, const std::string& items) {
  return load_paper(write(tmp, "p", std::string(kHeader) + items));
}

TEST(PaperItems, TheShippedPaperLoadsAndEveryItemNamesAMeasuredKeyOfTheKnownStages) {
  const Paper p = load_paper("paper_26-0163");
  EXPECT_EQ(p.name, "paper_26-0163");
  EXPECT_GE(p.items.size(), 40u);
  std::set<std::string> sections;
  for (const auto& s : p.sections) sections.insert(s.id);
  for (const auto& it : p.items) {
    SCOPED_TRACE(it.id);
    EXPECT_TRUE(sections.count(it.section));
    EXPECT_FALSE(it.why.empty());
    EXPECT_FALSE(it.source.empty());
  }
  for (const auto& k : measured_keys(p)) {
    SCOPED_TRACE(k);
    const bool known = k.rfind("rig.stress_strain.", 0) == 0 || k.rfind("rig.force_length.", 0) == 0 ||
                       k.rfind("swing.", 0) == 0 || k.rfind("impact.", 0) == 0;
    EXPECT_TRUE(known);
  }
  // the paper's HIC15 values as its text gives them (Kinematic response: Hybrid 120.7, EHTM 216.8, Passive 160.7)
  for (const auto& [id, v] : {std::pair<const char*, double>{"figure13.hic15.passive", 160.7},
                              {"figure13.hic15.1d", 216.8}, {"figure13.hic15.hybrid", 120.7}}) {
    bool found = false;
    for (const auto& it : p.items)
      if (it.id == id) {
        found = true;
        ASSERT_TRUE(std::holds_alternative<double>(it.paper));
        EXPECT_DOUBLE_EQ(std::get<double>(it.paper), v);
      }
    EXPECT_TRUE(found) << id;
  }
}

TEST(PaperItems, EveryRuleDecidesAsItSays) {
  const ped::test::TempDir tmp;
  const Paper p = paper_with(tmp, R"(  - {id: a, section: s, quantity: q, unit: ms, paper: 100, source: x, ours: k.a, agree: {ratio_within: 2}, why: w}
  - {id: b, section: s, quantity: q, unit: "%", paper: "< 1.5", source: x, ours: k.b, agree: {below: 1.5}, why: w}
  - {id: c, section: s, quantity: q, unit: "-", paper: "> 0.1", source: x, ours: k.c, agree: {above: 0.1}, why: w}
  - {id: d, section: s, quantity: q, unit: N, paper: "lower", source: x, ours: k.d, agree: {less_than: k.e}, why: w}
  - {id: e, section: s, quantity: q, unit: N, paper: "higher", source: x, ours: k.d, agree: {greater_than: k.e}, why: w}
  - {id: f, section: s, quantity: q, paper: bonnet, source: x, ours: k.f, agree: {equals: bonnet}, why: w, check: true}
  - {id: g, section: s, quantity: q, unit: ms, paper: 150, source: x, ours: k.missing, agree: {ratio_within: 2}, why: w}
)");
  ASSERT_EQ(p.items.size(), 7u);
  const json m = {{"k.a", 201.0}, {"k.b", 1.49}, {"k.c", 0.1}, {"k.d", 10.0}, {"k.e", 12.0}, {"k.f", "windscreen"},
                  {"k.missing", nullptr}};
  const auto o = evaluate(p, m);
  ASSERT_EQ(o.size(), 7u);
  EXPECT_EQ(o[0].agrees, false);  // 201 > 2 x 100
  EXPECT_DOUBLE_EQ(*o[0].difference, 101.0);
  EXPECT_DOUBLE_EQ(*o[0].relative, 1.01);
  EXPECT_EQ(o[1].agrees, true);
  EXPECT_EQ(o[2].agrees, false);  // not strictly above
  EXPECT_EQ(o[3].agrees, true);
  EXPECT_EQ(o[3].other, 12.0);
  EXPECT_EQ(o[4].agrees, false);
  EXPECT_EQ(o[5].agrees, false);
  EXPECT_FALSE(o[6].agrees.has_value()) << "a value not measured is neither agreement nor disagreement";
  EXPECT_FALSE(o[1].difference.has_value()) << "the paper's value is a statement";

  const json j = outcome_json(o[0]);
  EXPECT_EQ(j["agree"], "no");
  EXPECT_EQ(j["why"], "w");
  EXPECT_EQ(j["rule"], "within a factor 2 of the paper");
  EXPECT_EQ(outcome_json(o[1])["agree"], "yes");
  EXPECT_FALSE(outcome_json(o[1]).contains("why"));
  EXPECT_EQ(outcome_json(o[6])["agree"], "not measured");
  EXPECT_EQ(outcome_json(o[5])["check"], true);
  EXPECT_EQ(rule_text(p.items[1]), "< 1.5 %");
  EXPECT_EQ(rule_text(p.items[3]), "< k.e");
  // an order must pass the margin
  const ped::test::TempDir tmp2;
  const Paper pm = paper_with(tmp2, R"(  - {id: d, section: s, quantity: q, unit: N, paper: "lower", source: x, ours: k.d, agree: {less_than: k.e}, margin: 0.05, why: w}
  - {id: e, section: s, quantity: q, unit: N, paper: "higher", source: x, ours: k.e, agree: {greater_than: k.d}, margin: 0.05, why: w}
)");
  EXPECT_EQ(evaluate(pm, {{"k.d", 11.5}, {"k.e", 12.0}})[0].agrees, false) << "4 % lower is within the margin";
  EXPECT_EQ(evaluate(pm, {{"k.d", 11.3}, {"k.e", 12.0}})[0].agrees, true);
  EXPECT_EQ(evaluate(pm, {{"k.d", 11.5}, {"k.e", 12.0}})[1].agrees, false);
  EXPECT_EQ(evaluate(pm, {{"k.d", 11.4}, {"k.e", 12.0}})[1].agrees, true);
  EXPECT_EQ(rule_text(pm.items[0]), "< k.e by more than 5 %");
  // within the factor, both ways
  EXPECT_EQ(evaluate(p, {{"k.a", 50.0}})[0].agrees, true);
  EXPECT_EQ(evaluate(p, {{"k.a", 49.9}})[0].agrees, false);
}

TEST(PaperItems, TheLoaderReportsEveryProblemWithItsPlace) {
  const ped::test::TempDir tmp;
  const std::string path = write(tmp, "p", std::string(kHeader) + R"(  - {id: a, section: s, quantity: q, paper: 1, source: x, ours: k, agree: {ratio_within: 0.5}, why: w}
  - {id: a, section: nowhere, quantity: q, paper: 1, source: x, ours: k, agree: {about: 3}, why: w}
  - {id: c, section: s, quantity: q, paper: 1, source: x, ours: k, agree: {below: 1, above: 0}, why: w, colour: red}
  - {id: d, section: s, quantity: q, paper: 1, source: x, ours: k, agree: {below: 1}, margin: 0.1, why: w}
)");
  const std::string e = load_error(path);
  EXPECT_THAT(e, HasSubstr(path + ":6:90: items[0].agree.ratio_within: expected a number in [1, 1e+06], found 0.5"));
  EXPECT_THAT(e, HasSubstr("items[1].section: unknown section 'nowhere' (not in `sections`)"));
  EXPECT_THAT(e, HasSubstr("items[1].agree.about: unknown rule (expected ratio_within, below, above, less_than, "
                           "greater_than or equals)"));
  EXPECT_THAT(e, HasSubstr("items[1].id: duplicate item id 'a'"));
  EXPECT_THAT(e, HasSubstr("items[2].agree: expected exactly one rule"));
  EXPECT_THAT(e, HasSubstr("items[2].colour: unknown key"));
  EXPECT_THAT(e, HasSubstr("items[3].margin: only with less_than or greater_than"));
  EXPECT_THAT(e, HasSubstr("7 problems in " + path));
}

TEST(PaperItems, TheNameMustBeTheFileStemAndAMissingPaperSaysWhere) {
  const ped::test::TempDir tmp;
  EXPECT_THAT(load_error(write(tmp, "other", std::string(kHeader) +
                                                 "  - {id: a, section: s, quantity: q, paper: 1, source: x, ours: k, agree: {below: 1}, why: w}\n")),
              HasSubstr("name: must equal the file stem 'other'"));
  EXPECT_THAT(load_error("no_such_paper"), HasSubstr("paper 'no_such_paper': no file "));
}

}  // namespace
