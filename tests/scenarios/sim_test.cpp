// build_sim (scenarios/sim.h): what a run is made of, stage by stage, for the rigid and the soft body, with and
// without a vehicle; the Vehicle is complete when built (its contact exists before the first step).
#include "scenarios/sim.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bodies/soft/bone_contact.h"
#include "engine/core/error.h"
#include "tests/scenarios/sim_fixture.h"

using ::testing::HasSubstr;
using namespace ped::scenarios;

namespace {
std::vector<std::string> names(const Sim& s) {
  std::vector<std::string> n;
  for (const auto& e : s.elements) n.push_back(e->name());
  return n;
}
}  // namespace

TEST(BuildSim, RigidImpactHasPassiveJointsLigamentsAndTheVehicleInThatOrder) {
  auto s = test::sim("tb024/fcr-40kmh.yaml", {"body.soft_muscles=false", "simulation.backend=ode"});
  EXPECT_EQ(names(*s), (std::vector<std::string>{"passive_joints", "ligaments", "vehicle"}));
  ASSERT_TRUE(s->vehicle.has_value());
  EXPECT_EQ(s->vehicle->type, "fcr");
  EXPECT_NEAR(s->vehicle->speed_mps, 40.0 / 3.6, 1e-12);
  EXPECT_EQ(s->vehicle->vehicle, s->elements[2].get());
  EXPECT_TRUE(s->soft.ids.empty());
  EXPECT_EQ(s->world->body_desc(s->head).name, "AM50/head");
  EXPECT_EQ(s->side, 'r');
  // Complete after construction: the contact exists, with no force and no energy before the first step.
  const auto& car = *s->vehicle->vehicle;
  EXPECT_EQ(car.contact().contacts().size(), 0u);
  EXPECT_EQ(car.energy().work, 0.0);
  EXPECT_FALSE(car.contact().first_contact().occurred);
  EXPECT_EQ(s->world->body_desc(car.body()).name, "fcr");
  // 0.25 s at 1e-4 s, 10 kHz output.
  EXPECT_EQ(s->step_count(), 2500);
  EXPECT_EQ(s->sample_every(), 1);
  EXPECT_NEAR(s->body_mass_kg(), 77.0, 0.77);
}

TEST(BuildSim, NoVehicleMeansNoVehicleElement) {
  auto s = test::sim("standing.yaml", {"body.soft_muscles=false", "simulation.backend=ode"});
  EXPECT_EQ(names(*s), (std::vector<std::string>{"passive_joints", "ligaments"}));
  EXPECT_FALSE(s->vehicle.has_value());
  EXPECT_EQ(s->sample_every(), 10);  // 1 kHz output at dt = 1e-4 s
}

TEST(BuildSim, SoftLegsAddTheTethersBoneContactAndTendonsAndRaiseTheSubSteps) {
  auto s = test::sim("paper-fcr-20kmh.yaml", {});
  EXPECT_EQ(names(*s), (std::vector<std::string>{"passive_joints", "ligaments", "tethers", "bone_contact", "tendons",
                                                  "vehicle"}));
  ASSERT_TRUE(s->soft_plan.has_value());
  EXPECT_EQ(s->soft.ids.size(), 20u);
  EXPECT_GE(s->settings.substeps, s->soft_plan->substeps(s->settings.dt));
  EXPECT_TRUE(s->settings.bullet_deformable_world);
  const auto* tethers = dynamic_cast<const ped::bodies::soft::TetherLoads*>(s->elements[2].get());
  ASSERT_NE(tethers, nullptr);
  EXPECT_GT(tethers->tethers().links.size(), 100u);
  ASSERT_NE(s->bone_contact, nullptr);  // every soft body against its own leg's bones
  EXPECT_EQ(s->bone_contact->contacts().bodies.size(), 20u);
  const auto* tendons = dynamic_cast<const ped::bodies::soft::TendonStrandLoads*>(s->elements[4].get());
  ASSERT_NE(tendons, nullptr);
  EXPECT_GT(tendons->strands().size(), 100u);
  EXPECT_LE(tendons->stability().rho, 2.0);
  EXPECT_GT(s->vehicle->soft_surface_nodes, 100u);
  EXPECT_GT(s->vehicle->bone_radius_pieces, 0);
  EXPECT_NEAR(s->body_mass_kg(), 77.0, 0.77);
  EXPECT_NEAR(s->soft_mass_kg(), s->soft_plan->mass.total, 0.0);
}

TEST(BuildSim, AVehicleThatMissesIsReportedWhileBuilding) {
  try {
    test::sim("tb024/fcr-40kmh.yaml", {"body.soft_muscles=false", "vehicle.lateral_offset_m=1.9"});
    FAIL() << "expected InputError";
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("it does not reach the pedestrian"));
  }
}
