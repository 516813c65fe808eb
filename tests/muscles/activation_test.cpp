// Unit tests of muscles/activation.h: Zajac (LS-DYNA form) and Hatze (Kistemaker/Rockenfeller form)
// steady states and time constants; values of ehtm-spec §2 and §5.3 (derived from the equations).
#include "muscles/activation.h"

#include "engine/core/error.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace ped::muscles {
namespace {

ActivationParameters zajac() {
  ActivationParameters p;
  p.model = ActivationModel::zajac;
  p.q0 = 1e-4;
  p.tau_q = 0.025;
  p.beta_q = 0.5;
  return p;
}

ActivationParameters hatze() {
  ActivationParameters p;
  p.model = ActivationModel::hatze;
  p.q0 = 0.005;
  p.m = 11.3;
  p.c = 1.37e-4;
  p.eta = 5.27e4;
  p.k = 2.9;
  p.nu = 3.0;
  return p;
}

TEST(Zajac, SteadyStatesAndEffectiveTimeConstants) {
  const ActivationParameters p = zajac();
  const double stim[] = {0.1, 0.3, 0.5, 1.0};
  const double qss[] = {0.18191818, 0.46163846, 0.66676667, 1.0001};
  const double tau_ms[] = {45.45, 38.46, 33.33, 25.0};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(zajac_steady_state(p, stim[i]), qss[i], 1e-8);
    EXPECT_NEAR(zajac_time_constant(p, stim[i]) * 1e3, tau_ms[i], 0.01);
    EXPECT_NEAR(zajac_rate(p, stim[i], qss[i]), 0.0, 1e-6);
    // the ODE is linear in q: dq/dt = -(q - q_ss)/τ_eff
    const double q = 0.05;
    EXPECT_NEAR(zajac_rate(p, stim[i], q), -(q - zajac_steady_state(p, stim[i])) / zajac_time_constant(p, stim[i]),
                1e-10);
  }
  // decay at STIM = 0 with τ_q/β_q = 50 ms, to q0
  EXPECT_NEAR(zajac_time_constant(p, 0.0), 0.05, 1e-15);
  EXPECT_NEAR(zajac_steady_state(p, 0.0), 1e-4, 1e-15);
}

TEST(Hatze, ActivityTableOfTheSpec) {
  const ActivationParameters p = hatze();
  const double gam[] = {0.05, 0.10, 0.20, 0.50, 1.00};
  const double xs[] = {0.6, 0.8, 1.0, 1.2, 1.4};
  const double q[5][5] = {{0.010667, 0.022439, 0.049706, 0.106414, 0.211785},
                          {0.048600, 0.129266, 0.277074, 0.478492, 0.678905},
                          {0.271926, 0.535418, 0.751921, 0.879590, 0.944070},
                          {0.852120, 0.947185, 0.979290, 0.991309, 0.996222},
                          {0.978752, 0.993077, 0.997363, 0.998905, 0.999526}};
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) EXPECT_NEAR(hatze_q(p, gam[i], xs[j]), q[i][j], 1e-6) << gam[i] << " " << xs[j];
  EXPECT_NEAR(hatze_q(p, 0.0, 1.0), 0.005, 1e-15);  // q0 at rest
}

TEST(Hatze, LengthDependenceShiftsTheOptimumAndInverts) {
  const ActivationParameters p = hatze();
  const double g = hatze_gamma_for(p, 0.3, 1.0);
  EXPECT_NEAR(g, 0.1038429, 1e-6);
  const double xs[] = {0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4};
  const double q[] = {0.053567, 0.089756, 0.142099, 0.212445, 0.300000, 0.400493, 0.506613, 0.609871, 0.702998};
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(hatze_q(p, g, xs[i]), q[i], 2e-6) << xs[i];
}

TEST(Hatze, CalciumKineticsSteadyStateAndTimeConstant) {
  const ActivationParameters p = hatze();
  EXPECT_DOUBLE_EQ(hatze_gamma_rate(p, 0.4, 0.4), 0.0);
  // first order with time constant 1/m: dγ/dt = -(γ - STIM)·m
  EXPECT_NEAR(hatze_gamma_rate(p, 1.0, 0.2), 11.3 * 0.8, 1e-12);
  // integrate exactly with tiny Euler steps over one time constant: γ = 1 - e^-1
  double gam = 0.0;
  const double dt = 1e-6;
  for (int i = 0; i < static_cast<int>(std::lround(1.0 / 11.3 / dt)); ++i) gam += dt * hatze_gamma_rate(p, 1.0, gam);
  EXPECT_NEAR(gam, 1.0 - std::exp(-1.0), 1e-5);
}

