// Validation of the neck's moment-angle law (data/bodies/am50/joints.yaml neck_lower, neck_upper) against the points
// it was built from. The two neck joints are in series: the whole-neck moment at a head angle theta relative to the
// torso is the law of each joint at theta / 2 (both joints carry the same law, checked here).
//   - Hybrid III neck pendulum corridors (49 CFR 572.33(b)(1), from the volunteer and PMHS responses of Mertz &
//     Patrick 1971, SAE 710855): flexion moment 88-108 N·m with head rotation 64-78 deg, extension 52-69 N·m with
//     81-106 deg; the law goes through the corridors' upper corners (108 N·m at 78 deg, 69 N·m at 106 deg; an
//     UNCONFIRMED pairing of two dynamic peaks as one quasi-static point, see joints.yaml). Tolerance 1 N·m (the
//     data file's m_rom_Nm rounded to 0.1 N·m).
//   - Bishop et al. 1994 (Clin Biomech 9:193-198, volunteers, slow loading, abstract): tolerable moments below
//     10 N·m in flexion, extension and lateral bending; the law stays below 10 N·m up to half the voluntary range
//     of motion (anatomy-am50.md §1.6: flexion 60, extension 70, lateral 45 deg) where it starts to stiffen.
#include <gtest/gtest.h>

#include "bodies/load.h"
#include "bodies/passive.h"
#include "engine/core/units.h"

namespace ped::bodies {
namespace {

using units::deg;

const PassiveLaw& law_of(const BodyModel& m, const std::string& coordinate) {
  const auto [j, k] = m.coordinate(coordinate);
  EXPECT_GE(j, 0) << coordinate;
  return m.joints[static_cast<std::size_t>(j)].coords[static_cast<std::size_t>(k)].law;
}

/// Whole-neck moment magnitude at head angle theta [rad] (flexion, lateral: positive; extension: negative).
double neck_moment(const BodyModel& m, const std::string& axis, double theta) {
  const double lower = passive_elastic(law_of(m, "neck_lower_" + axis), 0.5 * theta);
  const double upper = passive_elastic(law_of(m, "neck_upper_" + axis), 0.5 * theta);
  EXPECT_NEAR(lower, upper, 1e-12) << axis << ": the two neck joints carry different laws";
  return std::abs(lower);
}

TEST(NeckValidation, FlexionAndExtensionGoThroughTheHybridIIICorridorCorners) {
  const BodyModel m = load_body_model(am50_directory());
  EXPECT_NEAR(neck_moment(m, "flexion", 78.0 * deg), 108.0, 1.0);    // 49 CFR 572.33(b)(1), flexion
  EXPECT_NEAR(neck_moment(m, "flexion", -106.0 * deg), 69.0, 1.0);   // 49 CFR 572.33(b)(1), extension
}

TEST(NeckValidation, RelaxedNeckBelowBishop1994ToleratedMoment) {
  const BodyModel m = load_body_model(am50_directory());
  EXPECT_LT(neck_moment(m, "flexion", 30.0 * deg), 10.0);
  EXPECT_LT(neck_moment(m, "flexion", -35.0 * deg), 10.0);
  EXPECT_LT(neck_moment(m, "lateral", 22.5 * deg), 10.0);
  EXPECT_LT(neck_moment(m, "lateral", -22.5 * deg), 10.0);
}

TEST(NeckValidation, StiffensProgressivelyUpToTheImpactRangeAndTheBackstopLiesBeyond) {
  const BodyModel m = load_body_model(am50_directory());
  for (const std::string c : {"neck_lower_flexion", "neck_lower_lateral", "neck_lower_rotation", "neck_upper_flexion",
                              "neck_upper_lateral", "neck_upper_rotation"}) {
    const auto [j, k] = m.coordinate(c);
    const Coordinate& co = m.joints[static_cast<std::size_t>(j)].coords[static_cast<std::size_t>(k)];
    ASSERT_TRUE(co.law.has_progressive_stops) << c;
    const ProgressiveStops& s = co.law.progressive_stops;
    EXPECT_GE(co.hi, s.hi_rom + 20.0 * deg - 1e-12) << c << ": the rigid backstop is less than 20 deg beyond the impact range";
    EXPECT_LE(co.lo, s.lo_rom - 20.0 * deg + 1e-12) << c << ": the rigid backstop is less than 20 deg beyond the impact range";
    double k_prev = 0.0;  // |stiffness| grows from neutral to the range of motion on both sides
    for (double f = 0.0; f <= 1.0; f += 0.05) {
      const double k_hi = -passive_stiffness(co.law, f * s.hi_rom), k_lo = -passive_stiffness(co.law, f * s.lo_rom);
      EXPECT_GE(k_hi, k_prev - 1e-9) << c << " at " << f * s.hi_rom;
      EXPECT_GE(k_lo, 0.0) << c;
      k_prev = k_hi;
    }
  }
}

}  // namespace
}  // namespace ped::bodies
