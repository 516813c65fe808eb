// `pedimpact reproduce paper --quick` end to end through the program (scenarios/reproduce/reproduce.h): every run in
// normal termination, issue 14's checks (gait swing hybrid and the three-model impact: normal termination, energy
// balance <= 5 %, J_min > 0.1; the hybrid volume at rest within 5 % of the EHTM alone), every item measured except
// the swing's time to 177 deg (the soft volumes stop the knee short of it, docs/reproduce.md), paper.json and
// paper.html written. About 2 minutes on 2 cores.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "tests/test_tmpdir.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(ReproducePaperQuick, EveryRunEndsNormallyAndTheChecksPass) {
  const ped::test::TempDir tmp;
  const std::string out = tmp / "paper";
  const std::string cmd = std::string(PED_EXE) + " reproduce paper --quick -j 2 -o " + out + " > " + (tmp / "out.txt") +
                          " 2> " + (tmp / "err.txt");
  const int code = std::system(cmd.c_str());
  std::ifstream err(tmp / "err.txt");
  const std::string err_text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  ASSERT_EQ(code, 0) << err_text;
  ASSERT_TRUE(fs::exists(out + "/paper.html"));
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out + "/paper.json"));
  EXPECT_EQ(j["mode"], "quick");
  EXPECT_EQ(j["summary"]["runs_ok"], true);
  EXPECT_EQ(j["summary"]["checks_failed"], 0);
  std::set<std::string> runs;
  for (const auto& r : j["runs"]) {
    runs.insert(r["name"].get<std::string>());
    EXPECT_EQ(r["status"], "normal termination") << r.dump();
    EXPECT_TRUE(fs::exists(out + "/" + r["name"].get<std::string>() + "/summary.json")) << r["name"];
  }
  for (const char* name : {"swing-1d", "swing-hybrid", "to-peak-1d", "to-peak-hybrid", "impact-passive", "impact-1d",
                           "impact-hybrid", "rigs-stress_strain-ehtm_modified", "rigs-stress_strain-mat_s15",
                           "rigs-stress_strain-ehtm", "rigs-force_length"})
    EXPECT_TRUE(runs.count(name)) << name;
  for (const auto& it : j["items"]) {
    SCOPED_TRACE(it["id"].get<std::string>());
    const std::string id = it["id"];
    if (id.rfind("figure10.time_to_177.", 0) == 0) continue;  // not reached with the soft volumes
    EXPECT_NE(it["agree"], "not measured");
    if (it["check"].get<bool>()) EXPECT_EQ(it["agree"], "yes") << it.dump();
  }
  // the impacts start from the swings' checkpoints at their peaks (to-peak-*/checkpoint_*.json)
  for (const char* m : {"1d", "hybrid"}) EXPECT_TRUE(fs::exists(j["checkpoints"][m].get<std::string>())) << m;
  std::ifstream o(tmp / "out.txt");
  const std::string out_text((std::istreambuf_iterator<char>(o)), std::istreambuf_iterator<char>());
  EXPECT_THAT(out_text, HasSubstr("checks failed: 0; every run in normal termination;"));
}

}  // namespace