// stimulation_for_activation: the constant STIM whose steady state is a given activity q.

TEST(StimulationForActivation, ZajacRoundTripAndLimits) {
  ActivationParameters p = zajac();
  for (double beta : {0.5, 0.2, 1.0}) {
    p.beta_q = beta;
    for (double q : {2e-4, 0.01, 0.1, 0.3, 0.5, 0.9, 0.99, 1.0}) {
      const double stim = stimulation_for_activation(p, q, 1.0);
      EXPECT_GT(stim, 0.0);
      EXPECT_LT(stim, 1.0);
      EXPECT_NEAR(zajac_steady_state(p, stim), q, 1e-12) << "beta " << beta << " q " << q;
      EXPECT_EQ(stimulation_for_activation(p, q, 0.6), stim);  // no length dependence
    }
  }
  p = zajac();
  // hand value: e = 0.3 - 1e-4, STIM = 0.5·e/(1 - 0.5·e) = 0.14995/0.85005
  EXPECT_NEAR(stimulation_for_activation(p, 0.3, 1.0), 0.14995 / 0.85005, 1e-15);
  // limits: at or below q0 -> 0; q - q0 >= 1 (the steady state at STIM = 1 is 1 + q0) -> 1
  EXPECT_EQ(stimulation_for_activation(p, 1e-4, 1.0), 0.0);
  EXPECT_EQ(stimulation_for_activation(p, 0.0, 1.0), 0.0);
  EXPECT_EQ(stimulation_for_activation(p, -1.0, 1.0), 0.0);
  EXPECT_EQ(stimulation_for_activation(p, 1.0001, 1.0), 1.0);
  EXPECT_EQ(stimulation_for_activation(p, 1.5, 1.0), 1.0);
}

TEST(StimulationForActivation, HatzeRoundTripAtSeveralLengthsAndLimits) {
  for (ActivationModel model : {ActivationModel::hatze, ActivationModel::modified_hatze}) {
    ActivationParameters p = hatze();
    p.model = model;
    for (double x : {0.3, 0.6, 0.8, 1.0, 1.2, 1.4, 2.0}) {
      const double q_max = hatze_q(p, 1.0, x);
      for (double q : {0.006, 0.01, 0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 0.95}) {
        if (q >= q_max) {
          EXPECT_EQ(stimulation_for_activation(p, q, x), 1.0) << "x " << x << " q " << q;
          continue;
        }
        const double stim = stimulation_for_activation(p, q, x);
        EXPECT_GT(stim, 0.0);
        EXPECT_LT(stim, 1.0);
        EXPECT_NEAR(hatze_q(p, stim, x), q, 1e-12) << to_string(model) << " x " << x << " q " << q;
        EXPECT_NEAR(stim, hatze_gamma_for(p, q, x), 1e-14 * stim);
      }
      // limits: q <= q0 -> 0; q >= hatze_q(1, x) (unreachable: q < 1 for every γ <= 1) -> 1
      EXPECT_EQ(stimulation_for_activation(p, 0.005, x), 0.0);
      EXPECT_EQ(stimulation_for_activation(p, 0.0, x), 0.0);
      EXPECT_EQ(stimulation_for_activation(p, q_max, x), 1.0) << x;
      EXPECT_EQ(stimulation_for_activation(p, 1.0, x), 1.0);
      EXPECT_EQ(stimulation_for_activation(p, 1.2, x), 1.0);
    }
    // short CE: ρ(0.3) = 7.2199·1.9/2.6·0.3 = 1.58282423, so γ = 1 saturates at hatze_q(1, 0.3) = 0.79961740;
    // 0.9 is unreachable there but not at x = 0.6 (hatze_q(1, 0.6) = 0.97875173, spec table)
    EXPECT_NEAR(hatze_q(p, 1.0, 0.3), 0.7996174025252, 1e-12);
    EXPECT_EQ(stimulation_for_activation(p, 0.9, 0.3), 1.0);
    EXPECT_EQ(stimulation_for_activation(p, 0.8, 0.3), 1.0);
    EXPECT_LT(stimulation_for_activation(p, 0.799, 0.3), 1.0);
    EXPECT_LT(stimulation_for_activation(p, 0.9, 0.6), 1.0);
    // x <= 0: ρ = 0, only q0 is reachable
    EXPECT_EQ(stimulation_for_activation(p, 0.1, 0.0), 1.0);
  }
  // Hatze with another ν (Günther 1997: ν = 2)
  ActivationParameters p = hatze();
  p.nu = 2.0;
  for (double x : {0.8, 1.0, 1.3})
    for (double q : {0.01, 0.2, 0.6, 0.9}) {
      const double stim = stimulation_for_activation(p, q, x);
      ASSERT_LT(stim, 1.0);
      EXPECT_NEAR(hatze_q(p, stim, x), q, 1e-12) << "nu 2 x " << x << " q " << q;
    }
}

