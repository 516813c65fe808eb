// Validation of the time integration against an analytic property: the forward-Euler path (as the LS-DYNA umat41)
// converges with observed order ≈ 1, the order of the explicit Euler method (Hairer, Nørsett & Wanner, Solving
// Ordinary Differential Equations I, 2nd ed., Springer 1993, §II.3: a one-step method of order p has global error
// O(dt^p); explicit Euler has p = 1). Case: piglet isometric contraction (Günther 2007 / Kleinbach 2017 set-up
// h100), STIM step at 0.1 s, 0.3 s simulated; error = max |F_MTC - F_ref| [N] on the common 1 ms output grid
// (tests/muscles/integrator_study.h). Reference: CVODE with rtol 1e-10 at dt = 2.5e-5 s, converged far below the
// Euler errors (integrator_accuracy_regression_test.cpp). Euler at dt = 2e-4, 1e-4, 5e-5 s.
// Tolerance: observed order log2(e(dt) / e(dt/2)) in [0.8, 1.2] (dimensionless) for both halvings.
// The measured error sizes (Euler and CVODE) are the code's own output: they are pinned in the regression test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "tests/muscles/integrator_study.h"

namespace ped::muscles {
namespace {

using study::forces;
using study::max_error;

TEST(IntegratorConvergence, EulerIsFirstOrder) {
  const std::vector<double> ref = study::reference();
  const double e4 = max_error(forces("euler", 2e-4), ref);
  const double e2 = max_error(forces("euler", 1e-4), ref);
  const double e1 = max_error(forces("euler", 5e-5), ref);
  const double p1 = std::log2(e4 / e2), p2 = std::log2(e2 / e1);
  EXPECT_GT(p1, 0.8);
  EXPECT_LT(p1, 1.2);
  EXPECT_GT(p2, 0.8);
  EXPECT_LT(p2, 1.2);
  RecordProperty("euler_order_2e-4_1e-4", std::to_string(p1));
  RecordProperty("euler_order_1e-4_5e-5", std::to_string(p2));
  std::printf("Euler max |dF| [N]: dt 2e-4 %.4g, 1e-4 %.4g, 5e-5 %.4g (orders %.3f, %.3f)\n", e4, e2, e1, p1, p2);
}

}  // namespace
}  // namespace ped::muscles
