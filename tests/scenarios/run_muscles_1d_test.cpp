// The active 1D muscles (muscles.representation: 1d) in whole runs (validation tier):
// - gait swing (scenarios/gait-swing.yaml, paper 26-0163 "Gait cycle", Figures 8-10: hip fixed, the right leg's
//   eight Table 2 muscles active, 500 ms) on ode and on bullet, rigid body: normal termination, energy audit
//   residual <= 0.05 (the bound; measured 0.0088 ode, 0.0211 bullet), the swing reaches the paper's
//   177 deg, 20 muscles of which the 8 of Table 2 active, each at its Table 2 level (see kLevelTolerance) and the
//   12 passive ones at the resting activity q0 = 0.005 (muscles.yaml active_model.activation);
// - the engine agreement of the swing (the knee flexion history, ode against bullet; tolerances below);
// - the FCR 20 km/h impact with the 1D muscles (scenarios/paper-fcr-20kmh.yaml) on ode (rigid) and on bullet with
//   the soft leg volumes (the file's 8/2 mesh, the full 300 ms: about 15 s): normal termination; HIC15, head impact
//   time and the muscle peaks are recorded, not asserted (no independent reference for the active impact).
//   Measured: ode rigid HIC15 165.2, head impact 231.4 ms (passive 181.4, 229.9 ms); bullet soft HIC15 273.9,
//   head impact 219.1 ms (passive, the regression reference: 258.5, 215.2 ms);
// - the patella at 20 km/h with the 1D muscles (the paper: the 1D routing points pull the patella out of the joint
//   at impact). Our patella is a hinge on the femur and cannot leave the joint; the test records what it does
//   instead (its turn relative to the tibia, the patellar ligament tension, the quadriceps forces) against the
//   same run with passive muscles, and asserts only what the hinge requires (finite, within its range).
// Measured numbers (release build, 2 cores) are in the comments at each tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "bodies/assemble.h"
#include "engine/core/output.h"
#include "scenarios/run.h"
#include "scenarios/sim.h"
#include "tests/scenarios/sim_fixture.h"

using namespace ped::scenarios;

namespace {

const std::vector<std::string> kOdeRigid{"simulation.backend=ode", "body.soft_muscles=false"};
const std::vector<std::string> kBulletRigid{"simulation.backend=bullet", "body.soft_muscles=false"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

RunResult run_file(const std::string& file, const std::vector<std::string>& set) {
  RunOptions opt;
  opt.report = false;
  return run_scenario(load_scenario(std::string(PED_SOURCE_DIR) + "/scenarios/" + file, set), nullptr, opt);
}

RunResult gait_swing(const std::string& backend) {
  return run_file("gait-swing.yaml", backend == "ode" ? kOdeRigid : kBulletRigid);
}

/// Table 2 of paper 26-0163 ("Muscle activation levels - Swing phase"), the right leg's active muscles of
/// gait-swing.yaml. Written here, not read from data/muscles/activations/paper_table2_swing.yaml, so that the
/// test checks the data file too.
const std::map<std::string, double> kTable2{{"semitendinosus_r", 0.5},         {"biceps_femoris_long_head_r", 0.2},
                                            {"rectus_femoris_r", 0.3},         {"vastus_medialis_r", 0.3},
                                            {"gastrocnemius_medialis_r", 0.3}, {"gastrocnemius_lateralis_r", 0.3},
                                            {"tibialis_anterior_r", 0.6},      {"soleus_r", 0.1}};
constexpr double kQ0 = 0.005;  ///< Hatze resting activity (muscles.yaml active_model.activation.q0) [-]

// Activity against the level. The element derives STIM every step from the level at the current CE length
// (stimulation_for_activation), so the *steady* activity is the level; but the Hatze γ follows STIM at the rate
// m = 11.3 1/s (τ = 88 ms, from γ = 0 at t = 0: 1 - e^{-m·0.5 s} = 99.6 % of STIM at 500 ms), and q = f(ρ(l_CE)·γ)
// follows the CE length at once. While a CE keeps shortening, STIM rises and γ lags it by about
// (d ln STIM/dt)/m, which q = ((ργ)^3 + q0)/(1 + (ργ)^3) triples: the quadriceps, whose CEs shorten through the
// whole swing as the knee extends (rectus femoris l_CE 0.093 -> 0.068 m over 100-500 ms, d ln STIM/dt ≈ 1.4 1/s
// near the end), stay below their level: measured peak activity / level - 1, ode | bullet: rectus femoris
// -17.3 % | -15.7 %, vastus medialis -21.5 % | -18.3 %, soleus -1.3 % | -13.8 %. A CE that lengthens overshoots
// for the same reason (ρ rises before γ falls): biceps femoris +6.0 % | +3.9 %, gastrocnemius medialis
// +5.7 % | -1.8 %, lateralis +6.3 % | -0.7 %. Muscles whose CE length settles reach the level: semitendinosus
// +0.9 % | +1.2 %, tibialis anterior +0.7 % | +2.4 %. Bounds: -25 % (the lag, largest measured -21.5 %) and
// +10 % (the overshoot, largest measured +6.3 %). The upper bound also catches a level fed as STIM without the
// steady-state inverse: STIM 0.3 alone gives q ≈ 0.9 (the data file's comment).
constexpr double kLagBelow = 0.25, kOvershootAbove = 0.10;

const std::vector<double>& series(const RunResult& r, const std::string& name) {
  const auto it = r.traces.series.find(name);
  if (it == r.traces.series.end()) throw std::runtime_error("no trace '" + name + "' in the run's result");
  return it->second;
}

struct Difference {
  double rms = 0.0, max = 0.0, t_max = 0.0;
};

/// RMS and largest |a - b| over the samples with t0 <= t <= t1.
Difference difference(const std::vector<double>& t, const std::vector<double>& a, const std::vector<double>& b,
                      double t0, double t1) {
  Difference d;
  double s2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 - 1e-9 || t[i] > t1 + 1e-9) continue;
    const double e = a[i] - b[i];
    s2 += e * e;
    ++n;
    if (std::abs(e) > d.max) d.max = std::abs(e), d.t_max = t[i];
  }
  d.rms = n ? std::sqrt(s2 / n) : std::numeric_limits<double>::quiet_NaN();
  return d;
}

