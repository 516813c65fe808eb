// The passive loads as force elements (bodies/passive_joints.h), on both backends: PassiveJoints applies exactly
// the loads of passive_joint_loads() at the joint state carried from the last step, Ligaments the link springs,
// and together their work is what the body gains from them. Case: zero gravity, pelvis fixed, right knee flexed to 115 deg (into the passive flexion
// stop, Anderson & Pandy): the stop's elastic moment extends the knee, so the element's work is positive and turns
// into the body's kinetic energy.
#include "bodies/passive_joints.h"

#include <gtest/gtest.h>

#include "bodies/load.h"
#include "bodies/posture.h"
#include "engine/core/units.h"

namespace ped::bodies {
namespace {

namespace en = ped::engine;
using units::deg;

struct Knee {
  std::unique_ptr<en::World> world;
  AssembledBody body;
};

Knee flexed_knee(en::Backend backend) {
  static const BodyModel m = load_body_model(am50_directory());
  en::WorldSettings s;
  s.backend = backend;
  s.dt = 1e-4;
  s.substeps = 2;
  s.gravity = en::Vec3::Zero();
  Knee k{en::make_world(s), {}};
  Posture p = load_posture(am50_posture_file("standing"), m);
  p.coords["knee_r_flexion"] = 115 * deg;
  AssemblyOptions o;
  o.fix_pelvis = true;
  k.body = assemble(*k.world, m, p, o);
  return k;
}

class PassiveJointsTest : public ::testing::TestWithParam<en::Backend> {};

TEST_P(PassiveJointsTest, AppliesTheLawsOfTheCarriedStateAndAccountsTheirWork) {
  Knee a = flexed_knee(GetParam()), b = flexed_knee(GetParam());
  PassiveJoints element(*a.world, a.body);
  Ligaments ligaments(a.body);
  EXPECT_EQ(element.name(), "passive_joints");
  EXPECT_EQ(ligaments.name(), "ligaments");
  EXPECT_EQ(element.energy().work, 0.0);
  // The same by hand on the twin world: loads from the state at the step's start, work tau . mean(qdot) dt.
  JointState js = joint_state(*b.world, b.body);
  double work = 0.0;
  for (int i = 0; i < 300; ++i) {
    element.apply(*a.world);
    ligaments.apply(*a.world);
    a.world->step();
    element.settle(*a.world);
    ligaments.settle(*a.world);
    const auto loads = passive_joint_loads(b.body, js);
    apply_passive_loads(*b.world, b.body, loads);
    b.world->step();
    const JointState next = joint_state(*b.world, b.body);
    for (std::size_t j = 0; j < loads.size(); ++j)
      for (std::size_t k = 0; k < loads[j].size(); ++k) work += loads[j][k] * 0.5 * (js.qdot[j][k] + next.qdot[j][k]) * 1e-4;
    js = next;
  }
  EXPECT_EQ(element.energy().work, work);  // bit for bit: the element is the loop's stages, nothing else
  EXPECT_EQ(element.energy().stored, 0.0);
  EXPECT_EQ(element.energy().dissipated, 0.0);
  const auto [kj, kc] = a.body.model.coordinate("knee_r_flexion");
  EXPECT_EQ(element.joint_state().q[static_cast<std::size_t>(kj)][static_cast<std::size_t>(kc)],
            js.q[static_cast<std::size_t>(kj)][static_cast<std::size_t>(kc)]);
  EXPECT_EQ(a.world->pose(a.body.bodies.back()).position, b.world->pose(b.body.bodies.back()).position);
}

// The ligaments' account: in this posture the patellar ligament starts stretched (its rest length is the
// reference posture's; 785 J stored at 115 deg knee flexion): over 30 ms it lets go of it, into the leg's motion
// (positive work) and its damper (dissipated), and ends near its rest length. (A held-tension work estimate of so
// stiff a spring misses its stored-energy change by about 25 % of the work: the O(dt) error of explicit loads.)
TEST_P(PassiveJointsTest, AStretchedLigamentReleasesItsEnergy) {
  Knee a = flexed_knee(GetParam());
  Ligaments ligaments(a.body);
  double stored0 = 0.0;
  for (const auto& l : a.body.model.links) {
    const double L = link_state(*a.world, a.body, l).length;
    stored0 += 0.5 * l.stiffness * (L - l.rest_length) * (L - l.rest_length);
  }
  for (int i = 0; i < 300; ++i) {
    ligaments.apply(*a.world);
    a.world->step();
    ligaments.settle(*a.world);
  }
  const auto e = ligaments.energy();
  std::printf("ligaments: work %.6g J, stored %.6g -> %.6g J, dissipated %.6g J\n", e.work, stored0, e.stored, e.dissipated);
  EXPECT_GT(stored0, 100.0);
  EXPECT_LT(e.stored, 0.01 * stored0);
  EXPECT_GT(e.work, 1.0);
  EXPECT_GT(e.dissipated, 0.5 * stored0);
  EXPECT_LT(e.work + e.dissipated, 1.1 * stored0);  // it gives no more than it held
}

INSTANTIATE_TEST_SUITE_P(Backends, PassiveJointsTest, ::testing::Values(en::Backend::bullet, en::Backend::ode),
                         [](const auto& i) { return std::string(en::to_string(i.param)); });

}  // namespace
}  // namespace ped::bodies
