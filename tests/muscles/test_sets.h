// Inline parameter sets for the muscle unit tests (tiny models written out in full, so that a test does
// not depend on the data files it is not about).
#pragma once

#include "muscles/ehtm.h"

namespace ped::muscles::test {

/// Haeufle et al. 2014 example muscle (ESM muscle_param_mus01.m), the set of the derived vectors of
/// ehtm-spec §5.3.
inline EhtmParameters haeufle2014() {
  EhtmParameters p;
  p.name = "mus01";
  p.f_max = 1420.0;
  p.l_ce_opt = 0.092;
  p.dw_des = 0.35;
  p.nu_ce_des = 1.5;
  p.dw_asc = 0.35;
  p.nu_ce_asc = 3.0;
  p.a_rel0 = 0.25;
  p.b_rel0 = 2.25;
  p.s_eccentric = 2.0;
  p.f_eccentric = 1.5;
  p.l_pee0 = 0.9;
  p.nu_pee = 2.5;
  p.f_pee = 2.0;
  p.l_see0 = 0.172;
  p.du_see_nll = 0.0425;
  p.du_see_l = 0.017;
  p.df_see0 = 568.0;
  p.d_se = 0.3;
  p.r_se = 0.01;
  return p;
}

/// The "standard" set, data/muscles/sets/standard.yaml, written out (test_sets.h style: the test does not read
/// the data file).
inline EhtmParameters standard() {
  EhtmParameters p = haeufle2014();
  p.name = "standard";
  p.dw_des = 0.45;
  p.dw_asc = 0.45;
  p.a_rel0 = 0.2;
  p.b_rel0 = 2.0;
  p.l_pee0 = 0.95;
  p.l_see0 = 0.182;
  p.df_see0 = 568.0;
  return p;
}

/// Günther 2007 piglet muscle (Kleinbach 2017 card matpiglet.k).
inline EhtmParameters piglet() {
  EhtmParameters p;
  p.name = "piglet";
  p.f_max = 30.0;
  p.l_ce_opt = 0.015;
  p.dw_des = 0.14;
  p.nu_ce_des = 3.0;
  p.dw_asc = 0.57;
  p.nu_ce_asc = 4.0;
  p.a_rel0 = 0.1;
  p.b_rel0 = 1.0;
  p.s_eccentric = 2.0;
  p.f_eccentric = 1.8;
  p.l_pee0 = 0.9;
  p.nu_pee = 2.5;
  p.f_pee = 1.0;
  p.l_see0 = 0.045;
  p.du_see_nll = 0.1825;
  p.du_see_l = 0.073;
  p.df_see0 = 60.0;
  p.d_se = 0.3;
  p.r_se = 0.01;
  return p;
}

}  // namespace ped::muscles::test