void print_muscles(const MuscleFacts& m) {
  for (const auto& x : m.muscles)
    std::printf("  %-28s %-7s F_MTC max %8.1f N  q max %.4f  STIM max %.4f\n", x.name.c_str(),
                x.active ? "active" : "passive", x.f_mtc_max_N, x.activation_max, x.stim_max);
}

const MuscleFacts::Muscle& muscle(const RunResult& r, const std::string& name) {
  for (const auto& m : r.muscles->muscles)
    if (m.name == name) return m;
  throw std::runtime_error("no muscle '" + name + "' in the run's result");
}

}  // namespace

// ---- a. gait swing on each engine ----------------------------------------------------------------------------

class GaitSwing1d : public ::testing::TestWithParam<std::string> {};

TEST_P(GaitSwing1d, ReachesTheSwingWithTheTable2Activations) {
  const RunResult r = gait_swing(GetParam());
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.status, ped::output::kNormal);
  EXPECT_EQ(r.run.backend, GetParam());
  EXPECT_EQ(r.run.muscles, "1d");
  EXPECT_EQ(r.run.steps, 5000);
  // The bound on the energy audit residual (measured 0.0088 ode, 0.0211 bullet).
  EXPECT_LE(r.energy.error_max, 0.05) << r.energy.note;

  ASSERT_TRUE(r.swing.has_value());
  ASSERT_TRUE(r.swing->time_to_177_s.has_value()) << "the knee never reached 177 deg (max "
                                                  << r.swing->knee_included_max_deg << " deg)";
  EXPECT_GT(*r.swing->time_to_177_s, 0.0);
  EXPECT_LE(*r.swing->time_to_177_s, 0.5);
  EXPECT_GE(r.swing->knee_included_max_deg, 177.0);
  EXPECT_LE(r.swing->knee_included_max_deg, 180.0 + 5.0);  // the knee's hyperextension limit is 5 deg
  std::printf("%s: %.2f s wall, energy error max %.4f, time to 177 deg %.4f s, knee max %.2f deg, hip max %.2f deg\n",
              GetParam().c_str(), r.run.wall_time_s, r.energy.error_max, *r.swing->time_to_177_s,
              r.swing->knee_included_max_deg, r.swing->hip_included_max_deg);

  ASSERT_TRUE(r.muscles.has_value());
  const auto& ms = r.muscles->muscles;
  EXPECT_EQ(ms.size(), 20u);  // 10 library muscles per leg
  EXPECT_EQ(std::count_if(ms.begin(), ms.end(), [](const auto& m) { return m.active; }), 8);
  EXPECT_EQ(r.muscles->activation_dynamics, "hatze");
  for (const auto& m : ms) {
    const auto level = kTable2.find(m.name);
    EXPECT_EQ(m.active, level != kTable2.end()) << m.name;
    EXPECT_TRUE(std::isfinite(m.f_mtc_max_N) && m.f_mtc_max_N >= 0.0) << m.name;
    if (level == kTable2.end()) {
      // Passive: STIM 0 at every step, so γ stays 0 and q = q0 exactly.
      EXPECT_DOUBLE_EQ(m.stim_max, 0.0) << m.name;
      EXPECT_NEAR(m.activation_max, kQ0, 1e-12) << m.name;
      continue;
    }
    const double rel = m.activation_max / level->second - 1.0;
    EXPECT_GE(rel, -kLagBelow) << m.name << ": peak activity " << m.activation_max << " for the level " << level->second;
    EXPECT_LE(rel, kOvershootAbove) << m.name << ": peak activity " << m.activation_max << " for the level "
                                    << level->second;
    EXPECT_GT(m.stim_max, 0.0) << m.name;
    EXPECT_LT(m.stim_max, 1.0) << m.name << ": STIM saturated, the level is out of the dynamics' reach";
    RecordProperty(m.name + "_activation_rel", std::to_string(rel));
  }
  print_muscles(*r.muscles);
  RecordProperty("energy_error_max", std::to_string(r.energy.error_max));
  RecordProperty("time_to_177_s", std::to_string(*r.swing->time_to_177_s));
  RecordProperty("knee_included_max_deg", std::to_string(r.swing->knee_included_max_deg));
  RecordProperty("hip_included_max_deg", std::to_string(r.swing->hip_included_max_deg));
}
INSTANTIATE_TEST_SUITE_P(Engines, GaitSwing1d, ::testing::Values("ode", "bullet"));

