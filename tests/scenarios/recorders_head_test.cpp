// The head recorder (scenarios/recorders_head.cpp) on a real Sim, without files: the COG acceleration is the finite
// difference of the head's COM velocity over every step (computed here from the world), the resultant is in g, HIC
// needs 16 steps, and the HIC15 window's head-contact share counts the steps in which the vehicle touches the body
// it watches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/units.h"
#include "scenarios/recorders.h"
#include "tests/scenarios/sim_fixture.h"

using namespace ped::scenarios;
using test::kRigidOde;
using test::sample;
namespace en = ped::engine;

namespace {



bool touches(const Sim& sim, en::BodyId b) {
  for (const auto& c : sim.vehicle->vehicle->contact().contacts())
    if (c.body == b) return true;
  return false;
}

}  // namespace

TEST(HeadRecorder, AccelerationIsTheHeadVelocityDifferenceOverEachStepAndTheResultantIsInG) {
  auto sim = test::sim("tb024/fcr-40kmh.yaml", kRigidOde);
  ASSERT_EQ(sim->world->body_desc(sim->head).name, "AM50/head");
  auto rec = head_recorder(*sim);
  EXPECT_EQ(rec->file(), "timeseries.csv");
  EXPECT_EQ(rec->columns(),
            (std::vector<std::string>{"head_acc_x_mps2", "head_acc_y_mps2", "head_acc_z_mps2", "head_acc_res_g"}));
  EXPECT_EQ(sample(*rec, *sim), (std::vector<double>{0.0, 0.0, 0.0, 0.0}));  // t = 0: no step yet
  const double dt = sim->settings.dt;
  en::Vec3 v_prev = sim->world->linear_velocity(sim->head);
  for (int n = 1; n <= 20; ++n) {
    test::step(*sim);
    rec->on_step(*sim);
    const en::Vec3 v = sim->world->linear_velocity(sim->head);
    const en::Vec3 a = (v - v_prev) / dt;
    v_prev = v;
    const auto row = sample(*rec, *sim);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(row[static_cast<std::size_t>(k)], a[k], 1e-9 * (1.0 + a.norm())) << n << " " << k;
    EXPECT_NEAR(row[3], a.norm() / 9.80665, 1e-9 * (1.0 + a.norm())) << n;
    EXPECT_TRUE(std::isfinite(row[3]));
  }
}

TEST(HeadRecorder, HicNeedsSixteenStepsAndHasNoContactShareWithoutAVehicle) {
  auto sim = test::sim("standing.yaml", kRigidOde);
  auto sixteen = head_recorder(*sim);
  test::step(*sim);
  auto fifteen = head_recorder(*sim);  // built one step later: sees one step fewer
  std::vector<double> t;
  for (int n = 1; n <= 15; ++n) {
    sixteen->on_step(*sim);
    if (n > 1) fifteen->on_step(*sim);
    t.push_back(sim->world->time());
    test::step(*sim);
  }
  sixteen->on_step(*sim);
  fifteen->on_step(*sim);
  t.push_back(sim->world->time());
  ASSERT_EQ(sim->world->step_count(), 16);

  RunResult few;
  fifteen->finish(*sim, few);
  EXPECT_FALSE(few.head.has_value());
  EXPECT_TRUE(few.warnings.empty());

  RunResult r;
  sixteen->finish(*sim, r);
  ASSERT_TRUE(r.head.has_value());
  EXPECT_EQ(r.head->t_s, t);  // every step's time
  EXPECT_EQ(r.head->assessment.samples, 16u);
  EXPECT_EQ(r.head->assessment.cfc_hz, 1000.0);  // 10 kHz: CFC 1000, no warning
  EXPECT_FALSE(r.head->contact_share.has_value());
  EXPECT_TRUE(r.head->warning.empty());
  EXPECT_TRUE(r.warnings.empty());
}

