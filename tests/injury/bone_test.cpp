// Unit tests of injury/bone.cpp: beam-theory surface strain against hand calculations, section properties,
// the time-history assessment and the data files.
//
// Hand calculations use the AM50 femur tube of data/injury/bone.yaml (Do = 28 mm, Di = 14 mm) with
// E = 16.384 GPa, nu = 0.3:
//   A = pi (0.014^2 - 0.007^2) = 4.61814e-4 m^2,  I = pi (0.014^4 - 0.007^4)/4 = 2.82861e-8 m^4,
//   J = 2 I = 5.65722e-8 m^4,  Z = I/c = 2.02044e-6 m^3 (2020 mm^3 as in injury-metrics.md 4.4).
#include "injury/bone.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "engine/core/config.h"
#include "engine/core/error.h"
#include "tests/test_tmpdir.h"

namespace ped::injury {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kPi = std::numbers::pi;

BoneMaterial femur_bone() { return {"femur_cortical", 16.384e9, 0.3, 1800, "test"}; }
BoneSection femur_tube() { return tube_section("femur", 0.014, 0.007); }

TEST(BoneSection, TubeProperties) {
  const BoneSection s = femur_tube();
  EXPECT_NEAR(s.area_m2, 4.61814e-4, 1e-9);
  EXPECT_NEAR(s.iy_m4, 2.82861e-8, 1e-13);
  EXPECT_EQ(s.iy_m4, s.iz_m4);
  EXPECT_NEAR(s.j_m4, 5.65722e-8, 1e-13);
  EXPECT_NEAR(s.iy_m4 / s.a_m * 1e9, 2020.4, 0.1);  // Z [mm^3]
}

// Pure tension N = 10 kN: eps = N/(EA) = 1e4/(16.384e9 * 4.61814e-4) = 1.32164e-3 all round.
TEST(BoneStrain, PureTension) {
  const auto field = surface_strain(femur_tube(), femur_bone(), {1e4, 0, 0, 0}, 36);
  for (const auto& p : field) {
    EXPECT_NEAR(p.eps_axial, 1.32164e-3, 1e-8);
    EXPECT_NEAR(p.eps_max, 1.32164e-3, 1e-8);          // sigma_1 = sigma, sigma_2 = 0
    EXPECT_NEAR(p.eps_min, -0.3 * 1.32164e-3, 1e-8);   // Poisson contraction
  }
}

// Pure compression: the maximum principal strain is the Poisson expansion nu |eps|.
TEST(BoneStrain, PureCompressionGivesPoissonExpansion) {
  const StrainPeak p = max_principal_strain(femur_tube(), femur_bone(), {-1e4, 0, 0, 0});
  EXPECT_NEAR(p.at.eps_max, 0.3 * 1.32164e-3, 1e-8);
  EXPECT_NEAR(p.eps_axial_max, -1.32164e-3, 1e-8);
}

// Pure bending My = 458 N*m (Funk 2004 femur tolerance): eps = M c/(E I) = 458 * 0.014/(16.384e9 * 2.82861e-8)
// = 1.38357e-2 (1.38 % as in injury-metrics.md 4.5), tension at +z (theta = 90 deg), compression at -z.
TEST(BoneStrain, PureBendingAboutY) {
  const StrainPeak p = max_principal_strain(femur_tube(), femur_bone(), {0, 458, 0, 0});
  EXPECT_NEAR(p.at.eps_max, 1.38357e-2, 1e-6);
  EXPECT_NEAR(p.at.theta, kPi / 2, 1e-6);
  EXPECT_NEAR(p.eps_axial_max, 1.38357e-2, 1e-6);
  EXPECT_NEAR(p.eps_axial_min, -1.38357e-2, 1e-6);
  const SurfacePoint bottom = surface_point(femur_tube(), femur_bone(), {0, 458, 0, 0}, -kPi / 2);
  EXPECT_NEAR(bottom.eps_axial, -1.38357e-2, 1e-6);
  EXPECT_NEAR(bottom.eps_max, 0.3 * 1.38357e-2, 1e-6);
  // Neutral axis at theta = 0: no axial strain.
  EXPECT_NEAR(surface_point(femur_tube(), femur_bone(), {0, 458, 0, 0}, 0.0).eps_axial, 0.0, 1e-15);
}

// Mz > 0 compresses +y: the tension side is theta = 180 deg.
TEST(BoneStrain, PureBendingAboutZ) {
  const StrainPeak p = max_principal_strain(femur_tube(), femur_bone(), {0, 0, 458, 0});
  EXPECT_NEAR(p.at.eps_max, 1.38357e-2, 1e-6);
  EXPECT_NEAR(p.at.theta, kPi, 1e-6);
}

// Oblique moment: the resultant sqrt(My^2 + Mz^2) matters on a round section.
TEST(BoneStrain, ObliqueMomentOnATube) {
  const StrainPeak p = max_principal_strain(femur_tube(), femur_bone(), {0, 458 * 0.6, 458 * 0.8, 0});
  EXPECT_NEAR(p.at.eps_max, 1.38357e-2, 1e-6);
}

// Axial force and bending: N = -3 kN, My = 200 N*m:
//   -3e3/(E A) + 200 c/(E I) = -3.96492e-4 + 6.04178e-3 = 5.64529e-3 (tension face),
//   compression face -6.43827e-3.
TEST(BoneStrain, CompressionPlusBending) {
  const StrainPeak p = max_principal_strain(femur_tube(), femur_bone(), {-3e3, 200, 0, 0});
  EXPECT_NEAR(p.at.eps_max, 5.64529e-3, 1e-8);
  EXPECT_NEAR(p.eps_axial_min, -6.43827e-3, 1e-8);
}

// Pure torsion T = 100 N*m: tau = T c/J = 100 * 0.014/5.65722e-8 = 24.7471 MPa uniform; sigma_1,2 = +-tau,
// eps_1 = (1 + nu) tau/E = 1.96358e-3 everywhere (= gamma/2).
TEST(BoneStrain, PureTorsion) {
  for (const auto& p : surface_strain(femur_tube(), femur_bone(), {0, 0, 0, 100}, 24)) {
    EXPECT_NEAR(p.tau_pa, 24.7471e6, 1e2);
    EXPECT_NEAR(p.eps_max, 1.96358e-3, 1e-8);
    EXPECT_NEAR(p.eps_min, -1.96358e-3, 1e-8);
  }
}

// Bending 200 N*m plus torsion 100 N*m: sigma = E * 200 c/(E I) = 98.9885 MPa,
// tau = 24.7471 MPa, sigma_1,2 = sigma/2 +- sqrt((sigma/2)^2 + tau^2) = 104.8305 / -5.8420 MPa,
// eps_1 = (104.8305 + 0.3 * 5.8420)/16384 = 6.50532e-3.
TEST(BoneStrain, BendingPlusTorsion) {
  const StrainPeak p = max_principal_strain(femur_tube(), femur_bone(), {0, 200, 0, 100});
  EXPECT_NEAR(p.at.eps_max, 6.50532e-3, 1e-8);
  EXPECT_NEAR(p.at.theta, kPi / 2, 1e-6);
}

// Hollow ellipse a = 16, b = 12 mm, hole 8 x 6 mm (homothetic, k = 0.5):
//   A = pi (ab - ai bi) = 452.389 mm^2, Iy = pi/4 (a b^3 - ai bi^3) = 20 357.5 mm^4,
//   Iz = pi/4 (a^3 b - ai^3 bi) = 36 191.1 mm^4, J = pi a^3 b^3/(a^2 + b^2) (1 - k^4) = 52 115.3 mm^4.
// Torsion shear (Timoshenko & Goodier, elliptic shaft): largest at the ends of the minor axis,
// tau = 2T/(pi a b^2 (1 - k^4)) = 14.7366 MPa for T = 50 N*m; at the major-axis ends 2T/(pi a^2 b (1 - k^4))
// = 11.0524 MPa.
TEST(BoneSection, HomotheticHollowEllipse) {
  const BoneSection s = hollow_ellipse_section("ellipse", 0.016, 0.012, 0.008, 0.006);
  EXPECT_TRUE(s.exact_torsion);
  EXPECT_NEAR(s.area_m2 * 1e6, 452.389, 1e-3);
  EXPECT_NEAR(s.iy_m4 * 1e12, 20357.52, 1e-2);
  EXPECT_NEAR(s.iz_m4 * 1e12, 36191.15, 1e-2);
  EXPECT_NEAR(s.j_m4 * 1e12, 52115.25, 1e-2);
  const BoneMaterial m = femur_bone();
  EXPECT_NEAR(surface_point(s, m, {0, 0, 0, 50}, kPi / 2).tau_pa, 14.7366e6, 1e2);
  EXPECT_NEAR(surface_point(s, m, {0, 0, 0, 50}, 0).tau_pa, 11.0524e6, 1e2);
  // My bends about y: extreme fibre at z = b = 12 mm; eps = 100 * 0.012/(E Iy).
  const StrainPeak p = max_principal_strain(s, m, {0, 100, 0, 0});
  EXPECT_NEAR(p.at.eps_max, 100 * 0.012 / (16.384e9 * 20357.52e-12), 1e-8);
  // A non-homothetic hole is flagged as approximate torsion.
  EXPECT_FALSE(hollow_ellipse_section("e2", 0.016, 0.012, 0.010, 0.005).exact_torsion);
  // A circle as an ellipse equals the tube.
  const BoneSection c = hollow_ellipse_section("circle", 0.014, 0.014, 0.007, 0.007);
  EXPECT_NEAR(c.j_m4, femur_tube().j_m4, 1e-18);
  EXPECT_NEAR(c.iy_m4, femur_tube().iy_m4, 1e-18);
}

TEST(BoneSection, FromProperties) {
  const BoneSection t = femur_tube();
  const BoneSection p = section_from_properties("props", t.area_m2, t.iy_m4, t.iz_m4, t.j_m4, 0.014, 0.014);
  const SectionLoads f{-2000, 150, -80, 40};
  EXPECT_NEAR(max_principal_strain(p, femur_bone(), f).at.eps_max, max_principal_strain(t, femur_bone(), f).at.eps_max,
              1e-12);
}

TEST(BoneSection, RejectsImpossibleGeometry) {
  EXPECT_THAT([] { tube_section("femur", 0.014, 0.015); },
              ThrowsMessage<InputError>(HasSubstr(
                  "bone section 'femur': inner radius must be in [0, 0.014) m (below the outer radius), got 0.015 m")));
  EXPECT_THAT([] { tube_section("femur", -1, 0); },
              ThrowsMessage<InputError>(HasSubstr("bone section 'femur': outer radius must be > 0 m, got -1 m")));
  EXPECT_THAT([] { hollow_ellipse_section("e", 0.01, 0.01, 0.005, 0.0); },
              ThrowsMessage<InputError>(HasSubstr("inner semi-axes must both be 0 (solid) or both > 0")));
  EXPECT_THAT([] { section_from_properties("p", 1e-4, 1e-7, 1e-9, 1e-9, 0.01, 0.01); },
              ThrowsMessage<InputError>(HasSubstr("second moment Iy must be <= A*cz^2")));
  const BoneMaterial bad{"soft", 16e9, 0.6, 0, ""};
  EXPECT_THAT([&] { max_principal_strain(femur_tube(), bad, {}); },
              ThrowsMessage<InputError>(HasSubstr("bone material 'soft': Poisson's ratio must be in [0, 0.5), got 0.6")));
}

// Time history: the peak over time and circumference, the moment ratio and the fracture flag.
TEST(AssessBone, PeakAndFractureFlag) {
  SectionHistory h;
  for (int k = 0; k <= 100; ++k) {
    const double t = k * 1e-4;
    h.t_s.push_back(t);
    h.n_n.push_back(-1000);
    h.my_nm.push_back(400 * std::sin(kPi * t / 0.01));  // peak 400 N*m at 5 ms
    h.mz_nm.push_back(0);
  }
  const BoneAssessment a = assess_bone("femur", femur_tube(), femur_bone(), h, 0.015, 382, "Kerrigan 2003");
  // 400 N*m: -1000/(E A) + 400 c/(E I) = -1.32164e-4 + 1.20836e-2 = 1.19514e-2 < 1.5 %.
  EXPECT_NEAR(a.peak_strain, 1.19514e-2, 1e-7);
  EXPECT_NEAR(a.peak_strain_t_s, 0.005, 1e-12);
  EXPECT_NEAR(a.peak_moment_nm, 400, 1e-9);
  EXPECT_NEAR(a.moment_ratio, 400.0 / 382.0, 1e-12);
  EXPECT_FALSE(a.fracture);
  EXPECT_EQ(a.strain_t.size(), 101u);
  EXPECT_TRUE(assess_bone("femur", femur_tube(), femur_bone(), h, 0.011).fracture);

  SectionHistory bad = h;
  bad.mz_nm.pop_back();
  EXPECT_THAT([&] { assess_bone("femur", femur_tube(), femur_bone(), bad, 0.015); },
              ThrowsMessage<InputError>(HasSubstr("femur section 'femur': the channels have different lengths")));
}

// ---- data files ----

TEST(BoneData, DefaultFilesLoad) {
  const BoneData d = load_bone_data();
  const BoneSection& f = d.section("am50_femur_midshaft");
  EXPECT_NEAR(f.area_m2 * 1e6, 461.8, 0.05);  // injury-metrics.md 4.4
  EXPECT_NEAR(f.iy_m4 * 1e12, 28286, 1);
  EXPECT_EQ(f.material, "femur_cortical");
  EXPECT_EQ(f.tolerance, "femur");
  EXPECT_FALSE(f.source.empty());
  const BoneSection& t = d.section("am50_tibia_midshaft");
  EXPECT_NEAR(t.area_m2 * 1e6, 298.5, 0.05);
  EXPECT_NEAR(t.iy_m4 * 1e12, 14400, 1);
  EXPECT_NEAR(d.material("femur_cortical").youngs_modulus_pa, 16.384e9, 1);
  EXPECT_EQ(load_bone_sections().size(), d.sections.size());
  EXPECT_THAT([&] { d.section("pelvis"); },
              ThrowsMessage<InputError>(HasSubstr("bone section 'pelvis' is not defined (the sections are: "
                                                  "am50_femur_midshaft, am50_tibia_midshaft)")));

  const InjuryTolerances tol = load_tolerances();
  EXPECT_EQ(tol.bending_for("femur").moment_nm, 382);
  EXPECT_EQ(tol.bending_for("femur_3point").moment_nm, 458);
  EXPECT_EQ(tol.bending_for("tibia").moment_nm, 291);
  EXPECT_EQ(tol.bending_for("knee").moment_nm, 134);
  EXPECT_EQ(tol.fracture_strain, 0.015);
  for (const auto& b : tol.bending) EXPECT_FALSE(b.source.empty()) << b.name;
}

TEST(BoneData, ReportsBadFilesWithTheirLocation) {
  const ped::test::TempDir tmp;
  const std::string path = tmp / "bad_bone.yaml";
  {
    std::ofstream out(path);
    out << "materials:\n"
           "  cortical:\n"
           "    youngs_modulus_GPa: -3\n"
           "    poisson_ratio: 0.3\n"
           "    source: test\n"
           "sections:\n"
           "  s1:\n"
           "    shape: tube\n"
           "    outer_diameter_mm: 20\n"
           "    inner_diameter_mm: 25\n"
           "    material: bone\n"
           "    source: test\n";
  }
  try {
    load_bone_data(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_THAT(m, HasSubstr("bad_bone.yaml:3:25: materials.cortical.youngs_modulus_GPa: expected a number > 0 GPa"));
    EXPECT_THAT(m, HasSubstr("inner radius must be in [0, 0.01) m"));
    EXPECT_THAT(m, HasSubstr("no material 'bone' under 'materials'"));
  }
}

}  // namespace
}  // namespace ped::injury
