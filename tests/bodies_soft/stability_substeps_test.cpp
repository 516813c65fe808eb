// Unit tests (not validation: arithmetic and input errors, no outside reference) of bodies/soft/stability.h:
// the sub-step count for a step, the tendon carrier softened to a given stable step, and the safety-factor error.
// Moved out of stability_test.cpp (validation) unchanged.
#include "bodies/soft/stability.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "engine/core/error.h"
#include "tests/bodies_soft/test_models.h"

using Vec3 = Eigen::Vector3d;
using namespace ped::bodies::soft;
using soft_test::one_tet;

namespace {

const TissueMaterial kMuscle{"belly", 22350.0, 0.49, 1060.0};

}  // namespace

TEST(StableStep, SubstepsAndCapping) {
  EXPECT_EQ(substeps_for(1e-4, 2.5e-5), 4);  // exact multiple: no extra step
  EXPECT_EQ(substeps_for(1e-4, 2.4e-5), 5);
  EXPECT_EQ(substeps_for(1e-4, 1.0), 1);
  EXPECT_THROW(substeps_for(0.0, 1e-5), ped::InputError);
  // Tendon carrier: softened so that its stable step on the same element is dt exactly; a stable material is
  // left unchanged.
  const double a = 0.003;
  const TetMesh m = one_tet(Vec3(0, 0, 0), Vec3(a, 0, 0), Vec3(a, a, 0), Vec3(a, a, a));
  const TissueMaterial tendon{"tendon", 1.2e9, 0.45, 1220.0};
  const TissueMaterial capped = capped_for_step(tendon, stable_step(m, tendon, 0.9), 1e-4);
  EXPECT_NEAR(stable_step(m, capped, 0.9).dt_stable, 1e-4, 1e-15);
  EXPECT_DOUBLE_EQ(capped.nu, tendon.nu);
  EXPECT_DOUBLE_EQ(capped.rho, tendon.rho);
  EXPECT_DOUBLE_EQ(capped_for_step(kMuscle, stable_step(m, kMuscle, 0.9), 1e-5).E, kMuscle.E);
  try {
    stable_step(m, kMuscle, 1.2);
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("stable time step: safety factor must be in (0, 1], got 1.2"));
  }
}
