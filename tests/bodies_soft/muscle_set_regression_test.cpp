// Regression (not validation): the masses of the AM50 leg-muscle volumes at the default resolution, upright, as
// this code computed them and docs/soft-muscles.md ("Mass bookkeeping") quotes them. There is no independent
// reference for these numbers (the belly lengths are scaled by the code's path-length ratio, the carrier sections
// are the code's floors); a change here is either intended (update the docs and these values in the same
// reviewed change) or a defect in the meshing, the scaling or the mass attribution.
// Reference values measured at commit 94625e5 (right leg: 4.6278 kg = femur 2.9864 + tibia 1.5933 + foot 0.0481 kg,
// bellies 3.6446 kg; left leg 4.6278 kg); tolerance 1e-3 kg on each (the docs give 3 decimals, 2 for the bellies).
#include "bodies/soft/muscle_set.h"

#include <gtest/gtest.h>

using namespace ped::bodies::soft;

namespace {

const MuscleLibrary& lib() {
  static const MuscleLibrary l = load_muscle_library();
  return l;
}

}  // namespace

TEST(LegMusclesRegression, DefaultResolutionMassesAsDocumented) {
  const LegMuscles set = build_leg_muscles(lib(), lib().standin, reference_poses(lib().standin), lib().mesh, "rl");
  const MassReport r = mass_report(set.volumes);
  double belly = 0.0;
  for (const auto& v : set.volumes)
    if (v.side == 'r') belly += 1060.0 * v.hill.pcsa * v.hill.l_opt;
  EXPECT_NEAR(belly, 3.6446, 1e-3);  // docs: 3.64 kg (3438 cm^3)
  EXPECT_NEAR(r.right, 4.628, 1e-3);
  EXPECT_NEAR(r.left, 4.628, 1e-3);
  EXPECT_NEAR(r.by_frame.at("femur_r"), 2.986, 1e-3);
  EXPECT_NEAR(r.by_frame.at("tibia_r"), 1.593, 1e-3);
  EXPECT_NEAR(r.by_frame.at("foot_r"), 0.048, 1e-3);
  RecordProperty("soft_mass_right_kg", std::to_string(r.right));
  RecordProperty("belly_mass_right_kg", std::to_string(belly));
  RecordProperty("femur_r_kg", std::to_string(r.by_frame.at("femur_r")));
  RecordProperty("tibia_r_kg", std::to_string(r.by_frame.at("tibia_r")));
  RecordProperty("foot_r_kg", std::to_string(r.by_frame.at("foot_r")));
  RecordProperty("soft_mass_left_kg", std::to_string(r.left));
}