// ---- b. engine agreement of the swing ------------------------------------------------------------------------

// The knee flexion (joint coordinate, deg) of ode against bullet at the same 1 kHz samples. The engines differ by
// design at the knee: on ode its translations (shear, axial play) are locked, on bullet they move (bodies/assemble.h
// AssemblyOptions::lock_joint_translations), and their joint solvers differ (ode's LCP on the locked joints,
// bullet's compliant six-dof constraint). The swing starts with the quadriceps' PEE stretched (at t = 0 rectus
// femoris, the three vasti pull 3.0 + 1.7 + 3.4 + 1.6 kN passively at q0, gait-start posture), which snaps the knee
// to its extension stop within 36-50 ms; on bullet part of that pull first moves the tibia along the free knee
// translations, so the extension lags: the time to 177 deg is 36.5 ms on ode, 50.0 ms on bullet. Measured:
//   0-100 ms   RMS 13.7 deg, max 25.7 deg at 36 ms (ode at its extension stop, -5 deg, while bullet is still at
//              about 21 deg flexion, 13.5 ms before its own stop; the knee extends at up to 4.4 deg/ms there)
//   0-500 ms   RMS  7.7 deg, max 25.7 deg (the same instant)
//   300-500 ms RMS  1.8 deg, max 3.5 deg (the slow extension under the muscles and gravity, after the rebound)
// Tolerances: the fast phase bounded by that lag (max 30 deg: the flexion bullet has left when ode reaches its stop,
// with 4 deg margin; RMS 16 deg over 0-100 ms, RMS 10 deg over 0-500 ms, each about 20-30 % above the measurement);
// the late phase, where the knee translations no longer matter, much tighter (RMS 3 deg, max 5 deg); the times to
// 177 deg within 20 ms of each other (measured 13.5 ms).
TEST(GaitSwing1dEngines, KneeFlexionHistoriesAgree) {
  const RunResult o = gait_swing("ode"), b = gait_swing("bullet");
  ASSERT_TRUE(o.ok() && b.ok()) << o.reason << b.reason;
  ASSERT_EQ(o.traces.t_s.size(), b.traces.t_s.size());
  ASSERT_EQ(o.traces.t_s.size(), 501u);
  const auto& t = o.traces.t_s;
  const auto &ko = series(o, "knee_r_flexion"), &kb = series(b, "knee_r_flexion");
  ASSERT_EQ(ko.size(), t.size());
  ASSERT_EQ(kb.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) ASSERT_NEAR(b.traces.t_s[i], t[i], 1e-9);

  const Difference d100 = difference(t, ko, kb, 0.0, 0.1), d500 = difference(t, ko, kb, 0.0, 0.5),
                   late = difference(t, ko, kb, 0.3, 0.5);
  double rate_max = 0.0;  // the fastest knee extension on bullet [deg/ms]
  for (std::size_t i = 1; i < t.size(); ++i) rate_max = std::max(rate_max, std::abs(kb[i] - kb[i - 1]) / ((t[i] - t[i - 1]) * 1e3));
  std::printf("knee flexion ode - bullet: 0-100 ms RMS %.2f max %.2f deg (at %.3f s); 0-500 ms RMS %.2f max %.2f deg; "
              "300-500 ms RMS %.2f max %.2f deg; bullet's fastest knee rate %.2f deg/ms\n",
              d100.rms, d100.max, d100.t_max, d500.rms, d500.max, late.rms, late.max, rate_max);
  EXPECT_LE(d100.rms, 16.0);
  EXPECT_LE(d100.max, 30.0);
  EXPECT_LE(d500.rms, 10.0);
  EXPECT_LE(d500.max, 30.0);
  EXPECT_LE(late.rms, 3.0);
  EXPECT_LE(late.max, 5.0);

  ASSERT_TRUE(o.swing && o.swing->time_to_177_s && b.swing && b.swing->time_to_177_s);
  const double dt177 = *b.swing->time_to_177_s - *o.swing->time_to_177_s;
  std::printf("time to 177 deg: ode %.4f s, bullet %.4f s (paper, EHTM: 0.223 s)\n", *o.swing->time_to_177_s,
              *b.swing->time_to_177_s);
  EXPECT_LE(std::abs(dt177), 0.020);
  RecordProperty("knee_rms_0_100ms_deg", std::to_string(d100.rms));
  RecordProperty("knee_max_0_100ms_deg", std::to_string(d100.max));
  RecordProperty("knee_rms_0_500ms_deg", std::to_string(d500.rms));
  RecordProperty("knee_max_0_500ms_deg", std::to_string(d500.max));
  RecordProperty("knee_rms_300_500ms_deg", std::to_string(late.rms));
  RecordProperty("knee_max_300_500ms_deg", std::to_string(late.max));
  RecordProperty("time_to_177_ode_s", std::to_string(*o.swing->time_to_177_s));
  RecordProperty("time_to_177_bullet_s", std::to_string(*b.swing->time_to_177_s));
}

