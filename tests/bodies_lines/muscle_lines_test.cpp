// Tests of the 1D EHTM muscles on the rigid bones (bodies/lines/muscle_lines.h). One source, two binaries
// (tests/bodies_lines/CMakeLists.txt):
//
// bodies_lines_muscle_lines_validation_test (label validation, PED_MUSCLE_LINES_VALIDATION): issue 12's check
//   "one EHTM between two rigid bodies in the world matches `pedimpact muscle`'s isometric rig to 1 %": the rig
//   files data/muscles/rigs/piglet_isometric.yaml (Zajac activation) and cat_soleus_isometric.yaml (modified
//   Hatze) are run with run_rig() (what `pedimpact muscle RIG.yaml` runs) and the same muscle is built as a
//   MuscleLines element between two fixed bodies whose attachment points are l_MTC apart. The element is open
//   loop from activation *levels*; the rig's stimulation table (0, then 1 on [0.1, 1.1) s, then 0) is fed as the
//   level table, which the element turns into STIM with stimulation_for_activation(): level 0 -> STIM 0 and level 1
//   -> STIM 1 exactly for Hatze (q = 1 is unreachable, so STIM saturates at 1), level 1 -> STIM = β_q(1 - q0)/
//   (1 - (1 - q0)(1 - β_q)) = 0.9998 for the piglet's Zajac constants (steady q 1.0000 instead of 1.0001, 1e-4
//   relative). Same parameters, same physics step, same CVODE settings: F_MTC(t) must agree to 1 % of the rig's
//   peak at every output time of the rig (the agreement found is ~1e-4, printed).
//
// bodies_lines_muscle_lines_test (label unit):
//   * the element's energy account on a body hanging from one active muscle under gravity: work = ce_work -
//     Δstored - dissipated and work = Δ(kinetic + potential energy) of the body, both to O(dt) (checked by halving
//     dt: the defects halve);
//   * the AM50 plan: 20 muscles named <muscle>_<side>, the quadriceps over the patella to a tibia piece, every
//     point and cylinder on a piece of its AM50 frame, the scaled EHTM parameters, the attachments' stable steps
//     (printed: the patella sets plan.h_stable);
//   * the stability refusal: a strongly damped muscle on a 10 g body ends the run with a NumericalError naming
//     the body.
#include "bodies/lines/muscle_lines.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "bodies/load.h"
#include "bodies/posture.h"
#include "bodies/soft/body_muscles.h"
#include "engine/core/error.h"
#include "muscles/parameter_sets.h"
#include "muscles/rig.h"

namespace eng = ped::engine;
namespace mus = ped::muscles;
using ped::bodies::AssembledBody;
using ped::bodies::BodyModel;
using ped::bodies::lines::LineDrive;
using ped::bodies::lines::LineDriveSettings;
using ped::bodies::lines::LineMuscleModel;
using ped::bodies::lines::LinePlan;
using ped::bodies::lines::MuscleLines;
using ::testing::HasSubstr;

namespace {

/// Two engine bodies as a hand-made AssembledBody of two segments whose frames are the body frames (COM at the
/// segment origin), so that SegmentPoint::local is the point in the engine body frame.
struct TwoBodies {
  std::unique_ptr<eng::World> w;
  AssembledBody body;
  eng::BodyId a, b;
};

TwoBodies two_bodies(eng::Backend backend, double dt, const eng::Vec3& gravity, const eng::Pose& X_WA,
                     const eng::Pose& X_WB, eng::Motion motion_b, double mass_b, const std::string& name_b) {
  TwoBodies t;
  eng::WorldSettings ws;
  ws.backend = backend;
  ws.dt = dt;
  ws.gravity = gravity;
  t.w = eng::make_world(ws);
  eng::BodyDesc da;
  da.name = "anchor";
  da.motion = eng::Motion::fixed;
  da.pose = X_WA;
  t.a = t.w->add_body(da);
  eng::BodyDesc db;
  db.name = name_b;
  db.motion = motion_b;
  db.mass = mass_b;
  db.inertia = eng::Mat3::Identity() * (0.4 * mass_b * 0.02 * 0.02);  // a 2 cm sphere
  db.pose = X_WB;
  t.b = t.w->add_body(db);
  t.body.model.name = "two_bodies";
  t.body.model.segments.resize(2);
  t.body.model.segments[0].name = "anchor";
  t.body.model.segments[1].name = name_b;
  t.body.model.segments[1].mass = mass_b;
  t.body.bodies = {t.a, t.b};
  return t;
}

/// A plan with one muscle from segment 0 (point a) to segment 1 (point b).
LinePlan one_muscle(const mus::EhtmParameters& p, const eng::Vec3& a, const eng::Vec3& b) {
  LinePlan plan;
  LineMuscleModel m;
  m.name = p.name;
  m.base = p.name;
  m.points = {{0, a}, {1, b}};
  m.ehtm = p;
  plan.muscles.push_back(m);
  return plan;
}

}  // namespace

