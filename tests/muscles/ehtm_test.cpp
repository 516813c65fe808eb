// Unit tests of muscles/ehtm.h against the equations of Haeufle et al. 2014 and the derived vectors of
// ehtm-spec §5.3 (computed from the equations for the Haeufle 2014 example muscle, not published numbers).
#include "muscles/ehtm.h"

#include "engine/core/error.h"
#include "tests/muscles/test_sets.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace ped::muscles {
namespace {

using test::haeufle2014;

TEST(EhtmConstants, DerivedConstantsOfTheHaeufle2014Muscle) {
  const EhtmConstants k = derive_constants(haeufle2014());
  EXPECT_NEAR(k.l_pee0, 0.0828, 1e-12);
  EXPECT_NEAR(k.k_pee, 8.143619755e6, 1e-3);
  EXPECT_NEAR(k.l_see_nll, 0.17931, 1e-12);
  EXPECT_NEAR(k.nu_see, 2.5, 1e-12);
  EXPECT_NEAR(k.k_see_nl, 1.243239767e8, 1e-1);
  EXPECT_NEAR(k.k_see_l, 1.94254446e5, 1e-3);
  EXPECT_NEAR(k.d_se_max, 514.4927536, 1e-6);
}

TEST(EhtmForceLength, TableAndLimbs) {
  const Ehtm m(haeufle2014());
  const double L = 0.092;
  const double xs[] = {0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.35, 1.5, 1.8};
  const double f[] = {0.0541795420, 0.2247624145, 0.5327315665, 0.8297847731, 0.9769462780, 1.0,
                      0.8583694226, 0.6492357366, 0.3678794412, 0.1813240636, 0.0315659844};
  const double pee[] = {0, 0, 0, 0, 0, 66.11302909, 373.99176955, 1030.60012882, 2840.0, 5829.95471822,
                        16065.46606856};
  for (int i = 0; i < 11; ++i) {
    EXPECT_NEAR(m.f_isom(xs[i] * L), f[i], 1e-9) << "x = " << xs[i];
    EXPECT_NEAR(m.f_pee(xs[i] * L), pee[i], 1e-6 * std::max(1.0, pee[i])) << "x = " << xs[i];
  }
  // Both limbs give e^-1 at x = 1 ± ΔW, with their own width.
  EhtmParameters p = haeufle2014();
  p.dw_asc = 0.5;
  p.nu_ce_asc = 2.0;
  const Ehtm a(p);
  EXPECT_NEAR(a.f_isom((1.0 - 0.5) * L), std::exp(-1.0), 1e-14);
  EXPECT_NEAR(a.f_isom((1.0 + 0.35) * L), std::exp(-1.0), 1e-14);
  // The limbs are selected at l_CE,opt and both reach 1 there.
  EXPECT_DOUBLE_EQ(a.f_isom(L), 1.0);
  EXPECT_LT(a.f_isom(L * (1 - 1e-6)), 1.0);
  // PEE force equals F_PEE·F_max at l_CE = (1 + ΔW_des)·l_CE,opt.
  EXPECT_NEAR(m.f_pee(1.35 * L), 2.0 * 1420.0, 1e-9);
}

TEST(EhtmSerialElastic, TableAndC1Transition) {
  const Ehtm m(haeufle2014());
  const double l0 = 0.172;
  const double strain[] = {0, 0.01, 0.02, 0.0425, 0.05, 0.0595, 0.07};
  const double f[] = {0, 15.25372845, 86.28811858, 568, 818.58823529, 1136, 1486.82352941};
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(m.f_see(l0 * (1 + strain[i])), f[i], 1e-6) << strain[i];
  EXPECT_EQ(m.f_see(0.9 * l0), 0.0);
  EXPECT_EQ(m.f_see(-0.01), 0.0);  // a "negative" tendon length is slack
  // C1 at l_SEE,nll: value and slope continuous (toe slope there equals K_SEE,l).
  const double lt = m.constants().l_see_nll;
  const double h = 1e-9;
  EXPECT_NEAR(m.f_see(lt - h), m.f_see(lt + h), 1e-3);
  const double slope_left = (m.f_see(lt - h) - m.f_see(lt - 2 * h)) / h;
  const double slope_right = (m.f_see(lt + 2 * h) - m.f_see(lt + h)) / h;
  EXPECT_NEAR(slope_left / m.constants().k_see_l, 1.0, 1e-4);
  EXPECT_NEAR(slope_right / m.constants().k_see_l, 1.0, 1e-6);
  EXPECT_NEAR(m.k_see(lt * (1 - 1e-12)), m.constants().k_see_l, 1e-3);
}

TEST(EhtmForceVelocity, HillCurveAtOptimalLengthQ1) {
  const Ehtm m(haeufle2014());
  const double L = 0.092;
  const HillParameters c = m.hill(L, 1.0);
  EXPECT_NEAR(c.a_rel, 0.25, 1e-15);
  EXPECT_NEAR(c.b_rel, 2.25, 1e-15);
  const HillParameters e = m.hill_eccentric(L, 1.0);
  EXPECT_NEAR(e.a_rel, -1.5, 1e-15);
  EXPECT_NEAR(e.b_rel, -0.45, 1e-15);
  const double v[] = {-9, -6.75, -4.5, -2.25, -0.9, 0, 0.9, 2.25, 4.5, 9, 18, 45};
  const double f[] = {0, 0.0625, 0.1666667, 0.375, 0.6428571, 1, 1.3333333, 1.4166667, 1.4545455, 1.4761905,
                      1.4878049, 1.4950495};
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(m.f_ce(L, v[i] * L, 1.0) / 1420.0, f[i], 6e-8) << v[i];
  EXPECT_NEAR(m.v_max(L, 1.0), -0.828, 1e-12);
  EXPECT_NEAR(m.f_ce(L, m.v_max(L, 1.0), 1.0), 0.0, 1e-9);
}

TEST(EhtmForceVelocity, HillCurveAtOptimalLengthQ03) {
  const Ehtm m(haeufle2014());
  const double L = 0.092;
  const HillParameters c = m.hill(L, 0.3);
  EXPECT_NEAR(c.a_rel, 0.11875, 1e-15);
  EXPECT_NEAR(c.b_rel, 1.35, 1e-15);
  const HillParameters e = m.hill_eccentric(L, 0.3);
  EXPECT_NEAR(e.a_rel, -0.45, 1e-15);
  EXPECT_NEAR(e.b_rel, -0.2417910448, 1e-10);
  EXPECT_NEAR(m.v_max(L, 0.3), -0.3137684, 1e-7);
  const double v[] = {-2.25, -0.9, 0, 0.9, 2.25, 4.5, 9, 45};
  const double f[] = {0.03828125, 0.1325, 0.3, 0.4182353, 0.4354447, 0.4423513, 0.4460756, 0.4491983};
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(m.f_ce(L, v[i] * L, 0.3) / 1420.0, f[i], 6e-8) << v[i];
}

TEST(EhtmForceVelocity, ContinuityEccentricSlopeRatioAndLimit) {
  const Ehtm m(haeufle2014());
  for (double x : {0.8, 1.0, 1.2}) {
    for (double q : {0.05, 0.3, 1.0}) {
      const double l = x * 0.092;
      const double fi = m.f_isom(l);
      // continuous at v = 0 with F_CE = F_max·q·F_isom
      EXPECT_NEAR(m.f_ce(l, 0.0, q), 1420.0 * q * fi, 1e-9);
      const double h = 1e-9;
      EXPECT_NEAR(m.f_ce(l, h, q), m.f_ce(l, -h, q), 1e-3);
      // eccentric slope at 0+ = S_eccentric × concentric slope at 0-
      const double s_conc = (m.f_ce(l, 0.0, q) - m.f_ce(l, -h, q)) / h;
      const double s_ecc = (m.f_ce(l, h, q) - m.f_ce(l, 0.0, q)) / h;
      EXPECT_NEAR(s_ecc / s_conc, 2.0, 1e-4) << "x " << x << " q " << q;
      // v -> +inf: F_CE -> F_eccentric·q·F_isom·F_max
      EXPECT_NEAR(m.f_ce(l, 1e9, q) / (1.5 * q * fi * 1420.0), 1.0, 1e-6);
      // v_max is the zero of the concentric hyperbola; beyond it F_CE < 0 (not clipped)
      const double vm = m.v_max(l, q);
      EXPECT_NEAR(m.f_ce(l, vm, q), 0.0, 1e-8);
      EXPECT_LT(m.f_ce(l, 1.5 * vm, q), 0.0);
    }
  }
}

struct QuadCase {
  const char* name;
  double l_ce, l_mtc, v_mtc, q;
  double v_ce, f_ce, f_sde, f_mtc, f_see, f_pee;
};

TEST(EhtmEquilibrium, DerivedVectorsAcrossBranchesAndResidual) {
  const Ehtm m(haeufle2014());
  const QuadCase cases[] = {
      {"A", 0.092, 0.26916, -0.10, 1.0, -0.4462844163, 207.4273147, 35.75824979, 273.5403438, 237.782094, 66.11302909},
      {"B", 0.092, 0.26916, +0.10, 1.0, -0.4214272444, 229.6738875, 58.00482252, 295.7869166, 237.782094, 66.11302909},
      {"C", 0.090, 0.26544, 0, 0.5, -0.3337719015, 64.15264864, 13.68643923, 99.97455781, 86.28811858, 35.82190917},
      {"D", 0.100, 0.27372, -0.05, 0.3, -2.438843832, -123.5260223, 177.1849777, 192.4387062, 15.25372845, 315.9647285},
      {"E slack SEE", 0.092, 0.262, -0.05, 1.0, -1.031455718, -58.32003425, 7.792994835, 7.792994835, 0, 66.11302909},
      {"F eccentric", 0.092, 0.27432, +0.20, 0.5, +0.3246143462, 1036.659315, -49.93353833, 1102.772344, 1152.705882, 66.11302909},
      {"G", 0.092, 0.2726, -0.05, 1.0, -0.1185913636, 773.4850923, 21.00988608, 839.5981214, 818.5882353, 66.11302909},
      {"H", 0.105, 0.28646, +0.30, 1.0, -0.1296338743, 569.830801, 182.1820063, 1167.829065, 985.6470588, 597.9982642},
  };
  for (const auto& c : cases) {
    const EhtmForces f = m.evaluate(c.l_ce, c.l_mtc, c.v_mtc, c.q);
    EXPECT_NEAR(f.v_ce, c.v_ce, 1e-9) << c.name;
    EXPECT_NEAR(f.f_ce, c.f_ce, 1e-6) << c.name;
    EXPECT_NEAR(f.f_sde, c.f_sde, 1e-6) << c.name;
    EXPECT_NEAR(f.f_mtc, c.f_mtc, 1e-6) << c.name;
    EXPECT_NEAR(f.f_see, c.f_see, 1e-6) << c.name;
    EXPECT_NEAR(f.f_pee, c.f_pee, 1e-6) << c.name;
    EXPECT_LT(std::fabs(f.f_see + f.f_sde - f.f_ce - f.f_pee), 1e-9) << c.name;
    EXPECT_EQ(f.branch, c.v_ce > 0 ? EhtmBranch::eccentric : EhtmBranch::concentric) << c.name;
  }
  // D and E lie beyond v_max: F_CE < 0.
  EXPECT_LT(m.evaluate(0.100, 0.27372, -0.05, 0.3).f_ce, 0.0);
  EXPECT_LT(m.evaluate(0.092, 0.262, -0.05, 1.0).f_ce, 0.0);
}

TEST(EhtmEquilibrium, ResidualOverAStateGrid) {
  const Ehtm m(haeufle2014());
  int concentric = 0, eccentric = 0;
  double worst = 0.0;
  for (double x = 0.55; x <= 1.6; x += 0.05) {
    for (double strain = -0.02; strain <= 0.08; strain += 0.01) {
      for (double v = -0.5; v <= 0.5; v += 0.1) {
        for (double q : {0.01, 0.2, 0.6, 1.0}) {
          const double l_ce = x * 0.092;
          const double l_mtc = l_ce + 0.172 * (1 + strain);
          const EhtmForces f = m.evaluate(l_ce, l_mtc, v, q);
          if (f.branch == EhtmBranch::concentric) ++concentric;
          if (f.branch == EhtmBranch::eccentric) ++eccentric;
          if (f.branch == EhtmBranch::concentric || f.branch == EhtmBranch::eccentric) {
            const double scale = std::max(1.0, std::fabs(f.f_see) + std::fabs(f.f_pee));
            worst = std::max(worst, std::fabs(f.f_see + f.f_sde - f.f_ce - f.f_pee) / scale);
          }
        }
      }
    }
  }
  EXPECT_GT(concentric, 1000);
  EXPECT_GT(eccentric, 500);
  EXPECT_LT(worst, 1e-11);  // relative to the forces involved; the derived vectors are checked in N above
}

TEST(EhtmEquilibrium, NoDampingLinearBranchHasTheRightSign) {
  // Without the SDE (D_SE = 0) the equilibrium is linear: l̇_CE = -C0/C1 on both branches. The reference
  // Fortran returns +C0/C1 on the concentric branch; check the residual, which only the right sign zeroes.
  EhtmParameters p = haeufle2014();
  p.d_se = 0.0;
  const Ehtm m(p);
  int eccentric = 0, concentric = 0;
  for (double strain : {0.01, 0.03, 0.05, 0.07}) {
    for (double q : {0.3, 1.0}) {
      const double l_ce = 0.092;
      const double l_mtc = l_ce + 0.172 * (1 + strain);
      const EhtmForces f = m.evaluate(l_ce, l_mtc, 0.0, q);
      EXPECT_EQ(f.f_sde, 0.0);
      const double isometric = q * 1420.0 * m.f_isom(l_ce) + f.f_pee;
      const double eccentric_limit = 1.5 * q * 1420.0 * m.f_isom(l_ce) + f.f_pee;
      if (f.f_see >= eccentric_limit) {
        // beyond F_eccentric: no CE velocity balances the tendon without damping
        EXPECT_EQ(f.branch, EhtmBranch::branch_conflict) << strain << " " << q;
        EXPECT_EQ(f.v_ce, 0.0);
        continue;
      }
      EXPECT_LT(std::fabs(f.f_see - f.f_ce - f.f_pee), 1e-9) << strain << " " << q;
      // tendon force above the isometric CE + PEE force -> eccentric, below -> concentric
      EXPECT_EQ(f.v_ce > 0.0, f.f_see > isometric) << strain << " " << q;
      (f.v_ce > 0.0 ? eccentric : concentric)++;
    }
  }
  EXPECT_GE(eccentric, 1);
  EXPECT_GE(concentric, 2);
}

TEST(EhtmEquilibrium, InitialEquilibriumOfTheHaeufleExample) {
  const Ehtm m(haeufle2014());
  const double l = m.equilibrium_l_ce(0.264, 0.5);
  EXPECT_NEAR(l, 0.0840122266, 1e-9);
  const EhtmForces f = m.evaluate(l, 0.264, 0.0, 0.5);
  EXPECT_NEAR(f.f_see, 699.6604941, 1e-5);
  EXPECT_NEAR(f.f_ce, 699.2438387, 1e-5);
  EXPECT_NEAR(f.f_pee, 0.4166554, 1e-6);
  EXPECT_NEAR(f.v_ce, 0.0, 1e-9);
}

TEST(EhtmEquilibrium, TooShortForAnEquilibriumIsAnInputError) {
  const Ehtm m(haeufle2014());
  try {
    m.equilibrium_l_ce(0.15, 0.5);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("muscle 'mus01': no static equilibrium at l_MTC = 0.15 m"));
  }
}