// ---- c. FCR 20 km/h with the 1D muscles ----------------------------------------------------------------------

struct FcrCase {
  std::string name;
  std::vector<std::string> set;
};
void PrintTo(const FcrCase& c, std::ostream* os) { *os << c.name; }

class Fcr20Kmh1d : public ::testing::TestWithParam<FcrCase> {};

TEST_P(Fcr20Kmh1d, TerminatesNormally) {
  const RunResult r = run_file("paper-fcr-20kmh.yaml", with({"muscles.representation=1d"}, GetParam().set));
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.status, ped::output::kNormal);
  EXPECT_EQ(r.run.muscles, "1d");
  EXPECT_NEAR(r.run.simulated_time_s, 0.3, 1e-9);
  ASSERT_TRUE(r.muscles.has_value());
  EXPECT_EQ(r.muscles->muscles.size(), 20u);
  for (const auto& m : r.muscles->muscles) EXPECT_TRUE(std::isfinite(m.f_mtc_max_N)) << m.name;
  ASSERT_TRUE(r.head && r.vehicle);
  const double hic = r.head->assessment.hic15.value;
  EXPECT_TRUE(std::isfinite(hic));
  std::printf("%s: %.1f s wall, HIC15 %.1f, head impact %s s (%s), energy error max %.4f, CE work %.2f J, world "
              "steps per dt %d\n",
              GetParam().name.c_str(), r.run.wall_time_s, hic,
              r.vehicle->head_impact_time_s ? std::to_string(*r.vehicle->head_impact_time_s).c_str() : "none",
              r.vehicle->head_impact_zone.c_str(), r.energy.error_max, r.muscles->ce_work_J, r.muscles->substeps);
  print_muscles(*r.muscles);
  RecordProperty("hic15", std::to_string(hic));
  if (r.vehicle->head_impact_time_s) RecordProperty("head_impact_time_s", std::to_string(*r.vehicle->head_impact_time_s));
  RecordProperty("wall_time_s", std::to_string(r.run.wall_time_s));
  for (const auto& m : r.muscles->muscles) RecordProperty(m.name + "_F_MTC_max_N", std::to_string(m.f_mtc_max_N));
}
INSTANTIATE_TEST_SUITE_P(Engines, Fcr20Kmh1d,
                         ::testing::Values(FcrCase{"ode_rigid", kOdeRigid},
                                           // The file's default: the soft leg volumes (8/2 mesh) on bullet, 300 ms.
                                           FcrCase{"bullet_soft", {}}),
                         [](const auto& p) { return p.param.name; });

