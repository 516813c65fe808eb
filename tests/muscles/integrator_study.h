// The integrator study shared by integrator_convergence_test.cpp (validation: the observed order of forward
// Euler) and integrator_accuracy_regression_test.cpp (regression: the measured errors): piglet isometric
// contraction (Günther 2007 / Kleinbach 2017 set-up h100), STIM step at 0.1 s, 0.3 s simulated, F_MTC [N] on the
// common 1 ms output grid.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "muscles/rig.h"

namespace ped::muscles::study {

inline std::vector<double> forces(const std::string& integrator, double dt, double rtol = 1e-6) {
  char dt_s[32], rtol_s[32];
  std::snprintf(dt_s, sizeof dt_s, "%.17g", dt);
  std::snprintf(rtol_s, sizeof rtol_s, "%.17g", rtol);
  const std::string rig = std::string(PED_SOURCE_DIR) + "/data/muscles/rigs/piglet_isometric.yaml";
  const RigSpec s = load_rig(rig, {"duration=0.3", "integrator=" + integrator, std::string("dt=") + dt_s,
                                   std::string("rtol=") + rtol_s});
  const RigResult r = run_rig(s);
  EXPECT_EQ(r.status, "normal termination");
  std::vector<double> f;
  for (const auto& o : r.rows) f.push_back(o.f_mtc);
  return f;
}

/// max |a - ref| [N] over the common grid.
inline double max_error(const std::vector<double>& a, const std::vector<double>& ref) {
  EXPECT_EQ(a.size(), ref.size());
  double e = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), ref.size()); ++i) e = std::max(e, std::fabs(a[i] - ref[i]));
  return e;
}

/// The reference: CVODE with rtol 1e-10 at dt = 2.5e-5 s.
inline std::vector<double> reference() { return forces("cvode", 2.5e-5, 1e-10); }

}  // namespace ped::muscles::study