TEST(StimulationForActivation, DirectIsTheIdentityOnZeroOne) {
  ActivationParameters p;  // direct
  EXPECT_EQ(stimulation_for_activation(p, 0.3, 1.0), 0.3);
  EXPECT_EQ(stimulation_for_activation(p, 0.3, 0.5), 0.3);
  EXPECT_EQ(stimulation_for_activation(p, 0.0, 1.0), 0.0);
  EXPECT_EQ(stimulation_for_activation(p, -0.1, 1.0), 0.0);
  EXPECT_EQ(stimulation_for_activation(p, 1.0, 1.0), 1.0);
  EXPECT_EQ(stimulation_for_activation(p, 1.3, 1.0), 1.0);
}

// With Hatze dynamics a stimulation equal to the level gives a much higher activation.
// Kistemaker 2006 constants (q0 0.005, m 11.3 1/s, c 1.37e-4 mol/l, η 5.27e4 l/mol, k 2.9, ν 3), x = 1:
//   ρ(1) = c·η·(k - 1)/(k - 1)·1 = 7.2199,  ρ·γ = 7.2199·0.3 = 2.16597,  (ρ·γ)³ = 10.161488061808...,
//   q = (q0 + (ρ·γ)³)/(1 + (ρ·γ)³) = 10.166488061808/11.161488061808 = 0.910854180509798.
// So feeding STIM = 0.3 for a level of 0.3 gives q = 0.911 in the steady state. The stimulation that gives the
// level is instead
//   STIM = ((q - q0)/(1 - q))^(1/3)/ρ = (0.295/0.7)^(1/3)/7.2199 = 0.421428571...^(1/3)/7.2199 = 0.103842900367701,
// about a third of 0.3.
TEST(StimulationForActivation, HatzeStimulationEqualToTheLevelGivesAMuchHigherActivation) {
  const ActivationParameters p = hatze();
  const double rg = 1.37e-4 * 5.27e4 * 0.3;
  const double r = rg * rg * rg;
  const double q_formula = (0.005 + r) / (1.0 + r);
  EXPECT_NEAR(q_formula, 0.910854180509798, 1e-12);
  EXPECT_NEAR(hatze_q(p, 0.3, 1.0), 0.910854180509798, 1e-9);
  EXPECT_NEAR(hatze_q(p, 0.3, 1.0), q_formula, 1e-14);
  const double stim = stimulation_for_activation(p, 0.3, 1.0);
  EXPECT_NEAR(stim, 0.103842900367701, 1e-9);
  EXPECT_NEAR(stim, std::cbrt(0.295 / 0.7) / 7.2199, 1e-14);
  EXPECT_LT(stim, 0.35 * 0.3);
  EXPECT_NEAR(hatze_q(p, stim, 1.0), 0.3, 1e-12);
  // Zajac (piglet constants) is milder but STIM = level still overshoots: q_ss(0.3) = 0.46163846 (table above).
  EXPECT_NEAR(stimulation_for_activation(zajac(), zajac_steady_state(zajac(), 0.3), 1.0), 0.3, 1e-12);
}

TEST(ActivationParameters, ValidationMessages) {
  auto msg = [](const ActivationParameters& p) -> std::string {
    try {
      validate(p);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  ActivationParameters z = zajac();
  z.tau_q = -0.01;
  EXPECT_EQ(msg(z), "activation (zajac): tau_q must be > 0 s, got -0.01 s");
  z = zajac();
  z.beta_q = 2.0;
  EXPECT_EQ(msg(z), "activation (zajac): beta_q must be in (0, 1], got 2");
  ActivationParameters h = hatze();
  h.model = ActivationModel::modified_hatze;
  h.nu = 2.0;
  EXPECT_EQ(msg(h), "activation (modified_hatze): nu must be = 3 (fixed in the modified Hatze model; use model: "
                    "hatze for another nu), got 2");
  h = hatze();
  h.k = 0.5;
  EXPECT_EQ(msg(h), "activation (hatze): k must be > 1, got 0.5");
  EXPECT_EQ(msg(zajac()), "");
  EXPECT_EQ(msg(hatze()), "");
}

}  // namespace
}  // namespace ped::muscles