#ifdef PED_MUSCLE_LINES_VALIDATION
// =====================================================================================================
// Validation: the isometric rigs of `pedimpact muscle`.

class RigTest : public ::testing::TestWithParam<std::tuple<eng::Backend, std::string>> {};

TEST_P(RigTest, OneMuscleBetweenTwoBodiesMatchesTheIsometricRig) {
  const auto [backend, rig] = GetParam();
  const mus::RigSpec spec = mus::load_rig(std::string(PED_DATA_DIR) + "/muscles/rigs/" + rig + ".yaml");
  ASSERT_EQ(spec.kind, mus::RigKind::isometric);
  ASSERT_EQ(spec.muscle.kind, mus::ModelKind::ehtm);
  ASSERT_EQ(spec.controller.kind, mus::ControllerKind::open_loop);
  const mus::RigResult ref = mus::run_rig(spec);
  ASSERT_EQ(ref.status, "normal termination") << ref.error;
  ASSERT_GT(ref.rows.size(), 100u);

  // The two bodies in a generic placement; the attachment points l_MTC apart.
  const eng::Pose X_WA{eng::Vec3(0.1, -0.2, 1.0), eng::Quat(Eigen::AngleAxisd(0.4, eng::Vec3(1, 1, 0).normalized()))};
  const eng::Vec3 a_local(0.01, 0.02, -0.01), u = eng::Vec3(1, -2, 2).normalized();
  const eng::Vec3 b_W = X_WA.transform(a_local) + spec.l_mtc * u;
  const eng::Pose X_WB{b_W - eng::Vec3(0.0, 0.0, 0.03), eng::Quat(Eigen::AngleAxisd(-1.0, eng::Vec3::UnitZ()))};
  TwoBodies t = two_bodies(backend, spec.dt, eng::Vec3(0, 0, -9.80665), X_WA, X_WB, eng::Motion::fixed, 0.0, "insertion");
  const LinePlan plan = one_muscle(spec.muscle.ehtm, a_local, X_WB.inverse().transform(b_W));

  LineDriveSettings s;
  s.activation = spec.activation;
  s.integrator = spec.integrator;
  std::vector<LineDrive> drive{LineDrive{true, spec.controller.open_loop}};
  mus::MuscleIntegratorContext ctx;
  MuscleLines lines(plan, t.body, *t.w, drive, s, ctx);
  EXPECT_NEAR(lines.sample(*t.w)[0].out.l_mtc, spec.l_mtc, 1e-12);

  const long nsteps = std::lround(spec.duration / spec.dt);
  const long out_every = std::max(1L, std::lround(spec.output_dt / spec.dt));
  double worst = 0.0, worst_t = 0.0, peak = 0.0;
  std::size_t row = 0;
  for (long i = 0; i <= nsteps; ++i) {
    if (i % out_every == 0) {
      ASSERT_LT(row, ref.rows.size());
      const mus::MuscleOutput& r = ref.rows[row++];
      ASSERT_NEAR(r.t, t.w->time(), 1e-9);
      const double f = lines.sample(*t.w)[0].out.f_mtc;
      peak = std::max(peak, f);
      if (std::abs(f - r.f_mtc) > worst) {
        worst = std::abs(f - r.f_mtc);
        worst_t = r.t;
      }
    }
    if (i == nsteps) break;
    lines.apply(*t.w);
    t.w->step();
    lines.settle(*t.w);
  }
  EXPECT_EQ(row, ref.rows.size());
  EXPECT_NEAR(peak, ref.f_mtc_peak, 0.01 * ref.f_mtc_peak);
  EXPECT_LE(worst, 0.01 * ref.f_mtc_peak) << "at t = " << worst_t << " s";
  std::cout << rig << " on " << eng::to_string(backend) << ": rig peak F_MTC " << ref.f_mtc_peak << " N, line peak "
            << peak << " N, largest |difference| " << worst << " N (" << 100.0 * worst / ref.f_mtc_peak
            << " % of the peak) at t = " << worst_t << " s\n";
  RecordProperty("max_difference_percent_of_peak", std::to_string(100.0 * worst / ref.f_mtc_peak));
}

