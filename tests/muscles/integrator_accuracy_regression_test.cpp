// Regression (not validation): the accuracy of the two integration paths on the piglet isometric contraction
// (tests/muscles/integrator_study.h), measured against the code's own tight CVODE solution (rtol 1e-10,
// dt = 2.5e-5 s), so there is no independent reference; the analytic part (Euler's order 1) is validated in
// integrator_convergence_test.cpp. Guards: CVODE (BDF, rtol 1e-6) stays far more accurate than Euler at the same
// physics step, and Euler's errors stay at their measured size.
// Measured at commit 94625e5: Euler 0.04106 N (dt 2e-4 s), 0.02051 N (dt 1e-4 s); CVODE 3.5e-5 N (dt 2e-4 s),
// 3.3e-5 N (dt 1e-4 s). Tolerances: Euler +-1 % (a fixed-step explicit path: any change is a change of the model
// or the step); CVODE below 1e-4 N (3x measured: the adaptive solver's error moves with the SUNDIALS version).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "tests/muscles/integrator_study.h"

namespace ped::muscles {
namespace {

using study::forces;
using study::max_error;

TEST(IntegratorAccuracyRegression, CvodeFarMoreAccurateThanEulerAtTheSameStep) {
  const std::vector<double> ref = study::reference();
  const double e4 = max_error(forces("euler", 2e-4), ref);
  const double e2 = max_error(forces("euler", 1e-4), ref);
  const double c2 = max_error(forces("cvode", 1e-4), ref);
  const double c4 = max_error(forces("cvode", 2e-4), ref);
  EXPECT_NEAR(e4, 0.04106, 0.01 * 0.04106);
  EXPECT_NEAR(e2, 0.02051, 0.01 * 0.02051);
  EXPECT_LT(c2, 1e-4);
  EXPECT_LT(c4, 1e-4);
  EXPECT_LT(c2, 0.01 * e2);  // CVODE far more accurate than Euler at the same step (measured 1/600) ...
  EXPECT_LT(c4, 0.01 * e4);
  EXPECT_LT(c4, e2);         // ... and even at twice the step
  RecordProperty("euler_error_N_dt2e-4", std::to_string(e4));
  RecordProperty("euler_error_N_dt1e-4", std::to_string(e2));
  RecordProperty("cvode_error_N_dt1e-4", std::to_string(c2));
  RecordProperty("cvode_error_N_dt2e-4", std::to_string(c4));
  std::printf("max |dF| [N]: Euler dt 2e-4 %.4g, 1e-4 %.4g; CVODE dt 2e-4 %.3g, 1e-4 %.3g\n", e4, e2, c4, c2);
}

}  // namespace
}  // namespace ped::muscles
