// Unit tests of the vehicle model loader: the shipped generic vehicles, unit conversion, and the messages of
// every kind of bad input (file:line:column, key path, constraint).
#include "vehicles/model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "engine/core/units.h"

using namespace ped::vehicles;
using ::testing::HasSubstr;
namespace units = ped::units;

namespace {

const char* kBase = R"(template: generic_zoned_front
name: t
profile:
  - {x_mm: 50, z_mm: 200, label: spoiler_bottom}
  - {x_mm: 20, z_mm: 250, label: spoiler}
  - {x_mm: 10, z_mm: 350, label: spoiler_top}
  - {x_mm: 0, z_mm: 500, label: bumper_centre}
  - {x_mm: 10, z_mm: 600, label: bumper_top}
  - {x_mm: 200, z_mm: 750, label: ble}
  - {x_mm: 1200, z_mm: 950, label: bonnet_rear}
  - {x_mm: 1800, z_mm: 1350, label: windscreen_top}
  - {x_mm: 2500, z_mm: 1400, label: roof_end}
dimensions:
  spoiler_height_mm: {value: 250, source: s}
  bumper_centre_height_mm: {value: 500, source: s}
  ble_height_mm: {value: 750, source: s}
  bumper_lead_mm: {value: 200, source: s}
  bonnet_length_mm: {value: 1000, source: s}
  bonnet_angle_deg: {value: 11.31, source: s}
  windscreen_angle_deg: {value: 33.69, source: s}
  roof_height_mm: {value: 1350, source: s}
laws:
  soft:
    reference_width_mm: 100
    loading_mm_kN: [[0, 0], [10, 1.0], [50, 3.0]]
    unloading_stiffness_kN_per_mm: 0.5
    damping_Ns_per_m: 50
    friction: 0.3
    source: s
zones:
  - {name: front, from: spoiler_bottom, to: bumper_top, width_mm: 1500, thickness_mm: 200, law: soft}
  - {name: bonnet, from: bumper_top, to: bonnet_rear, width_mm: 1500, thickness_mm: 200, law: soft}
  - {name: windscreen, from: bonnet_rear, to: windscreen_top, width_mm: 1200, thickness_mm: 200, law: soft}
)";

std::string problems(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_vehicle(text, "t.yaml", overrides);
  } catch (const ped::InputError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

}  // namespace

TEST(VehicleModel, ParsesAndConvertsToSi) {
  const VehicleModel m = parse_vehicle(kBase, "t.yaml");
  EXPECT_EQ(m.name, "t");
  EXPECT_EQ(m.template_name, "generic_zoned_front");
  ASSERT_EQ(m.zones.size(), 3u);
  EXPECT_EQ(m.zones[1].first_segment, 4);
  EXPECT_EQ(m.zones[1].last_segment, 5);
  EXPECT_DOUBLE_EQ(m.zones[2].y_min, -0.6);
  EXPECT_DOUBLE_EQ(m.zones[2].thickness, 0.2);
  const ContactLaw& l = m.law_of(1);
  // Impactor force / reference width: 1 kN / 0.1 m = 1e4 N/m at 10 mm.
  EXPECT_DOUBLE_EQ(l.loading[1].delta, 0.010);
  EXPECT_DOUBLE_EQ(l.loading[1].q, 1.0e4);
  EXPECT_DOUBLE_EQ(l.unloading_stiffness, 0.5e6 / 0.1);
  EXPECT_DOUBLE_EQ(l.damping, 500.0);
  EXPECT_DOUBLE_EQ(l.friction, 0.3);
  EXPECT_FALSE(m.dynamics.has_value());
  EXPECT_NEAR(m.dimensions.bonnet_angle, std::atan2(0.2, 1.0), 1e-12);
  EXPECT_EQ(m.zone_index("bonnet"), 1);
  try {
    (void)m.zone_index("roof");
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("vehicle 't' has no zone 'roof' (its zones are: front, bonnet, windscreen)"));
  }
}

