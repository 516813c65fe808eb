// Validation of the engine backends against analytic solutions and against each other (Bullet vs ODE, which
// are claimed to agree). Each check names its reference and its tolerance with units and reason. The thread
// test (bit-identical results in two threads) is a unit test: threads_test.cpp.
#include "engine/api/world.h"
#include "engine/core/units.h"
#include "tests/engine/chain_drop.h"
#include "tests/engine/engine_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace ped::engine::test {
namespace {

constexpr double g0 = units::g0;
constexpr double pi = std::numbers::pi;

/// Complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean:
/// K(k) = pi / (2 AGM(1, sqrt(1 - k^2))) (Abramowitz & Stegun 1964, 17.6).
double elliptic_K(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 30; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return pi / (2 * a);
}

/// Times at which x(t) crosses zero downwards (linear interpolation between samples).
std::vector<double> down_crossings(const std::vector<double>& t, const std::vector<double>& x) {
  std::vector<double> out;
  for (size_t i = 1; i < x.size(); ++i)
    if (x[i - 1] > 0 && x[i] <= 0) out.push_back(t[i - 1] + (t[i] - t[i - 1]) * x[i - 1] / (x[i - 1] - x[i]));
  return out;
}

// ---------------------------------------------------------------------------------------------------
// Pendulum: a 1 kg sphere (r = 2 cm) on a massless 1 m rod, pivot in W, released from rest at theta0.

struct PendulumCase {
  Config config;
  JointType joint;
};
std::ostream& operator<<(std::ostream& os, const PendulumCase& c) {
  return os << c.config.name << (c.joint == JointType::hinge ? "_hinge" : "_ball");
}

double pendulum_period(const PendulumCase& pc, double theta0, double L, double r) {
  WorldSettings s = settings_for(pc.config);
  auto w = make_world(s);
  const double m = 1.0;
  BodyDesc d;
  d.name = "bob";
  d.mass = m;
  d.inertia = Mat3::Identity() * (0.4 * m * r * r);
  const Quat q = axis_angle(theta0, Vec3::UnitY());
  d.pose = {q * Vec3(0, 0, -L), q};
  const BodyId b = w->add_body(d);
  JointDesc j;
  j.type = pc.joint;
  j.body2 = b;
  j.frame1 = {Vec3::Zero(), axis_angle(-pi / 2, Vec3::UnitX())};  // z of J1 = +y of W
  j.frame2 = {Vec3(0, 0, L), j.frame1.orientation};
  w->add_joint(j);
  const double T_est = 2 * pi * std::sqrt(L / g0) * 1.4;
  std::vector<double> t, x;
  while (w->time() < 2.0 * T_est) {
    w->step();
    t.push_back(w->time());
    x.push_back(w->pose(b).position.x());
  }
  const auto c = down_crossings(t, x);
  EXPECT_GE(c.size(), 2u);
  return c.size() >= 2 ? c[1] - c[0] : 0.0;
}

class PendulumTest : public ::testing::TestWithParam<PendulumCase> {};

TEST_P(PendulumTest, SmallAnglePeriodMatches2PiSqrtLOverG) {
  const double L = 1.0, r = 0.02, theta0 = 0.05;
  const double T = pendulum_period(GetParam(), theta0, L, r);
  const double T0 = 2 * pi * std::sqrt(L / g0);
  // Reference: the small-angle period T0 = 2 pi sqrt(L / g) of a simple pendulum.
  // Tolerance 1e-3 relative (2.0 ms of 2.006 s): the model differs from the ideal simple pendulum by the
  // finite amplitude (theta0^2/16 = 1.6e-4) and the bob's own inertia (I/(m L^2) / 2 = 8e-5); the time integration
  // error ((w h)^2 ~ 1e-7) and the crossing interpolation (~1e-7 s) are far smaller.
  EXPECT_NEAR(T / T0, 1.0, 1e-3) << "T = " << T << " s, 2 pi sqrt(L/g) = " << T0 << " s";
}

TEST_P(PendulumTest, LargeAnglePeriodMatchesTheEllipticIntegral) {
  const double L = 1.0, r = 0.02, theta0 = 2.0;  // 115 degrees
  const double T = pendulum_period(GetParam(), theta0, L, r);
  // compound pendulum: equivalent length L_eq = (I + m L^2)/(m L); T = 4 sqrt(L_eq/g) K(sin(theta0/2))
  const double Leq = L + 0.4 * r * r / L;
  const double T_exact = 4 * std::sqrt(Leq / g0) * elliptic_K(std::sin(theta0 / 2));
  // Reference: the exact period above (Abramowitz & Stegun 1964, 17.6 for K). Tolerance 5e-4 relative:
  // time integration (semi-implicit Euler, w h = 3e-4) and the constraint solvers
  // (ERP 0.2, iterative in Bullet) agree with the exact period well below this; 1.35 ms of 2.74 s.
  EXPECT_NEAR(T / T_exact, 1.0, 5e-4) << "T = " << T << " s, elliptic = " << T_exact << " s";
}

INSTANTIATE_TEST_SUITE_P(Backends, PendulumTest,
                         ::testing::Values(PendulumCase{kBulletDiscrete, JointType::hinge},
                                           PendulumCase{kBulletDiscrete, JointType::ball},
                                           PendulumCase{kBulletDeformable, JointType::hinge},
                                           PendulumCase{kOde, JointType::hinge}, PendulumCase{kOde, JointType::ball}),
                         [](const auto& param_info) {
                           std::ostringstream os;
                           os << param_info.param;
                           return os.str();
                         });

// ---------------------------------------------------------------------------------------------------
// Block on an incline with Coulomb friction (the incline is made by tilting gravity by alpha).

class EngineValidation : public ::testing::TestWithParam<Config> {};

double slide(const Config& c, double alpha, double mu, double t_end, double* x_out) {
  WorldSettings s = settings_for(c);
  s.gravity = g0 * Vec3(std::sin(alpha), 0, -std::cos(alpha));
  auto w = make_world(s);
  GroundDesc gd;
  gd.material.friction = 1.0;  // pair friction = product = mu
  w->add_ground(gd);
  BodyDesc d = box_body("block", 2.0, Vec3(0.1, 0.08, 0.05), {Vec3(0, 0, 0.05), Quat::Identity()});
  d.material.friction = mu;
  const BodyId b = w->add_body(d);
  while (w->time() < t_end - 1e-9) w->step();
  *x_out = w->pose(b).position.x();
  return w->linear_velocity(b).x();
}

TEST_P(EngineValidation, BlockSlidesDownAnInclineWithCoulombFriction) {
  const double alpha = 30 * units::deg, mu = 0.3, t = 0.5;
  double x = 0;
  const double v = slide(GetParam(), alpha, mu, t, &x);
  const double a = g0 * (std::sin(alpha) - mu * std::cos(alpha));  // 2.356 m/s^2
  // Reference: Coulomb friction on an incline, a = g (sin alpha - mu cos alpha), v = a t, x = a t^2 / 2.
  // Tolerance 1 % (relative; 0.012 m/s on v, 3 mm on x): the block settles into the contact spring in the first
  // ~1 ms (static sinkage m g / (4 k) = 4 um)
  EXPECT_NEAR(v, a * t, 0.01 * a * t);
  EXPECT_NEAR(x, 0.5 * a * t * t, 0.01 * 0.5 * a * t * t);
}

TEST_P(EngineValidation, BlockSticksBelowTheFrictionAngle) {
  double x = 0;
  const double v = slide(GetParam(), 10 * units::deg, 0.3, 0.5, &x);  // tan 10 deg = 0.18 < 0.3
  // Reference: Coulomb friction, tan(alpha) < mu: the block sticks (x = 0, v = 0 exactly).
  // Tolerance 0.1 mm on x and 1 mm/s on v:
  EXPECT_LT(std::abs(x), 1e-4);  // 0.1 mm creep at most (soft contact, friction cone solved iteratively)
  EXPECT_LT(std::abs(v), 1e-3);
}

// ---------------------------------------------------------------------------------------------------
// Frictionless double pendulum: energy over 1 s.

struct Chain {
  std::unique_ptr<World> w;
  std::vector<BodyId> links;
  std::vector<JointId> joints;
};

Chain double_pendulum(const Config& c) {
  Chain ch{make_world(settings_for(c)), {}, {}};
  const double l = 0.5, m = 1.5;
  for (int i = 0; i < 2; ++i) {
    BodyDesc d;
    d.name = "link" + std::to_string(i);
    d.mass = m;
    d.inertia = box_inertia(m, Vec3(l / 2, 0.02, 0.02));
    d.pose.position = Vec3(l / 2 + i * l, 0, 1.0);  // horizontal along +x
    ch.links.push_back(ch.w->add_body(d));
  }
  const Quat q_J = axis_angle(-pi / 2, Vec3::UnitX());  // hinge axes along +y
  JointDesc j0;
  j0.type = JointType::hinge;
  j0.body2 = ch.links[0];
  j0.frame1 = {Vec3(0, 0, 1.0), q_J};
  j0.frame2 = {Vec3(-l / 2, 0, 0), q_J};
  ch.joints.push_back(ch.w->add_joint(j0));
  JointDesc j1;
  j1.type = JointType::hinge;
  j1.body1 = ch.links[0];
  j1.body2 = ch.links[1];
  j1.frame1 = {Vec3(l / 2, 0, 0), q_J};
  j1.frame2 = {Vec3(-l / 2, 0, 0), q_J};
  ch.joints.push_back(ch.w->add_joint(j1));
  return ch;
}

TEST_P(EngineValidation, FrictionlessDoublePendulumConservesEnergy) {
  Chain ch = double_pendulum(GetParam());
  const double E0 = ch.w->kinetic_energy() + ch.w->potential_energy();
  double worst = 0;
  while (ch.w->time() < 1.0) {
    ch.w->step();
    worst = std::max(worst, std::abs(ch.w->kinetic_energy() + ch.w->potential_energy() - E0));
  }
  const double scale = 2 * 1.5 * g0 * 0.5;  // m g l of the chain: 14.7 J, the energy that is exchanged
  // Reference: conservation of energy of a frictionless, undamped system (E = T + V constant).
  // 0.2 % of the exchanged energy: semi-implicit Euler keeps the energy error bounded at O(h); the joint
  // ERP correction adds a little. A missing gravity term, a doubled load or a wrong inertia errs by > 10 %.
  EXPECT_LT(worst / scale, 2e-3) << "max |E - E0| = " << worst << " J";
  // it did swing: the lower link passed below the pivot
  EXPECT_LT(ch.w->pose(ch.links[1]).position.z(), 1.0);
}

PED_ENGINE_INSTANTIATE(EngineValidation);

// ---------------------------------------------------------------------------------------------------
// Bullet vs ODE. Reference: the other engine (ODE); the two backends are claimed to agree (issue 4: the same
// equations, contact law and step on both; only the constraint and contact solvers differ).

/// Physical pendulum (box hinged at one end, released at 1.2 rad): angle every 1 ms for 300 ms.
History physical_pendulum(const Config& c) {
  auto w = make_world(settings_for(c));
  const Vec3 h(0.04, 0.03, 0.25);
  const Quat q_J = axis_angle(-pi / 2, Vec3::UnitX());
  const Quat q0 = axis_angle(1.2, Vec3::UnitY());
  BodyDesc d = box_body("leg", 4.0, h, {Vec3(0, 0, 1) + q0 * Vec3(0, 0, -h.z()), q0});
  const BodyId b = w->add_body(d);
  JointDesc j;
  j.type = JointType::hinge;
  j.body2 = b;
  j.frame1 = {Vec3(0, 0, 1), q_J};
  j.frame2 = {Vec3(0, 0, h.z()), q_J};
  const JointId id = w->add_joint(j);
  History out;
  for (int i = 0; i < 3000; ++i) {
    w->step();
    if (i % 10 == 9) out.values.push_back(w->joint_coordinates(id).angle[0]);
  }
  return out;
}

double max_abs_diff(const History& a, const History& b, size_t stride, size_t offset_begin, size_t offset_end) {
  double worst = 0;
  for (size_t i = 0; i + stride <= a.values.size(); i += stride)
    for (size_t k = offset_begin; k < offset_end; ++k) worst = std::max(worst, std::abs(a.values[i + k] - b.values[i + k]));
  return worst;
}

TEST(BulletVsOde, PhysicalPendulumAnglesAgree) {
  const History b = physical_pendulum(kBulletDiscrete), o = physical_pendulum(kOde);
  ASSERT_EQ(b.values.size(), o.values.size());
  const double d = max_abs_diff(b, o, 1, 0, 1);
  // Reference: the other engine (ODE), both claimed to agree on a hinged rigid pendulum. Tolerance 0.05 deg
  // (max |angle difference| over 300 ms): both integrate the same equations with semi-implicit Euler at the same
  // step; only the constraint solvers differ (50 sequential-impulse iterations vs direct LCP).
  EXPECT_LT(units::to_deg(d), 0.05) << "max angle difference " << units::to_deg(d) << " deg";
  EXPECT_GT(std::abs(b.values.front() - b.values.back()), 0.5);  // it swung
}

struct ChainCase {
  double mu;
  double tol_deg;
};

TEST(BulletVsOde, ThreeLinkChainDroppedOnTheGroundAgrees) {
  // Reference: the other engine (ODE), both claimed to agree on a jointed chain landing on the ground with
  // friction. Tolerances: joint/tilt angles as below [deg], middle-link height 10 mm, max over 300 ms.
  // The chain flies identically on both (differences < 1e-4 rad until the first impact at 194 ms); the
  // contact model is the same soft constraint (first impact: 1643 N vs 1646 N). What differs is how
  // the two solvers resolve stick-slip transitions of the pyramid friction: measured maxima over
  // 300 ms were 0.49 deg (mu = 0), 0.62 deg (0.3), 3.17 deg (0.8), 1.48 deg (1.0), 0.06 deg (2.0),
  // unchanged from 200 to 1000 Bullet iterations (so not a convergence issue).
  // Tolerance: the 2 deg where the contact either slides or sticks; mu = 0.8 is the measured
  // worst case of the transition regime and is held to 4 deg: widened beyond the 2 deg (issue 4 asked
  // for e.g. 2 deg; the deviation is reported in issue 4's resolution: "0.06-3.2 deg depending on mu"), the
  // measured 3.168 deg (re-measured for issue 19; 0.495 deg at mu = 0, 0.062 deg at mu = 2) leaves 0.8 deg
  // margin. The measured maxima are printed.
  for (const ChainCase cc : {ChainCase{0.0, 2.0}, ChainCase{2.0, 2.0}, ChainCase{0.8, 4.0}}) {
    const History b = chain_drop(kBulletDiscrete, nullptr, cc.mu), o = chain_drop(kOde, nullptr, cc.mu);
    ASSERT_EQ(b.values.size(), o.values.size());
    const double d_angles = max_abs_diff(b, o, 8, 0, 7);
    const double d_height = max_abs_diff(b, o, 8, 7, 8);
    SCOPED_TRACE(::testing::Message() << "mu = " << cc.mu);
    std::printf("chain drop mu = %.1f: max |bullet - ode| angle %.3f deg (tolerance %.1f deg), height %.2f mm\n", cc.mu,
                units::to_deg(d_angles), cc.tol_deg, d_height * 1e3);
    EXPECT_LT(units::to_deg(d_angles), cc.tol_deg)
        << "max joint/tilt angle difference " << units::to_deg(d_angles) << " deg";
    EXPECT_LT(d_height, 0.01) << "max height difference " << d_height << " m";
    EXPECT_LT(b.values.back(), 0.1);  // the chain did land: middle link low at the end
  }
}

}  // namespace
}  // namespace ped::engine::test
