// The hybrid muscles (muscles.representation: hybrid, bodies/soft/hybrid_fibres.h, issue 14) in the assembled body
// (validation tier: the element's statics and the runs' own checks, no outside reference):
// - the FCR 20 km/h case (scenarios/paper-fcr-20kmh.yaml, its 8/2 mesh) built with hybrid fibres, every muscle
//   active at 0.3: after one step every strand carries its area share of the muscle's force (the same force along a
//   strand, Σ T_s = F), and each muscle's loads on its two anchor bones pull them towards each other with the
//   strands' tension (Σ |load| over the bones <= 2 F, and >= 0.9 of it: the fibres' end segments are nearly
//   parallel: measured 0.954-1.000);
// - the gait swing with hybrid fibres and the soft volumes (scenarios/gait-swing.yaml, 8/2, the first 150 ms):
//   normal termination, energy audit residual <= 5 %, J_min > 0.1 (the checks); the swing's peak knee and
//   hip angles are recorded;
// - checkpoints: a hybrid run's muscles are saved and restored exactly (restore, then save again: the same numbers),
//   and a passive run starts from its state without them;
//   the paper's impact from the swing (scenarios/paper-impact-from-swing.yaml): the hybrid swing checkpointed at
//   78 ms (3 ms before its first peak, swing_peak_time_s 81 ms measured), then the FCR at 20 km/h from that state,
//   150 ms of it: normal termination, energy residual <= 5 %, J_min > 0.1, the first contact within 1 ms of its
//   planned time;
// - bad input: ehtm_modified in the body (unstable at the scenario's step: refused naming the muscle and the step it
//   would need) and hybrid on ode.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bodies/soft/hybrid_fibres.h"
#include "engine/core/error.h"
#include "scenarios/checkpoint.h"
#include "tests/test_tmpdir.h"
#include "scenarios/run.h"
#include "scenarios/sim.h"
#include "tests/scenarios/sim_fixture.h"

using namespace ped::scenarios;
using ::testing::HasSubstr;

namespace {

const std::vector<std::string> kHybrid{"muscles.representation=hybrid", "muscles.activation={default: 0.3}"};

std::string scenario_file(const std::string& name) { return std::string(PED_SOURCE_DIR) + "/scenarios/" + name; }

}  // namespace

TEST(HybridInTheBody, EveryStrandCarriesItsShareAndTheBonesTheTension) {
  const Scenario s = load_scenario(scenario_file("paper-fcr-20kmh.yaml"), kHybrid);
  const std::unique_ptr<Sim> sim = build_sim(s, PED_DATA_DIR, test::quiet_log());
  ASSERT_NE(sim->muscles, nullptr);
  EXPECT_EQ(sim->muscles->representation(), "hybrid");
  auto* fibres = dynamic_cast<ped::bodies::soft::HybridFibres*>(sim->muscles);
  ASSERT_NE(fibres, nullptr);
  ASSERT_EQ(fibres->size(), sim->soft.ids.size());
  for (auto& e : sim->elements) e->apply(*sim->world);
  const auto samples = fibres->sample(*sim->world);
  double ratio_min = 2.0, ratio_max = 0.0;
  for (std::size_t i = 0; i < fibres->size(); ++i) {
    const std::string& name = fibres->muscle_name(i);
    EXPECT_TRUE(fibres->active(i)) << name;
    const auto t = fibres->strand_tensions(i);
    const auto& strands = sim->hybrid_plan->muscles[i].strands;
    ASSERT_EQ(t.size(), strands.size());
    double sum = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k) sum += t[k];
    for (std::size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(t[k] / strands[k].weight, sum, 1e-9 * sum) << name;
    EXPECT_GT(sum, 0.0) << name;
    EXPECT_EQ(samples[i].strands, static_cast<int>(strands.size()));
    EXPECT_LE(samples[i].strand_l_min, samples[i].out.l_mtc);
    EXPECT_GE(samples[i].strand_l_max, samples[i].out.l_mtc);
    // the origin and the insertion bone (a section on a flexible bone may span two of its pieces): each end of each
    // strand pulls with T_s, so Σ |load| over the bones is at most 2 F, and 2 F for parallel end segments
    const auto loads = fibres->bone_loads(i);
    ASSERT_GE(loads.size(), 2u) << name;
    double total = 0.0;
    for (const auto& l : loads) total += l.force.norm();
    EXPECT_LE(total, 2.0 * sum * (1.0 + 1e-12)) << name;
    ratio_min = std::min(ratio_min, total / (2.0 * sum));
    ratio_max = std::max(ratio_max, total / (2.0 * sum));
    if (loads.size() == 2) {  // they pull the two bones towards each other
      const ped::engine::Vec3 between = sim->world->pose(loads[1].body).position - sim->world->pose(loads[0].body).position;
      EXPECT_GT(loads[0].force.dot(between), 0.0) << name;
      EXPECT_LT(loads[1].force.dot(between), 0.0) << name;
    }
  }
  EXPECT_GE(ratio_min, 0.9);
  RecordProperty("bone_load_over_tension_min", std::to_string(ratio_min));
  RecordProperty("bone_load_over_tension_max", std::to_string(ratio_max));
}