INSTANTIATE_TEST_SUITE_P(Rigs, RigTest,
                         ::testing::Combine(::testing::Values(eng::Backend::bullet, eng::Backend::ode),
                                            ::testing::Values(std::string("piglet_isometric"),
                                                              std::string("cat_soleus_isometric"))),
                         [](const auto& i) {
                           return std::string(eng::to_string(std::get<0>(i.param))) + "_" + std::get<1>(i.param);
                         });

#else
// =====================================================================================================
// Unit tests.

namespace {

std::string backend_name(const ::testing::TestParamInfo<eng::Backend>& i) { return std::string(eng::to_string(i.param)); }

struct EnergyRun {
  double work = 0.0;       ///< the element's work on the body [J]
  double muscle = 0.0;     ///< ce_work - Δstored - dissipated [J]
  double mechanical = 0.0; ///< Δ(kinetic + potential) of the body [J]
  double ce_work = 0.0, stored = 0.0, dissipated = 0.0, drop = 0.0, lift = 0.0;
  /// Σ ½ m |Δv|^2 over the steps: what Σ f·Δx of a held force exceeds the kinetic-energy change by under
  /// symplectic Euler (v1 = v0 + h F/m, x1 = x0 + h v1: F·h v1 - ½ m (v1² - v0²) - (-m g·h v1) = ½ m |v1 - v0|²) [J]
  double euler_defect = 0.0;
};

/// A 1 kg body hanging from the piglet muscle (vertical, from a fixed anchor to the body's COM) under gravity,
/// activation level 1 from t = 0 (Zajac, τ_q = 25 ms): it first sinks into the tendon, then the CE shortens on its
/// ascending limb and lifts it, and it settles. `duration` [s] at step `dt` [s].
EnergyRun hanging_body(eng::Backend backend, double dt, double duration) {
  mus::EhtmParameters p = mus::load_parameter_set("piglet", mus::ModelKind::ehtm).ehtm;
  p.name = "piglet";
  const double l0 = p.l_see0 + p.l_ce_opt;  // l_MTC at t = 0 [m]
  const eng::Pose X_WA{eng::Vec3(0.0, 0.0, 1.0), eng::Quat::Identity()};
  const eng::Pose X_WB{eng::Vec3(0.0, 0.0, 1.0 - l0), eng::Quat(Eigen::AngleAxisd(0.3, eng::Vec3::UnitX()))};
  TwoBodies t = two_bodies(backend, dt, eng::Vec3(0, 0, -9.80665), X_WA, X_WB, eng::Motion::dynamic, 1.0, "weight");
  const LinePlan plan = one_muscle(p, eng::Vec3::Zero(), eng::Vec3::Zero());
  LineDriveSettings s;
  s.activation.model = mus::ActivationModel::zajac;
  s.activation.q0 = 1e-4;
  s.activation.tau_q = 0.025;
  s.activation.beta_q = 0.5;
  std::vector<LineDrive> drive{LineDrive{true, mus::Curve::constant(1.0)}};
  mus::MuscleIntegratorContext ctx;
  MuscleLines lines(plan, t.body, *t.w, drive, s, ctx);
  const double e0 = t.w->kinetic_energy() + t.w->potential_energy();
  const double stored0 = lines.energy().stored;
  const double z0 = t.w->pose(t.b).position.z();
  const long n = std::lround(duration / dt);
  double z_min = z0, euler = 0.0;
  for (long i = 0; i < n; ++i) {
    const eng::Vec3 v0 = t.w->linear_velocity(t.b);
    lines.apply(*t.w);
    t.w->step();
    lines.settle(*t.w);
    z_min = std::min(z_min, t.w->pose(t.b).position.z());
    euler += 0.5 * 1.0 * (t.w->linear_velocity(t.b) - v0).squaredNorm();
  }
  const eng::ElementEnergy e = lines.energy();
  EnergyRun r;
  r.work = e.work;
  r.ce_work = lines.ce_work();
  r.stored = e.stored - stored0;
  r.dissipated = e.dissipated;
  r.muscle = lines.ce_work() - (e.stored - stored0) - e.dissipated;
  r.mechanical = t.w->kinetic_energy() + t.w->potential_energy() - e0;
  r.drop = z0 - z_min;
  r.lift = t.w->pose(t.b).position.z() - z_min;
  r.euler_defect = euler;
  return r;
}

class EnergyTest : public ::testing::TestWithParam<eng::Backend> {};

// The defects are O(dt), from the explicit coupling:
//  * body: the element books the held path force times the displacement of its material point, Σ f·Δx. Under
//    the engines' symplectic Euler that exceeds Δ(KE + PE) by Σ ½ m |Δv|² (O(h) over a run: ½ h ∫ |F_net|²/m dt),
//    which the test accumulates from the body's velocities: the defect must be that, to 1e-4 relative (found: to
//    all printed digits on both backends);
//  * muscle: ce_work and dissipated are rectangle-rule sums of the CE and SDE powers at the step starts, stored is
//    the exact elastic energy of the muscle state.
// Both defects must stay below 1 % of the energy turned over (|work|) at dt = 1e-4 s and halve (ratio 0.4 .. 0.6)
// when dt is halved.
TEST_P(EnergyTest, WorkBalancesTheMuscleAndTheBody) {
  const double duration = 0.5;
  const EnergyRun r1 = hanging_body(GetParam(), 1e-4, duration);
  const EnergyRun r2 = hanging_body(GetParam(), 0.5e-4, duration);
  for (const EnergyRun* r : {&r1, &r2})
    std::cout << eng::to_string(GetParam()) << ": work " << r->work << " J, ce_work " << r->ce_work << " J, Δstored "
              << r->stored << " J, dissipated " << r->dissipated << " J, Δ(KE + PE) " << r->mechanical
              << " J, drop " << r->drop << " m, lift " << r->lift << " m; defects: muscle " << r->work - r->muscle
              << " J, body " << r->work - r->mechanical << " J (symplectic Euler: " << r->euler_defect << " J)\n";
  // The run exercises the account: the body sinks into the tendon, the CE lifts it, the SDE dissipates.
  EXPECT_GT(r1.drop, 1e-3);
  EXPECT_GT(r1.lift, 1e-3);
  EXPECT_GT(r1.ce_work, 0.02);
  EXPECT_GT(r1.dissipated, 0.0);
  const double scale = std::abs(r1.work);
  EXPECT_NEAR(r1.work, r1.muscle, 1e-2 * scale);
  EXPECT_NEAR(r1.work, r1.mechanical, 1e-2 * scale);
  for (const EnergyRun* r : {&r1, &r2})
    EXPECT_NEAR(r->work - r->mechanical, r->euler_defect, 1e-4 * r->euler_defect);
  const double d1m = r1.work - r1.muscle, d2m = r2.work - r2.muscle;
  const double d1b = r1.work - r1.mechanical, d2b = r2.work - r2.mechanical;
  EXPECT_GT(d2m / d1m, 0.4);
  EXPECT_LT(d2m / d1m, 0.6);
  EXPECT_GT(d2b / d1b, 0.4);
  EXPECT_LT(d2b / d1b, 0.6);
}

INSTANTIATE_TEST_SUITE_P(Backends, EnergyTest, ::testing::Values(eng::Backend::bullet, eng::Backend::ode), backend_name);

// ---------------------------------------------------------------------------------------------------------

const ped::bodies::soft::MuscleLibrary& lib() {
  static const ped::bodies::soft::MuscleLibrary l = ped::bodies::soft::load_muscle_library();
  return l;
}
const BodyModel& am50() {
  static const BodyModel m = ped::bodies::load_body_model(PED_DATA_DIR "/bodies/am50");
  return m;
}

TEST(LinePlanAm50, TwentyMusclesOnTheRightBonesWithTheScaledParameters) {
  const BodyModel& m = am50();
  const auto poses =
      ped::bodies::solve_posture(m, ped::bodies::load_posture(PED_DATA_DIR "/bodies/am50/postures/tb024_midstance.yaml", m));
  const LinePlan plan = ped::bodies::lines::plan_muscle_lines(lib(), m, poses);
  ASSERT_EQ(plan.muscles.size(), 20u);
  ASSERT_EQ(lib().muscles.size(), 10u);

  std::set<std::string> names;
  for (const auto& x : plan.muscles) names.insert(x.name);
  EXPECT_EQ(names.size(), 20u);
  for (const auto& spec : lib().muscles)
    for (const char* side : {"_r", "_l"}) EXPECT_TRUE(names.count(spec.name + side)) << spec.name << side;
  EXPECT_TRUE(names.count("soleus_r"));

  const ped::bodies::paths::Am50Reference ref = ped::bodies::soft::am50_reference(m);
  const mus::EhtmParameters standard = mus::load_parameter_set(lib().active.parameter_set, mus::ModelKind::ehtm).ehtm;
  const std::set<std::string> frames{"pelvis", "femur", "tibia", "patella", "foot"};
  for (const LineMuscleModel& x : plan.muscles) {
    SCOPED_TRACE(x.name);
    EXPECT_EQ(x.name, x.base + "_" + x.side);
    ASSERT_EQ(x.points.size(), x.path.points.size());
    ASSERT_GE(x.points.size(), 2u);
    ASSERT_EQ(x.wraps.size(), x.path.wraps.size());
    for (std::size_t i = 0; i < x.points.size(); ++i) {
      const std::string& frame = x.path.points[i].frame;
      const std::string kind = frame == "pelvis" ? frame : frame.substr(0, frame.rfind('_'));
      EXPECT_TRUE(frames.count(kind)) << "point " << i << " on frame " << frame;
      if (kind != "pelvis") {
        EXPECT_EQ(frame.back(), x.side) << "point " << i << " on frame " << frame;
      }
      const auto segs = ped::bodies::soft::frame_segments(m, frame);
      EXPECT_NE(std::find(segs.begin(), segs.end(), x.points[i].segment), segs.end())
          << "point " << i << " of frame " << frame << " on segment " << m.segments[static_cast<std::size_t>(x.points[i].segment)].name;
      // the segment point is the frame point (reference configuration)
      const auto& g = m.segments[static_cast<std::size_t>(x.points[i].segment)];
      const eng::Vec3 p_ref = ped::bodies::paths::frame_pose(ref.frames, frame, x.name).transform(x.path.points[i].point);
      EXPECT_LT((g.reference.apply(x.points[i].local) - p_ref).norm(), 1e-12) << "point " << i;
    }
    for (std::size_t i = 0; i < x.wraps.size(); ++i) {
      const auto segs = ped::bodies::soft::frame_segments(m, x.path.wraps[i].frame);
      EXPECT_NE(std::find(segs.begin(), segs.end(), x.wraps[i].segment), segs.end()) << "cylinder " << x.wraps[i].name;
      EXPECT_EQ(x.wraps[i].radius, x.path.wraps[i].radius);
    }
    // EHTM: the path's scaled Hill values over the library's set.
    EXPECT_EQ(x.ehtm.f_max, x.path.hill.f_max);
    EXPECT_EQ(x.ehtm.l_ce_opt, x.path.hill.l_opt);
    EXPECT_EQ(x.ehtm.l_see0, x.path.hill.l_slack);
    EXPECT_DOUBLE_EQ(x.ehtm.df_see0, 0.4 * x.path.hill.f_max);
    EXPECT_EQ(x.ehtm.pcsa, x.path.hill.pcsa);
    EXPECT_GT(x.ehtm.f_max, 0.0);
    EXPECT_EQ(x.ehtm.d_se, standard.d_se);
    EXPECT_EQ(x.ehtm.a_rel0, standard.a_rel0);
    EXPECT_EQ(x.ehtm.du_see_l, standard.du_see_l);
  }
  // The quadriceps, uncut: over the patella to a tibia piece.
  for (const char* q : {"rectus_femoris", "vastus_medialis", "vastus_lateralis", "vastus_intermedius"})
    for (char side : {'r', 'l'}) {
      const std::string name = std::string(q) + "_" + side;
      SCOPED_TRACE(name);
      const auto it = std::find_if(plan.muscles.begin(), plan.muscles.end(), [&](const auto& x) { return x.name == name; });
      ASSERT_NE(it, plan.muscles.end());
      const auto patella = ped::bodies::soft::frame_segments(m, std::string("patella_") + side);
      const auto tibia = ped::bodies::soft::frame_segments(m, std::string("tibia_") + side);
      int on_patella = 0;
      for (std::size_t i = 1; i + 1 < it->points.size(); ++i)
        on_patella += std::count(patella.begin(), patella.end(), it->points[i].segment) > 0 ? 1 : 0;
      EXPECT_GE(on_patella, 1) << "via points on the patella";
      EXPECT_NE(std::find(tibia.begin(), tibia.end(), it->points.back().segment), tibia.end()) << "ends on the tibia";
    }

  // Stability: finite and positive, the smallest attachment sets it, and each attachment's h solves
  // k h^2/m + 2 c h/m = 2.
  ASSERT_FALSE(plan.attachments.empty());
  EXPECT_TRUE(std::isfinite(plan.h_stable));
  EXPECT_GT(plan.h_stable, 0.0);
  EXPECT_GE(plan.substeps(1e-4), 1);
  double h_min = std::numeric_limits<double>::infinity();
  std::string h_at;
  std::cout << "attachment                   mass [kg]   k [N/m]      c [N s/m]    h_stable [s]  muscles\n";
  for (const auto& a : plan.attachments) {
    SCOPED_TRACE(a.segment_name);
    EXPECT_EQ(a.segment_name, m.segments[static_cast<std::size_t>(a.segment)].name);
    const auto& g = m.segments[static_cast<std::size_t>(a.segment)];
    if (g.anatomical == "patella") {
      // The patella is a hinge child (joints.yaml patellofemoral): its figures are about the hinge axis, against
      // the moment of inertia about that axis, I_yy + m d^2 with d the COM's distance from the knee joint centre.
      ASSERT_TRUE(a.hinge);
      const ped::bodies::Joint& j = m.joint("patellofemoral_" + std::string(1, g.side));
      const ped::bodies::Vec3 ax = j.coords[0].axis.normalized();
      EXPECT_NEAR(a.mass, ax.dot(g.inertia * ax) + g.mass * ax.cross(g.com - j.in_child).squaredNorm(), 1e-15);
    } else {
      EXPECT_FALSE(a.hinge);
      EXPECT_EQ(a.mass, g.mass);
    }
    EXPECT_FALSE(a.muscles.empty());
    EXPECT_GT(a.h_stable, 0.0);
    if (std::isfinite(a.h_stable)) {
      EXPECT_NEAR(a.stiffness * a.h_stable * a.h_stable / a.mass + 2.0 * a.damping * a.h_stable / a.mass, 2.0, 1e-9);
    }
    if (a.h_stable < h_min) {
      h_min = a.h_stable;
      h_at = a.segment_name;
    }
    std::string ms;
    for (const auto& x : a.muscles) ms += (ms.empty() ? "" : ", ") + x;
    std::cout << fmt::format("{:<28} {:<11.4g} {:<12.4g} {:<12.4g} {:<13.4g} {}\n", a.segment_name, a.mass, a.stiffness,
                             a.damping, a.h_stable, ms);
  }
  EXPECT_EQ(plan.h_stable, h_min);
  EXPECT_EQ(plan.h_stable_at, h_at);
  // With the patella taken about its hinge (5.9e-4 s), the foot sets the step in the mid-stance posture (the
  // plantarflexors' SEE stiffness and SDE damping against the 1.06 kg foot): 1.54e-4 s measured, > 1e-4 s.
  EXPECT_EQ(plan.h_stable_at, "foot_r");
  EXPECT_EQ(plan.substeps(1e-4), 1);
  std::cout << "plan.h_stable = " << plan.h_stable << " s at " << plan.h_stable_at << ", substeps(1e-4) = "
            << plan.substeps(1e-4) << "\n";
  RecordProperty("h_stable_s", fmt::format("{:.6g}", plan.h_stable));
  RecordProperty("h_stable_at", plan.h_stable_at);
  RecordProperty("substeps_1e-4", plan.substeps(1e-4));
}

// ---------------------------------------------------------------------------------------------------------

class StabilityTest : public ::testing::TestWithParam<eng::Backend> {};

// The piglet muscle with 100x its SDE damping (D_SE = 30) pulling a 10 g body from a stretched start, fully
// driven (direct activation, STIM = 1 from t = 0): the tendon alone is stable (K_SEE,l h^2/m = 0.018), but the
// damping the element measures (dF_MTC/dv_MTC: the SDE in series with the CE's force-velocity slope, ~1.3e3
// N s/m) gives rho = 2 c h/m ~ 25 > 4 at h = 1e-4 s. The element must stop the run with a NumericalError naming
// the body and the muscle; with the set's own D_SE = 0.3 the same run is not refused.
namespace {

/// Runs the piglet muscle (SDE damping D_SE = d_se) from a stretched start on a 10 g body for `steps` steps of
/// 1e-4 s; returns the NumericalError's message ("" if none) and the time it was thrown at.
std::pair<std::string, double> run_tiny_body(eng::Backend backend, double d_se, int steps) {
  mus::EhtmParameters p = mus::load_parameter_set("piglet", mus::ModelKind::ehtm).ehtm;
  p.name = "damped_piglet";
  p.d_se = d_se;
  const double l0 = 1.02 * p.l_see0 + 1.1 * p.l_ce_opt;  // the tendon in tension at t = 0
  const eng::Pose X_WA{eng::Vec3(0.0, 0.0, 1.0), eng::Quat::Identity()};
  const eng::Pose X_WB{eng::Vec3(0.0, 0.0, 1.0 - l0), eng::Quat::Identity()};
  TwoBodies t = two_bodies(backend, 1e-4, eng::Vec3::Zero(), X_WA, X_WB, eng::Motion::dynamic, 0.01, "tiny_bone");
  const LinePlan plan = one_muscle(p, eng::Vec3::Zero(), eng::Vec3::Zero());
  LineDriveSettings s;
  s.activation.model = mus::ActivationModel::direct;  // STIM = level = 1 from t = 0
  std::vector<LineDrive> drive{LineDrive{true, mus::Curve::constant(1.0)}};
  mus::MuscleIntegratorContext ctx;
  MuscleLines lines(plan, t.body, *t.w, drive, s, ctx);
  EXPECT_GT(lines.sample(*t.w)[0].tension, 0.0);
  try {
    for (int i = 0; i < steps; ++i) {
      lines.apply(*t.w);
      t.w->step();
      lines.settle(*t.w);
    }
  } catch (const ped::NumericalError& e) {
    return {e.what(), t.w->time()};
  }
  return {"", -1.0};
}

}  // namespace

TEST_P(StabilityTest, AStronglyDampedMuscleOnATinyBodyIsRefused) {
  const auto [message, t_fail] = run_tiny_body(GetParam(), 30.0, 2000);
  std::cout << "D_SE = 30: refused at t = " << t_fail << " s: " << message << "\n";
  EXPECT_THAT(message, HasSubstr("became unstable"));
  EXPECT_THAT(message, HasSubstr("'tiny_bone'"));
  EXPECT_THAT(message, HasSubstr("damped_piglet"));
  EXPECT_GE(t_fail, 0.0);
  // The control: the same body and muscle with the set's own D_SE = 0.3 is not refused.
  const auto [ok_message, ok_t] = run_tiny_body(GetParam(), 0.3, 2000);
  EXPECT_EQ(ok_message, "") << "at t = " << ok_t << " s";
}

INSTANTIATE_TEST_SUITE_P(Backends, StabilityTest, ::testing::Values(eng::Backend::bullet, eng::Backend::ode),
                         backend_name);

}  // namespace
#endif
