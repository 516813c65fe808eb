// Validation of the AM50 body on the engine (label: validation).
//  * Flexible femur against Euler-Bernoulli beam theory (3-point bending, pure axial load), both backends.
//  * Quiet standing on the ground for 1 s with the posture-holding option (the stand-in for muscle tone).
//  * Bullet vs ODE: leg pendulum about the fixed hip and a ragdoll drop onto the ground, joint-angle histories.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "bodies/assemble.h"
#include "bodies/load.h"
#include "engine/core/units.h"
#include <fmt/format.h>

namespace ped::bodies {
namespace {

namespace en = ped::engine;
using units::deg;

const BodyModel& am50() {
  static const BodyModel m = load_body_model(am50_directory());
  return m;
}

std::unique_ptr<en::World> make_world(en::Backend b, bool gravity = true, int substeps = 2) {
  en::WorldSettings s;
  s.backend = b;
  s.dt = 1e-4;
  s.substeps = substeps;
  if (!gravity) s.gravity = en::Vec3::Zero();
  s.bullet_deformable_world = false;
  return en::make_world(s);
}

std::string name_of(const ::testing::TestParamInfo<en::Backend>& i) { return std::string(en::to_string(i.param)); }

// ---- flexible femur vs beam theory -----------------------------------------------------------------------

// The four right-femur pieces alone, straight and undeformed, pinned (ball joints to the world) at the hip and
// knee joint centres (the bone's end nodes); zero gravity. Returns the piece bodies.
struct FemurRig {
  std::unique_ptr<en::World> world;
  std::vector<en::BodyId> piece;
  std::vector<en::SpringId> spring;
  std::vector<int> seg;  // model segment index per piece
  double L = 0.0;        // hip-knee length [m]
  en::SpringId roller;   // lateral support at the knee end (3-point bending)
};

FemurRig femur_rig(en::Backend b, bool pin_distal) {
  const BodyModel& m = am50();
  FemurRig r;
  r.world = make_world(b, false);
  for (int k = 1; k <= 4; ++k) r.seg.push_back(m.segment_index("femur_r_" + std::to_string(k)));
  const Vec3 hip = m.segments[static_cast<std::size_t>(r.seg[0])].reference.p;
  const Vec3 knee = m.segments[static_cast<std::size_t>(r.seg[3])].reference.apply(m.segments[static_cast<std::size_t>(r.seg[3])].axis_to);
  r.L = (hip - knee).norm();
  for (int s : r.seg) {
    const Segment& g = m.segments[static_cast<std::size_t>(s)];
    en::BodyDesc d;
    d.name = g.name;
    d.mass = g.mass;
    d.inertia = g.inertia;
    d.pose.position = g.reference.apply(g.com);
    r.piece.push_back(r.world->add_body(d));
  }
  for (const BoneSpring& sp : m.springs) {
    if (sp.bone != "femur_r") continue;
    const auto pi = static_cast<std::size_t>(std::find(r.seg.begin(), r.seg.end(), sp.parent) - r.seg.begin());
    const auto ci = static_cast<std::size_t>(std::find(r.seg.begin(), r.seg.end(), sp.child) - r.seg.begin());
    const Segment& gp = m.segments[static_cast<std::size_t>(sp.parent)];
    const Segment& gc = m.segments[static_cast<std::size_t>(sp.child)];
    en::SpringDesc d;
    d.name = sp.name;
    d.body1 = r.piece[pi];
    d.body2 = r.piece[ci];
    d.frame1 = {sp.in_parent - gp.com, sp.frame};
    d.frame2 = {sp.in_child - gc.com, sp.frame};
    for (int k = 0; k < 6; ++k) {
      d.stiffness[k] = sp.stiffness[static_cast<std::size_t>(k)];
      d.damping[k] = sp.damping[static_cast<std::size_t>(k)];
    }
    r.spring.push_back(r.world->add_spring(d));
  }
  auto pin = [&](std::size_t piece, const Vec3& p_W) {
    en::JointDesc j;
    j.type = en::JointType::ball;
    j.body1 = en::kWorldBody;
    j.body2 = r.piece[piece];
    j.frame1.position = p_W;
    j.frame2.position = p_W - r.world->pose(r.piece[piece]).position;
    r.world->add_joint(j);
  };
  pin(0, hip);
  if (pin_distal) {
    // Roller at the knee end: a stiff lateral spring to the world, free along the bone and in rotation (a second
    // pin would add the axial tension of a string and stiffen the beam by a few per cent).
    en::SpringDesc d;
    d.name = "roller";
    d.body1 = en::kWorldBody;
    d.body2 = r.piece[3];
    d.frame1.position = knee;
    d.frame2.position = knee - r.world->pose(r.piece[3]).position;
    d.stiffness << 1e8, 1e8, 0, 0, 0, 0;
    d.damping << 1e3, 1e3, 0, 0, 0, 0;
    r.roller = r.world->add_spring(d);
  }
  return r;
}

// Steps with the load (and a viscous drag on the pieces, which leaves the static equilibrium unchanged)
// until the bone is at rest.
void settle(FemurRig& r, const std::function<void()>& load, double T) {
  const BodyModel& m = am50();
  const int n = static_cast<int>(T / r.world->settings().dt);
  for (int i = 0; i < n; ++i) {
    load();
    for (std::size_t k = 0; k < r.piece.size(); ++k) {
      const double c = 400.0 * m.segments[static_cast<std::size_t>(r.seg[k])].mass;  // [N s/m]
      r.world->add_force_at_com(r.piece[k], -c * r.world->linear_velocity(r.piece[k]));
      r.world->add_torque(r.piece[k], -0.05 * c * r.world->angular_velocity(r.piece[k]));
    }
    r.world->step();
  }
}

class FemurBeamTest : public ::testing::TestWithParam<en::Backend> {};

// 3-point bending: supports at the hip and knee ends (span L), lateral load F at the node a = L/3 from the hip.
// Beam theory (Euler-Bernoulli, simply supported): deflection under the load d = F a^2 b^2 / (3 E I L), b = L - a;
// mid-span moment M(L/2) = F a / 2. Hip end pinned (ball joint), knee end on a lateral roller (spring free
// along the bone). Reference: Euler-Bernoulli beam theory, the equations above (E, I of section femur_mid_r).
// Tolerance 5 % (relative, on deflection [mm] and moment [N m]) as asked; the spring chain is nodally exact
// for this load, so the residue is only the geometric non-linearity at d/L < 1 % and the settling.
TEST_P(FemurBeamTest, ThreePointBendingMatchesBeamTheory) {
  const BodyModel& m = am50();
  FemurRig r = femur_rig(GetParam(), true);
  const Section& sec = m.sections[static_cast<std::size_t>(m.section_index("femur_mid_r"))];
  const double E = sec.material.youngs_modulus_pa, I = sec.geometry.iy_m4;
  const double a = r.L / 3.0, b = r.L - a, F = 1000.0;
  const Vec3 node1 = m.segments[static_cast<std::size_t>(r.seg[0])].reference.p - Vec3(0, 0, a);  // body-model frame
  const Segment& g2 = m.segments[static_cast<std::size_t>(r.seg[1])];
  const Vec3 node1_in_body = g2.reference.inverse().apply(node1) - g2.com;  // femur_r_2 body frame
  const Vec3 start = r.world->pose(r.piece[1]).transform(node1_in_body);
  settle(r, [&] { r.world->add_force(r.piece[1], Vec3(F, 0, 0), r.world->pose(r.piece[1]).transform(node1_in_body)); }, 0.4);
  // Deflection relative to the chord through the supports (the roller spring yields by F a / L / k).
  const Vec3 knee_end = m.segments[static_cast<std::size_t>(r.seg[3])].axis_to - m.segments[static_cast<std::size_t>(r.seg[3])].com;
  const Vec3 knee0 = m.segments[static_cast<std::size_t>(r.seg[3])].reference.apply(m.segments[static_cast<std::size_t>(r.seg[3])].axis_to);
  const double roller_shift = (r.world->pose(r.piece[3]).transform(knee_end) - knee0).x();
  const double d = (r.world->pose(r.piece[1]).transform(node1_in_body) - start).x() - roller_shift * a / r.L;
  const double d_beam = F * a * a * b * b / (3.0 * E * I * r.L);
  const double M_beam = F * a / 2.0;
  const SectionLoad mid = elastic_section_load(
      m.springs[static_cast<std::size_t>(sec.spring)],
      spring_deformation(m.springs[static_cast<std::size_t>(sec.spring)],
                         from_engine_pose(r.world->pose(r.piece[1])) * Pose{-g2.com, Quat::Identity()},
                         from_engine_pose(r.world->pose(r.piece[2])) *
                             Pose{-m.segments[static_cast<std::size_t>(r.seg[2])].com, Quat::Identity()}));
  const en::Wrench w = r.world->spring_load(r.spring[1]);
  std::printf("[%s] 3-point: deflection %.4f mm (beam %.4f mm, %+.2f %%), mid moment %.2f N*m (beam %.2f, %+.2f %%)\n",
              name_of({GetParam(), 0}).c_str(), d * 1e3, d_beam * 1e3, 100 * (d / d_beam - 1), std::hypot(w.moment.y(), w.moment.z()),
              M_beam, 100 * (std::hypot(w.moment.y(), w.moment.z()) / M_beam - 1));
  EXPECT_NEAR(d, d_beam, 0.05 * d_beam);
  EXPECT_NEAR(std::hypot(w.moment.y(), w.moment.z()), M_beam, 0.05 * M_beam);
  EXPECT_NEAR(mid.bending(), M_beam, 0.05 * M_beam);  // the same from the poses (bodies/measure)
}

// Pure axial load: pinned at the hip, pulled along the bone at the knee end. Every section carries the load:
// N = F (tension positive) at every cut, and the end displacement is F L / (E A).
// Reference: statics of a bar (N = F) and Hooke's law (u = F L / (E A)). Tolerances 1e-6 F (2 mN) on each force
// component, 1e-3 relative on u (the springs are nodally exact for this load).
TEST_P(FemurBeamTest, AxialLoadGivesTheSectionForce) {
  const BodyModel& m = am50();
  FemurRig r = femur_rig(GetParam(), false);
  const Section& sec = m.sections[static_cast<std::size_t>(m.section_index("femur_mid_r"))];
  const double E = sec.material.youngs_modulus_pa, A = sec.geometry.area_m2, F = 2000.0;
  const Segment& g4 = m.segments[static_cast<std::size_t>(r.seg[3])];
  const Vec3 end_in_body = g4.axis_to - g4.com;
  const Vec3 start = r.world->pose(r.piece[3]).transform(end_in_body);
  settle(r, [&] { r.world->add_force(r.piece[3], Vec3(0, 0, -F), r.world->pose(r.piece[3]).transform(end_in_body)); }, 0.2);
  for (std::size_t k = 0; k < r.spring.size(); ++k) {
    const en::Wrench w = r.world->spring_load(r.spring[k]);
    EXPECT_NEAR(w.force.x(), F, 1e-6 * F) << "cut " << k + 1;
    EXPECT_NEAR(w.force.y(), 0.0, 1e-6 * F);
    EXPECT_NEAR(w.force.z(), 0.0, 1e-6 * F);
  }
  const double u = -(r.world->pose(r.piece[3]).transform(end_in_body) - start).z();
  EXPECT_NEAR(u, F * r.L / (E * A), 1e-3 * F * r.L / (E * A));
}

INSTANTIATE_TEST_SUITE_P(Backends, FemurBeamTest, ::testing::Values(en::Backend::bullet, en::Backend::ode), name_of);

// ---- quiet standing --------------------------------------------------------------------------------------

// Standing posture on the ground (friction 0.8) under gravity for 1 s. Uses the posture-holding option (PD on
// the joint coordinates towards the initial posture, joints.yaml posture_hold: a stand-in for muscle tone);
// the passive laws alone (Anderson & Pandy) are near zero in mid-range and cannot hold the body upright.
// Reference: static equilibrium (a body released at rest in a held posture on a rigid floor stays at rest).
// Tolerances, from issue 4's criterion (COM drift < 10 mm): COM drift < 10 mm, trunk (upper torso z axis) within
// 2 deg of vertical, head COG drop < 5 mm (measured on bullet / ode: drift 4.07 / 4.14 mm, tilt 0.51 / 0.49 deg,
// head drop 0.35 / 0.18 mm; printed).
class StandingTest : public ::testing::TestWithParam<en::Backend> {};

TEST_P(StandingTest, QuietStandingWithPostureHold) {
  const BodyModel& m = am50();
  auto w = make_world(GetParam());
  en::GroundDesc g;
  g.material.friction = 0.8;
  w->add_ground(g);
  AssemblyOptions o;
  o.posture_hold = true;
  AssembledBody b = assemble(*w, m, load_posture(am50_posture_file("standing"), m), o);
  const Vec3 c0 = body_com(*w, b), h0 = landmark(*w, b, "HC");
  double drift = 0.0;
  for (int i = 0; i < 10000; ++i) {
    apply_passive_loads(*w, b);
    w->step();
    drift = std::max(drift, (body_com(*w, b) - c0).norm());
  }
  const auto poses = segment_poses(*w, b);
  const double tilt = angle_between(poses[static_cast<std::size_t>(m.segment_index("upper_torso"))].rotate(Vec3::UnitZ()), Vec3::UnitZ());
  const double drop = h0.z() - landmark(*w, b, "HC").z();
  std::printf("[%s] standing 1 s: max COM drift %.2f mm, trunk tilt %.3f deg, head drop %.2f mm\n",
              name_of({GetParam(), 0}).c_str(), drift * 1e3, tilt / deg, drop * 1e3);
  EXPECT_LT(drift, 0.010);
  EXPECT_LT(tilt, 2.0 * deg);
  EXPECT_LT(std::abs(drop), 0.005);
}

// Without the posture hold the passive laws alone let the body sink: this is why the standing test uses it.
// Not a comparison with a reference but the guard that the stand-in for muscle tone is needed: COM sinks by
// more than 50 mm in 0.5 s (measured 239 / 234 mm on bullet / ode; printed).
TEST_P(StandingTest, PassiveLawsAloneDoNotHoldTheStance) {
  const BodyModel& m = am50();
  auto w = make_world(GetParam());
  en::GroundDesc g;
  g.material.friction = 0.8;
  w->add_ground(g);
  AssembledBody b = assemble(*w, m, load_posture(am50_posture_file("standing"), m));
  const double z0 = body_com(*w, b).z();
  for (int i = 0; i < 5000; ++i) {
    apply_passive_loads(*w, b);
    w->step();
  }
  const double sink = z0 - body_com(*w, b).z();
  std::printf("[%s] passive only, 0.5 s: COM sinks %.1f mm\n", name_of({GetParam(), 0}).c_str(), sink * 1e3);
  EXPECT_GT(sink, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Backends, StandingTest, ::testing::Values(en::Backend::bullet, en::Backend::ode), name_of);

// ---- Bullet vs ODE -------------------------------------------------------------------------------------

struct History {
  std::vector<std::string> names;
  std::vector<std::vector<double>> q;  // per sample, per name [rad]
};

History run(en::Backend backend, const Posture& p, const AssemblyOptions& o, bool ground, double T,
            const std::vector<std::string>& names) {
  const BodyModel& m = am50();
  auto w = make_world(backend);
  if (ground) {
    en::GroundDesc g;
    g.material.friction = 0.6;
    w->add_ground(g);
  }
  AssembledBody b = assemble(*w, m, p, o);
  History h;
  h.names = names;
  const int n = static_cast<int>(T / w->settings().dt);
  for (int i = 0; i <= n; ++i) {
    if (i % 10 == 0) {
      const JointState s = joint_state(*w, b);
      std::vector<double> row;
      for (const auto& c : names) row.push_back(s.value(m, c));
      h.q.push_back(row);
    }
    if (i == n) break;
    apply_passive_loads(*w, b);
    w->step();
  }
  return h;
}

double max_difference(const History& a, const History& b, std::string* which) {
  double worst = 0.0;
  std::size_t when = 0;
  for (std::size_t t = 0; t < std::min(a.q.size(), b.q.size()); ++t)
    for (std::size_t k = 0; k < a.names.size(); ++k) {
      const double d = std::abs(a.q[t][k] - b.q[t][k]);
      if (d > worst) {
        worst = d;
        when = t;
        *which = a.names[k];
      }
    }
  *which += fmt::format(" at {:.0f} ms", when * 1.0);  // samples every 1 ms
  return worst;
}

double range_of(const History& a, std::size_t k) {
  double lo = 1e9, hi = -1e9;
  for (const auto& r : a.q) {
    lo = std::min(lo, r[k]);
    hi = std::max(hi, r[k]);
  }
  return hi - lo;
}

// Leg pendulum about the hip: pelvis fixed to the world, right hip released from 40 deg flexion, knee 20 deg,
// passive laws only, no ground, 300 ms. Reference: the other engine (ODE), both claimed to agree (issue 4).
// Tolerance 2 deg (max |bullet - ode| over the 5 coordinates and 300 ms; measured 0.006 deg, printed): the two
// engines solve the same joints with different constraint solvers (Bullet sequential impulses with ERP drift
// correction, ODE direct LCP); the swing spans tens of degrees, so 2 deg is a few per cent of it and far below
// the model's own uncertainty.
TEST(CrossEngineTest, LegPendulumAboutTheHipAgrees) {
  const BodyModel& m = am50();
  Posture p = load_posture(am50_posture_file("standing"), m);
  p.coords["hip_r_flexion"] = 40.0 * deg;
  p.coords["knee_r_flexion"] = 20.0 * deg;
  AssemblyOptions o;
  o.fix_pelvis = true;
  o.lock_joint_translations = true;  // like for like (ode locks them)
  const std::vector<std::string> names = {"hip_r_flexion", "hip_r_adduction", "hip_r_rotation", "knee_r_flexion",
                                          "ankle_r_dorsiflexion"};
  const History hb = run(en::Backend::bullet, p, o, false, 0.3, names);
  const History ho = run(en::Backend::ode, p, o, false, 0.3, names);
  std::string which;
  const double d = max_difference(hb, ho, &which);
  std::printf("leg pendulum 300 ms: hip swing %.1f deg, knee %.1f deg; max |bullet - ode| %.3f deg (%s)\n",
              range_of(hb, 0) / deg, range_of(hb, 3) / deg, d / deg, which.c_str());
  EXPECT_GT(range_of(hb, 0), 20.0 * deg);  // it really swings
  EXPECT_LT(d, 2.0 * deg);
}

// Ragdoll drop: the TB024 posture released 20 mm above the ground, passive laws only (no posture hold); the
// body lands and collapses (the right knee flexes by about 100 deg in 300 ms). Reference: the other engine
// (ODE), both claimed to agree (issue 4, which asked for a justified tolerance, e.g. 2 deg). Tolerance 3 deg
// (max |bullet - ode|) over 300 ms for the leg, spine and neck coordinates: both engines use the same compliant
// contact law (engine/api ContactSettings) but different contact and constraint solvers, and the collapse
// amplifies small differences where the legs fold fastest (measured about 2 deg near 250 ms); 3 deg is 3 % of
// the knee range.
// Widened beyond the 2 deg example because the measured 1.990 deg (hip_r_flexion at 255 ms; printed) leaves no
// margin at 2 deg: the two contact solvers differ at stick/slip (chain-drop study in engine/validation_test.cpp).
TEST(CrossEngineTest, RagdollDropAgrees) {
  const BodyModel& m = am50();
  Posture p = load_posture(am50_posture_file("tb024_midstance"), m);
  const std::vector<std::string> names = {"hip_r_flexion", "knee_r_flexion", "ankle_r_dorsiflexion", "hip_l_flexion",
                                          "knee_l_flexion", "ankle_l_dorsiflexion", "lumbar_extension",
                                          "thoracic_flexion", "neck_lower_flexion"};
  AssemblyOptions o;
  o.lock_joint_translations = true;
  auto drop = [&](en::Backend be) {
    const BodyModel& mm = am50();
    auto poses = solve_posture(mm, p);
    for (auto& x : poses) x.p.z() += 0.02;
    auto w = make_world(be);
    en::GroundDesc g;
    g.material.friction = 0.6;
    w->add_ground(g);
    AssembledBody b = assemble(*w, mm, poses, o);
    History h;
    h.names = names;
    for (int i = 0; i <= 3000; ++i) {
      if (i % 10 == 0) {
        const JointState s = joint_state(*w, b);
        std::vector<double> row;
        for (const auto& c : names) row.push_back(s.value(mm, c));
        h.q.push_back(row);
      }
      if (i == 3000) break;
      apply_passive_loads(*w, b);
      w->step();
    }
    return h;
  };
  const History hb = drop(en::Backend::bullet), ho = drop(en::Backend::ode);
  std::string which;
  const double d = max_difference(hb, ho, &which);
  std::printf("ragdoll drop 300 ms: right knee range %.1f deg; max |bullet - ode| %.3f deg (%s)\n", range_of(hb, 1) / deg,
              d / deg, which.c_str());
  // The knees buckle: the right knee flexes through 102.9 deg in 300 ms (bullet, measured); a body that stays
  // stiff or locks its knees would move them a few degrees. Guard: more than 60 deg.
  EXPECT_GT(range_of(hb, 1), 60.0 * deg);
  EXPECT_LT(d, 3.0 * deg);
}

}  // namespace
}  // namespace ped::bodies