TEST(VehicleModel, ShippedVehiclesLoadAndTheirProfilesCarryTheDeclaredDimensions) {
  struct Expect {
    const char* name;
    double bumper_mm, ble_mm, bonnet_deg, screen_deg;
    double bumper_lo, bumper_hi, ble_lo, ble_hi;  // plausibility ranges, tb024-and-pedestrian-data.md §1.5
                                                  // (placeholder sanity ranges there, not TB024 values) [mm]
  };
  const Expect cases[] = {{"fcr", 500, 750, 12, 30, 450, 550, 700, 800},
                          {"rds", 430, 640, 9, 24, 400, 500, 600, 700},
                          {"mpv", 500, 870, 18, 35, 450, 550, 800, 950},
                          {"suv", 580, 1030, 7, 35, 500, 650, 950, 1100}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const VehicleModel m = load_vehicle(vehicle_file(c.name));
    EXPECT_EQ(m.name, c.name);
    EXPECT_THAT(m.status, HasSubstr("placeholder"));
    const Profile& p = m.profile;
    EXPECT_NEAR(p.point(p.find("bumper_centre")).y(), c.bumper_mm * units::mm, 1e-12);
    EXPECT_NEAR(p.point(p.find("bumper_centre")).x(), 0.0, 1e-12);  // the front-most point
    EXPECT_NEAR(p.point(p.find("ble")).y(), c.ble_mm * units::mm, 1e-12);
    EXPECT_NEAR(m.dimensions.bumper_centre_height, c.bumper_mm * units::mm, 1e-12);
    EXPECT_NEAR(m.dimensions.ble_height, c.ble_mm * units::mm, 1e-12);
    EXPECT_NEAR(m.dimensions.bonnet_angle, c.bonnet_deg * units::deg, 0.05 * units::deg);
    EXPECT_NEAR(m.dimensions.windscreen_angle, c.screen_deg * units::deg, 0.05 * units::deg);
    // The loaded model's heights inside the class's plausibility range [mm] (not the table's own numbers).
    EXPECT_GE(m.dimensions.bumper_centre_height / units::mm, c.bumper_lo);
    EXPECT_LE(m.dimensions.bumper_centre_height / units::mm, c.bumper_hi);
    EXPECT_GE(m.dimensions.ble_height / units::mm, c.ble_lo);
    EXPECT_LE(m.dimensions.ble_height / units::mm, c.ble_hi);
    // The TB024 zone split, plus the rigid parts.
    for (const char* z : {"spoiler", "bumper", "ble", "bonnet", "windscreen", "a_pillar_left", "a_pillar_right", "roof_edge"})
      EXPECT_NO_THROW((void)m.zone_index(z)) << z;
    EXPECT_TRUE(m.law_of(m.zone_index("roof_edge")).rigid);
    EXPECT_TRUE(m.law_of(m.zone_index("a_pillar_left")).rigid);
    EXPECT_FALSE(m.law_of(m.zone_index("bonnet")).rigid);
    // Zones follow each other along the profile: bumper starts where the spoiler ends, and so on.
    EXPECT_EQ(m.zones[static_cast<std::size_t>(m.zone_index("bumper"))].first_segment,
              m.zones[static_cast<std::size_t>(m.zone_index("spoiler"))].last_segment + 1);
    EXPECT_EQ(m.zones[static_cast<std::size_t>(m.zone_index("bonnet"))].first_segment,
              m.zones[static_cast<std::size_t>(m.zone_index("ble"))].last_segment + 1);
    EXPECT_EQ(m.zones[static_cast<std::size_t>(m.zone_index("windscreen"))].first_segment,
              m.zones[static_cast<std::size_t>(m.zone_index("bonnet"))].last_segment + 1);
  }
  // Order of the classes: the SUV front is the highest, the roadster the lowest.
  EXPECT_GT(load_vehicle(vehicle_file("suv")).dimensions.ble_height, load_vehicle(vehicle_file("mpv")).dimensions.ble_height);
  EXPECT_LT(load_vehicle(vehicle_file("rds")).dimensions.ble_height, load_vehicle(vehicle_file("fcr")).dimensions.ble_height);
}

TEST(VehicleModel, ReportsBadTemplateAndUnknownKeysWithFileLineColumn) {
  const std::string msg = problems(replace(replace(kBase, "template: generic_zoned_front", "template: mesh"), "name: t\n", "name: t\ncolour: red\n"));
  EXPECT_THAT(msg, HasSubstr("t.yaml:1:11: template: expected one of generic_zoned_front, found 'mesh'"));
  EXPECT_THAT(msg, HasSubstr("t.yaml:3:1: colour: unknown key"));
}