// ---- d. the patella at 20 km/h -------------------------------------------------------------------------------

namespace {

/// A run of `set` with the right patellar ligament's tension T = k (L - L0) + c dL/dt at every step (the Ligaments
/// element's own law, evaluated by the Sim's controller hook at the state the element applies it from).
struct PatellaRun {
  RunResult r;
  std::vector<double> t, tension;
};

PatellaRun patella_run(const std::vector<std::string>& set) {
  const Scenario s = load_scenario(std::string(PED_SOURCE_DIR) + "/scenarios/paper-fcr-20kmh.yaml", set);
  const std::unique_ptr<Sim> sim = build_sim(s, PED_DATA_DIR, test::quiet_log());
  const auto& links = sim->body.model.links;
  const auto it = std::find_if(links.begin(), links.end(), [](const auto& l) { return l.name == "patellar_ligament_r"; });
  if (it == links.end()) throw std::runtime_error("no patellar_ligament_r in the body model");
  const ped::bodies::LinkSpring link = *it;
  std::vector<double> t, tension;
  sim->controller = [&, link](const ped::engine::World& w, const ped::bodies::AssembledBody& body, Controls&) {
    const auto st = ped::bodies::link_state(w, body, link);
    t.push_back(w.time());
    tension.push_back(link.stiffness * (st.length - link.rest_length) + link.damping * st.rate);
  };
  RunOptions opt;
  opt.report = false;
  PatellaRun out;
  out.r = run_sim(*sim, nullptr, opt, test::quiet_log());
  out.t = std::move(t);
  out.tension = std::move(tension);
  return out;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  double t_lo = 0.0, t_hi = 0.0;
  void add(double t, double v) {
    if (v < lo) lo = v, t_lo = t;
    if (v > hi) hi = v, t_hi = t;
  }
};

}  // namespace

