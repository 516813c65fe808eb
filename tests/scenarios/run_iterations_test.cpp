// Regression of a README claim about our own code (not validation): the rigid paper case on bullet with
// simulation.solver_iterations = 20 instead of the default 50 changes HIC15 by +0.22 % and the head impact time by
// less than 1e-5 s (measured at 27f3a52). Tolerances: HIC15 within 0.5 %, head impact time within 2e-5 s, WAD
// within 1 mm.
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/run.h"
#include "tests/scenarios/sim_fixture.h"

using namespace ped::scenarios;

TEST(SolverIterations, TwentyIterationsKeepThePaperCasesHeadlineNumbers) {
  const auto run_it = [](int n) {
    return run_scenario(test::scenario("paper-fcr-20kmh.yaml", {"body.soft_muscles=false", "simulation.backend=bullet",
                                                                  "simulation.solver_iterations=" + std::to_string(n)}),
                        nullptr);
  };
  const RunResult a = run_it(50), b = run_it(20);
  ASSERT_TRUE(a.ok() && b.ok()) << a.reason << b.reason;
  ASSERT_TRUE(a.head && b.head && a.vehicle && b.vehicle && a.vehicle->head_impact_time_s && b.vehicle->head_impact_time_s);
  const double h50 = a.head->assessment.hic15.value, h20 = b.head->assessment.hic15.value;
  std::printf("HIC15 %.4g (50) -> %.4g (20), %+.3f %%; HIT %.6f -> %.6f s\n", h50, h20, 100 * (h20 - h50) / h50,
              *a.vehicle->head_impact_time_s, *b.vehicle->head_impact_time_s);
  EXPECT_LT(std::abs(h20 - h50) / h50, 0.005);
  EXPECT_LT(std::abs(*a.vehicle->head_impact_time_s - *b.vehicle->head_impact_time_s), 2e-5);
  EXPECT_LT(std::abs(*a.vehicle->wad_head_m - *b.vehicle->wad_head_m), 1e-3);
}