TEST(VehicleModel, ReportsDimensionsTheProfileDoesNotHave) {
  EXPECT_THAT(problems(kBase, {"dimensions.ble_height_mm.value=700"}),
              HasSubstr("--set dimensions.ble_height_mm.value=700: dimensions.ble_height_mm.value: declared 700 mm, but the profile gives 750.0 mm"));
  EXPECT_THAT(problems(replace(kBase, "bonnet_angle_deg: {value: 11.31", "bonnet_angle_deg: {value: 12.5")),
              HasSubstr("t.yaml:19:29: dimensions.bonnet_angle_deg.value: declared 12.5 deg, but the profile gives 11.31 deg"));
}

TEST(VehicleModel, ReportsBadLawsAndZones) {
  EXPECT_THAT(problems(kBase, {"laws.soft.loading_mm_kN=[[0, 0], [10, 1.0], [50, 0.5]]"}),
              HasSubstr("laws.soft: vehicle 't' law 'soft': the last loading segment must rise"));
  EXPECT_THAT(problems(kBase, {"laws.soft.reference_width_mm=0"}),
              HasSubstr("laws.soft.reference_width_mm: expected a number > 0 mm, found 0"));
  const std::string zones = problems(replace(replace(replace(kBase, "from: spoiler_bottom", "from: nose"), "law: soft}\n  - {name: windscreen", "law: hard}\n  - {name: windscreen"), "width_mm: 1200, thickness_mm: 200", "width_mm: 1200, thickness_mm: -5"));
  EXPECT_THAT(zones, HasSubstr("t.yaml:31:25: zones[0].from: no profile point is labelled 'nose'"));
  EXPECT_THAT(zones, HasSubstr("zones[1].law: expected one of soft, found 'hard'"));
  EXPECT_THAT(zones, HasSubstr("zones[2].thickness_mm: expected a number > 0 mm, found -5"));
  const std::string overlap = problems(replace(kBase, "width_mm: 1200, thickness_mm: 200, law: soft}\n",
      "width_mm: 1200, thickness_mm: 200, law: soft}\n  - {name: pillar, from: bonnet_rear, to: windscreen_top, y_range_mm: [500, 700], thickness_mm: 100, law: soft}\n"));
  EXPECT_THAT(overlap, HasSubstr("zones[3].name: zone 'pillar' overlaps zone 'windscreen'"));
  EXPECT_THAT(problems(replace(kBase, "from: spoiler_bottom, to: bumper_top", "from: spoiler_top, to: spoiler")),
              HasSubstr("zones[0].to: 'spoiler' (point 1) must come after 'spoiler_top' (point 2) along the profile"));
}

TEST(VehicleModel, ReportsABadProfileAtTheProfileKey) {
  const std::string msg = problems(replace(kBase, "{x_mm: 0, z_mm: 500, label: bumper_centre}", "{x_mm: 5, z_mm: 500, label: bumper_centre}"));
  EXPECT_THAT(msg, HasSubstr("t.yaml:4:3: profile: vehicle 't': the front-most profile point must be at x = 0 mm"));
  EXPECT_THAT(problems(replace(kBase, "label: ble}", "label: hood_edge}")),
              HasSubstr("profile: vehicle 't': the profile has no point labelled 'ble' (needed for the vehicle dimensions)"));
}

TEST(VehicleModel, ReadsOptionalDynamics) {
  const std::string text = std::string(kBase) + R"(dynamics:
  mass_kg: 1200
  inertia_kgm2: [500, 2000, 2200]
  com_mm: [1500, 0, 550]
  mount:
    stiffness_N_per_m: [1e6, 1e6, 1e6]
    damping_Ns_per_m: [1e4, 1e4, 1e4]
    rot_stiffness_Nm_per_rad: [1e6, 1e6, 1e6]
    rot_damping_Nms_per_rad: [1e4, 1e4, 1e4]
)";
  const VehicleModel m = parse_vehicle(text, "t.yaml");
  ASSERT_TRUE(m.dynamics.has_value());
  EXPECT_DOUBLE_EQ(m.dynamics->mass, 1200.0);
  EXPECT_DOUBLE_EQ(m.dynamics->inertia(1, 1), 2000.0);
  EXPECT_DOUBLE_EQ(m.dynamics->com.x(), 1.5);
  EXPECT_DOUBLE_EQ(m.dynamics->mount_stiffness.z(), 1e6);
  EXPECT_THAT(problems(text, {"dynamics.mass_kg=-1"}), HasSubstr("dynamics.mass_kg: expected a number > 0 kg, found -1"));
  EXPECT_THAT(problems(text, {"dynamics.com_mm=[1, 2]"}), HasSubstr("dynamics.com_mm: expected a list of at least 3 numbers, found 2"));
}