TEST(HybridInTheBody, GaitSwingEndsNormallyWithinTheEnergyAndVolumeBounds) {
  RunOptions opt;
  opt.report = false;
  const RunResult r = run_scenario(
      load_scenario(scenario_file("gait-swing.yaml"),
                    {"muscles.representation=hybrid", "body.soft_muscles=true",
                     "body.muscle_mesh={elements_per_length: 8, cross_section_cells: 2}", "simulation.duration_s=0.15"}),
      nullptr, opt);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_LE(r.energy.error_max, 0.05);
  ASSERT_TRUE(r.soft.has_value());
  ASSERT_TRUE(r.soft->min_volume_ratio.has_value());
  EXPECT_GT(*r.soft->min_volume_ratio, 0.1);
  ASSERT_TRUE(r.swing.has_value());
  RecordProperty("knee_included_max_deg", std::to_string(r.swing->knee_included_max_deg));
  RecordProperty("hip_included_max_deg", std::to_string(r.swing->hip_included_max_deg));
  RecordProperty("energy_error_max", std::to_string(r.energy.error_max));
}

TEST(HybridInTheBody, ModifiedEhtmIsRefusedWhereItsLoadsAreUnstable) {
  const Scenario s =
      load_scenario(scenario_file("gait-swing.yaml"), {"muscles.representation=hybrid", "muscles.fibre_model=ehtm_modified",
                                                       "body.soft_muscles=true"});
  try {
    build_sim(s, PED_DATA_DIR, test::quiet_log());
    FAIL() << "no error";
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("muscles.fibre_model: ehtm_modified is not stable in this body at simulation.dt_s = "
                                    "0.0001 s: the CE's force-velocity damping acts directly on the light soft nodes at "
                                    "the belly's ends (no serial elastic element between them), and "));
    EXPECT_THAT(e.what(), HasSubstr("use fibre_model: ehtm (the CE in series with its SEE and SDE)"));
  }
}

TEST(HybridInTheBody, HybridOnOdeIsRefused) {
  try {
    load_scenario(scenario_file("gait-swing.yaml"), {"muscles.representation=hybrid", "simulation.backend=ode"});
    FAIL() << "no error";
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("muscles.representation: hybrid needs the soft muscle volumes, which the ode backend "
                                    "does not have"));
  }
}

TEST(HybridInTheBody, CheckpointRestoresTheMusclesExactly) {
  const ped::test::TempDir tmp;
  const std::vector<std::string> set = kHybrid;
  const std::unique_ptr<Sim> sim = test::sim("paper-fcr-20kmh.yaml", set);
  for (int k = 0; k < 50; ++k) test::step(*sim);
  const Checkpoint cp = make_checkpoint(*sim);
  const std::string path = tmp / "cp.json";
  write_checkpoint(cp, path);
  std::vector<std::string> restore = set;
  restore.push_back("initial_state=" + path);
  const std::unique_ptr<Sim> again = test::sim("paper-fcr-20kmh.yaml", restore);
  const Checkpoint back = make_checkpoint(*again);
  const auto* a = cp.element("muscles");
  const auto* b = back.element("muscles");
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(a->all_numbers().size(), b->all_numbers().size());
  EXPECT_GT(a->all_numbers().size(), 20u * 5u);  // every muscle's state entries
  for (const auto& [name, v] : a->all_numbers()) {
    ASSERT_TRUE(b->has(name)) << name;
    const auto& w = b->numbers(name);
    ASSERT_EQ(v.size(), w.size()) << name;
    for (std::size_t i = 0; i < v.size(); ++i) EXPECT_TRUE(v[i] == w[i] || (std::isnan(v[i]) && std::isnan(w[i]))) << name;
  }
  // a passive run from the hybrid one's state (the paper's passive impact "from the same posture"): the body's state
  // is restored, the muscles are left out
  const std::unique_ptr<Sim> passive =
      test::sim("paper-fcr-20kmh.yaml", {"muscles.representation=passive", "initial_state=" + path});
  EXPECT_EQ(passive->muscles, nullptr);
  EXPECT_EQ(make_checkpoint(*passive).element("muscles"), nullptr);
  EXPECT_DOUBLE_EQ(passive->world->time(), sim->world->time());
  const auto soft = passive->world->node_positions(passive->soft.ids[3]);
  const auto soft0 = sim->world->node_positions(sim->soft.ids[3]);
  EXPECT_EQ(soft.front(), soft0.front());
}

TEST(HybridInTheBody, PaperImpactFromTheSwingEndsNormally) {
  const ped::test::TempDir tmp;
  const std::vector<std::string> swing{"muscles.representation=hybrid", "body.soft_muscles=true",
                                       "body.muscle_mesh={elements_per_length: 8, cross_section_cells: 2}"};
  const std::unique_ptr<Sim> sim = test::sim("gait-swing.yaml", swing);
  while (sim->world->time() < 0.078 - 1e-9) test::step(*sim);
  const std::string path = tmp / "swing.json";
  write_checkpoint(make_checkpoint(*sim), path);
  RunOptions opt;
  opt.report = false;
  const RunResult r = run_scenario(load_scenario(scenario_file("paper-impact-from-swing.yaml"),
                                                 {"initial_state=" + path, "simulation.duration_s=0.15"}),
                                   nullptr, opt);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_LE(r.energy.error_max, 0.05);
  ASSERT_TRUE(r.soft.has_value());
  ASSERT_TRUE(r.soft->min_volume_ratio.has_value());
  EXPECT_GT(*r.soft->min_volume_ratio, 0.1);
  ASSERT_TRUE(r.vehicle.has_value());
  ASSERT_TRUE(r.vehicle->first_contact_time_s.has_value());
  // planned 5 ms after the restore from the body as restored; the swing leg keeps moving meanwhile, towards the car
  // (measured: 0.51 ms early, 2.8 mm at 20 km/h)
  EXPECT_NEAR(*r.vehicle->first_contact_time_s, sim->world->time() + 0.005, 1e-3);
  RecordProperty("energy_error_max", std::to_string(r.energy.error_max));
  RecordProperty("j_min", std::to_string(*r.soft->min_volume_ratio));
}