TEST(EhtmParameters, ValidationMessagesNameMuscleFieldConstraintAndValue) {
  auto message = [](EhtmParameters p) -> std::string {
    try {
      Ehtm m(p);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EhtmParameters p = haeufle2014();
  p.name = "soleus";
  p.f_max = -3.0;
  EXPECT_EQ(message(p), "muscle 'soleus': f_max must be > 0 N, got -3 N");
  p = haeufle2014();
  p.b_rel0 = 0.0;
  EXPECT_EQ(message(p), "muscle 'mus01': b_rel0 must be > 0 1/s, got 0 1/s");
  p = haeufle2014();
  p.r_se = 1.5;
  EXPECT_EQ(message(p), "muscle 'mus01': r_se must be in [0, 1], got 1.5");
  p = haeufle2014();
  p.f_eccentric = 1.0;
  EXPECT_EQ(message(p), "muscle 'mus01': f_eccentric must be > 1, got 1");
  p = haeufle2014();
  p.l_pee0 = 1.4;
  EXPECT_EQ(message(p), "muscle 'mus01': l_pee0 must be < 1 + dw_des = 1.35, got 1.4");
  p = haeufle2014();
  p.l_see0 = 0.0;
  EXPECT_EQ(message(p), "muscle 'mus01': l_see0 must be > 0 m, got 0 m");
  p = haeufle2014();
  p.d_se = -0.1;
  EXPECT_EQ(message(p), "muscle 'mus01': d_se must be >= 0, got -0.1");
  EXPECT_EQ(message(haeufle2014()), "");
}

// --- elastic energies (closed forms of the Haeufle et al. 2014 force laws)


// Central difference of the energy [N]; the energies are C² inside each range, so h² truncation and eps·E/h
// rounding are both far below 1e-6 relative for h = 1e-7 m on stretches of a few mm.
double central_difference(double (Ehtm::*energy)(double) const, const Ehtm& m, double l, double h = 1e-7) {
  return ((m.*energy)(l + h) - (m.*energy)(l - h)) / (2.0 * h);
}

TEST(EhtmElasticEnergy, DerivativeIsTheForceInTheToeLinearAndPeeRanges) {
  const Ehtm m(test::standard());
  const double l0 = 0.182, L = 0.092;
  const double lt = m.constants().l_see_nll;  // 0.189735 m
  ASSERT_NEAR(lt, 1.0425 * l0, 1e-15);
  // SEE toe (0 < strain < 0.0425) and linear part (strain > 0.0425), away from l_SEE,nll by more than h
  for (double strain : {0.002, 0.01, 0.02, 0.03, 0.04, 0.042, 0.043, 0.05, 0.0595, 0.07, 0.1}) {
    const double l = l0 * (1.0 + strain);
    const double f = m.f_see(l);
    ASSERT_GT(f, 0.0);
    EXPECT_NEAR(central_difference(&Ehtm::see_energy, m, l), f, 1e-6 * f) << "SEE strain " << strain;
  }
  // PEE (slack below L_PEE,0·l_CE,opt = 0.0874 m)
  for (double x : {0.96, 1.0, 1.1, 1.2, 1.45, 1.6, 1.8}) {
    const double l = x * L;
    const double f = m.f_pee(l);
    ASSERT_GT(f, 0.0);
    EXPECT_NEAR(central_difference(&Ehtm::pee_energy, m, l), f, 1e-6 * f) << "PEE x " << x;
  }
}

TEST(EhtmElasticEnergy, HandValuesZeroWhenSlackAndContinuousAtTheToeEnd) {
  const Ehtm m(test::standard());
  const double l0 = 0.182, L = 0.092;
  // slack: 0, also for a compressed ("negative") tendon and exactly at the slack lengths
  EXPECT_EQ(m.see_energy(l0), 0.0);
  EXPECT_EQ(m.see_energy(0.9 * l0), 0.0);
  EXPECT_EQ(m.see_energy(-0.01), 0.0);
  EXPECT_EQ(m.pee_energy(0.95 * L), 0.0);
  EXPECT_EQ(m.pee_energy(0.8 * L), 0.0);
  EXPECT_EQ(m.pee_energy(0.0), 0.0);
  EXPECT_GT(m.see_energy(l0 * (1 + 1e-6)), 0.0);
  EXPECT_GT(m.pee_energy(0.95 * L * (1 + 1e-6)), 0.0);
  // At l_SEE,nll: E = ΔF_SEE,0·ΔU_SEE,nll·l_SEE,0/(ν_SEE + 1) = 568·0.007735/3.5 = 1.25528 J
  const double lt = m.constants().l_see_nll;
  EXPECT_NEAR(m.see_energy(lt), 1.25528, 1e-12);
  EXPECT_NEAR(m.see_energy(std::nextafter(lt, 0.0)), 1.25528, 1e-12);  // last point of the toe branch
  for (double d : {1e-12, 1e-10, 1e-8}) {
    EXPECT_NEAR(m.see_energy(lt - d), m.see_energy(lt), 1e-9 * 1.25528 + 568.0 * d * 1.0001) << d;
    EXPECT_NEAR(m.see_energy(lt + d), m.see_energy(lt), 1e-9 * 1.25528 + 568.0 * d * 1.0001) << d;
    // the jump across l_SEE,nll is the force times the step (no offset between the branches)
    EXPECT_NEAR(m.see_energy(lt + d) - m.see_energy(lt - d), 2.0 * d * 568.0, 1e-12 + 1e-3 * d * 568.0) << d;
  }
  // linear part at strain 0.0595 (s = ΔU_SEE,l·l_SEE,0 = 0.003094 m, K_SEE,l·s = ΔF_SEE,0):
  // E = 1.25528 + 568·s + 568·s/2 = 1.25528 + 2.636088 = 3.891368 J
  EXPECT_NEAR(m.see_energy(l0 * 1.0595), 3.891368, 1e-12);
  // PEE at its reference length (1 + ΔW_des)·l_CE,opt, where F_PEE = 2·F_max = 2840 N:
  // E = 2840 N·(1.45 - 0.95)·0.092 m/3.5 = 37.325714285714... J
  EXPECT_NEAR(m.pee_energy(1.45 * L), 2840.0 * 0.046 / 3.5, 1e-10);
}

TEST(EhtmElasticEnergy, EqualsTheQuadratureOfTheForce) {
  const Ehtm m(test::standard());
  auto simpson = [&](double (Ehtm::*force)(double) const, double a, double b) {
    const int n = 2000;
    const double h = (b - a) / n;
    double s = (m.*force)(a) + (m.*force)(b);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * (m.*force)(a + i * h);
    return s * h / 3.0;
  };
  const double l0 = 0.182, lt = m.constants().l_see_nll, L = 0.092;
  for (double strain : {0.02, 0.0425, 0.07}) {
    const double l = l0 * (1.0 + strain);
    const double e = l <= lt ? simpson(&Ehtm::f_see, l0, l)
                             : simpson(&Ehtm::f_see, l0, lt) + simpson(&Ehtm::f_see, lt, l);
    EXPECT_NEAR(m.see_energy(l), e, 1e-9 * e) << strain;
  }
  for (double x : {1.0, 1.45, 1.8}) {
    const double e = simpson(&Ehtm::f_pee, 0.95 * L, x * L);
    EXPECT_NEAR(m.pee_energy(x * L), e, 1e-9 * e) << x;
  }
}

}  // namespace
}  // namespace ped::muscles