TEST(HeadRecorder, AVehicleFarFromTheHeadGivesAZeroContactShare) {
  auto sim = test::sim("tb024/fcr-40kmh.yaml", kRigidOde);
  auto rec = head_recorder(*sim);
  bool head_touched = false, leg_touched = false;
  for (int n = 1; n <= 60; ++n) {  // the bumper reaches the leg at about 5 ms
    test::step(*sim);
    rec->on_step(*sim);
    head_touched |= touches(*sim, sim->head);
    leg_touched |= !sim->vehicle->vehicle->contact().contacts().empty();
  }
  ASSERT_TRUE(leg_touched);
  ASSERT_FALSE(head_touched);
  RunResult r;
  rec->finish(*sim, r);
  ASSERT_TRUE(r.head.has_value());
  EXPECT_EQ(r.head->t_s.size(), 60u);
  ASSERT_TRUE(r.head->contact_share.has_value());
  EXPECT_EQ(*r.head->contact_share, 0.0);
  // A positive HIC15 with the head never on the vehicle is reported as not a head-impact value.
  ASSERT_GT(r.head->assessment.hic15.value, 0.0);
  {
    EXPECT_EQ(r.head->warning.rfind("the head did not touch the vehicle in this run (it ends at 6.0 ms): HIC15 = ", 0), 0u)
        << r.head->warning;
    EXPECT_NE(r.head->warning.find("is not a head-impact value"), std::string::npos) << r.head->warning;
    EXPECT_NE(std::find(r.warnings.begin(), r.warnings.end(), r.head->warning), r.warnings.end());
  }
}

// The head-contact flag: the vehicle does not reach the head in a short run, so the recorder watches the struck
// leg's bodies instead (Sim::head is what it reads, at construction and every step): for each of them its
// share of the HIC15 window must be the share of the window's steps in which the test saw that body in the
// vehicle's contacts.
TEST(HeadRecorder, TheContactShareCountsTheWindowsStepsWithTheWatchedBodyOnTheVehicle) {
  auto sim = test::sim("tb024/fcr-40kmh.yaml", kRigidOde);
  const en::BodyId head = sim->head;
  struct Probe {
    en::BodyId body;
    std::string name;
    std::unique_ptr<Recorder> rec;
    std::vector<double> t;
    std::vector<char> touch;
  };
  std::vector<Probe> probes;
  for (std::size_t g = 0; g < sim->body.model.segments.size(); ++g) {
    const auto& seg = sim->body.model.segments[g];
    if (seg.side != sim->side || (seg.bone.rfind("tibia", 0) != 0 && seg.bone.rfind("femur", 0) != 0)) continue;
    sim->head = sim->body.bodies[g];
    probes.push_back({sim->head, seg.name, head_recorder(*sim), {}, {}});
  }
  ASSERT_GE(probes.size(), 4u);
  for (int n = 1; n <= 90; ++n) {
    test::step(*sim);
    for (auto& p : probes) {
      sim->head = p.body;
      p.rec->on_step(*sim);
      p.t.push_back(sim->world->time());
      p.touch.push_back(touches(*sim, p.body));
    }
  }
  int touched = 0, shared = 0, partly = 0;
  for (auto& p : probes) {
    sim->head = p.body;
    RunResult r;
    p.rec->finish(*sim, r);
    ASSERT_TRUE(r.head && r.head->contact_share) << p.name;
    const auto& hic = r.head->assessment.hic15;
    std::size_t in = 0, on = 0;
    for (std::size_t i = 0; i < p.t.size(); ++i)
      if (p.t[i] >= hic.t1_s && p.t[i] <= hic.t2_s) ++in, on += p.touch[i];
    const double share = in ? double(on) / double(in) : 0.0;
    EXPECT_DOUBLE_EQ(*r.head->contact_share, share) << p.name << " window " << hic.t1_s << "-" << hic.t2_s;
    const bool any = std::count(p.touch.begin(), p.touch.end(), 1) > 0;
    touched += any;
    shared += share > 0.0;
    partly += share > 0.0 && share < 1.0;
    if (!any) {
      EXPECT_EQ(*r.head->contact_share, 0.0) << p.name;
    }
  }
  sim->head = head;
  EXPECT_GT(touched, 0);
  EXPECT_GT(shared, 0);  // the bumper impact is in the leg's HIC15 window
  EXPECT_GT(partly, 0);  // and a window that starts before a piece's contact counts only its steps on the vehicle
}