// The patella of the struck (right) knee over the impact, ode rigid, 1D muscles against passive. Asserted: every
// sample finite and the patella within its hinge range [-10, 130] deg (joints.yaml patellofemoral). Recorded: the
// patella's turn relative to the tibia (patellofemoral_r_flexion - knee_r_flexion; both turn about the same
// femoral condyle axis), the patellar ligament tension and the quadriceps' peak forces. Measured (1d | passive):
// patellofemoral flexion -3.1..22.1 | -5.0..46.5 deg; patella - knee -0.4..5.1 | -0.3..5.8 deg over 5-100 ms
// (first contact at 5 ms); ligament tension -58..183 | -87..74 N over 5-100 ms; quadriceps F_MTC peaks rectus
// femoris 650 N, vastus medialis 610 N, lateralis 38 N, intermedius 22 N. Both start at patella - knee = -15 deg:
// tb024_midstance sets the knee at 15 deg flexion and leaves the patella at 0, so the ligament starts stretched
// (3.1 kN at t = 0, -0.4 kN at 1.2 ms as it snaps back), before the vehicle arrives.
TEST(Fcr20Kmh1dPatella, StaysInItsHingeAndIsRecorded) {
  PatellaRun one_d = patella_run(with({"muscles.representation=1d"}, kOdeRigid)), passive = patella_run(kOdeRigid);
  for (const PatellaRun* p : {&one_d, &passive}) {
    const RunResult& r = p->r;
    const char* tag = p == &one_d ? "1d" : "passive";
    ASSERT_TRUE(r.ok()) << tag << ": " << r.reason;
    const auto& t = r.traces.t_s;
    const auto &pf = series(r, "patellofemoral_r_flexion"), &kf = series(r, "knee_r_flexion");
    ASSERT_EQ(pf.size(), t.size());
    Range patella, relative, relative_impact, tension, tension_impact;
    for (std::size_t i = 0; i < t.size(); ++i) {
      ASSERT_TRUE(std::isfinite(pf[i]) && std::isfinite(kf[i])) << tag << " at t = " << t[i];
      EXPECT_GE(pf[i], -10.0) << tag << " at t = " << t[i];
      EXPECT_LE(pf[i], 130.0) << tag << " at t = " << t[i];
      patella.add(t[i], pf[i]);
      relative.add(t[i], pf[i] - kf[i]);
      if (t[i] >= 0.005 && t[i] <= 0.1) relative_impact.add(t[i], pf[i] - kf[i]);  // first contact to 100 ms
    }
    ASSERT_FALSE(p->tension.empty());
    for (std::size_t i = 0; i < p->t.size(); ++i) {
      ASSERT_TRUE(std::isfinite(p->tension[i])) << tag << " at t = " << p->t[i];
      tension.add(p->t[i], p->tension[i]);
      if (p->t[i] >= 0.005 && p->t[i] <= 0.1) tension_impact.add(p->t[i], p->tension[i]);
    }
    std::printf("%s: patellofemoral flexion [%.2f (%.4f s), %.2f (%.4f s)] deg; patella - knee flexion at t=0 %.2f, "
                "over the run [%.2f (%.4f s), %.2f (%.4f s)], 5-100 ms [%.2f, %.2f] deg; patellar ligament tension at "
                "t=0 %.1f N, over the run [%.1f (%.4f s), %.1f (%.4f s)], 5-100 ms [%.1f, %.1f] N; HIC15 %.1f\n",
                tag, patella.lo, patella.t_lo, patella.hi, patella.t_hi, pf[0] - kf[0], relative.lo, relative.t_lo,
                relative.hi, relative.t_hi, relative_impact.lo, relative_impact.hi, p->tension.front(), tension.lo,
                tension.t_lo, tension.hi, tension.t_hi, tension_impact.lo, tension_impact.hi,
                r.head ? r.head->assessment.hic15.value : 0.0);
    const std::string k = std::string(tag) + "_";
    RecordProperty(k + "patellofemoral_min_deg", std::to_string(patella.lo));
    RecordProperty(k + "patellofemoral_max_deg", std::to_string(patella.hi));
    RecordProperty(k + "patella_minus_knee_t0_deg", std::to_string(pf[0] - kf[0]));
    RecordProperty(k + "patella_minus_knee_min_5_100ms_deg", std::to_string(relative_impact.lo));
    RecordProperty(k + "patella_minus_knee_max_5_100ms_deg", std::to_string(relative_impact.hi));
    RecordProperty(k + "ligament_tension_t0_N", std::to_string(p->tension.front()));
    RecordProperty(k + "ligament_tension_max_N", std::to_string(tension.hi));
    RecordProperty(k + "ligament_tension_min_N", std::to_string(tension.lo));
    RecordProperty(k + "ligament_tension_max_5_100ms_N", std::to_string(tension_impact.hi));
  }
  ASSERT_TRUE(one_d.r.muscles.has_value());
  EXPECT_FALSE(passive.r.muscles.has_value());
  double quad = 0.0;
  for (const char* q : {"rectus_femoris_r", "vastus_medialis_r", "vastus_lateralis_r", "vastus_intermedius_r"}) {
    const auto& m = muscle(one_d.r, q);
    std::printf("1d: %-22s F_MTC max %.1f N, q max %.4f\n", q, m.f_mtc_max_N, m.activation_max);
    RecordProperty(std::string(q) + "_F_MTC_max_N", std::to_string(m.f_mtc_max_N));
    quad += m.f_mtc_max_N;
  }
  std::printf("1d: quadriceps peaks summed %.1f N\n", quad);
}
