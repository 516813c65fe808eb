// Long-bone loading: surface strain of a cortical cross-section from its section forces by beam theory,
// its maximum principal strain (torsion shear included), and a fracture flag against a threshold.
//
// Frame and signs (shared/reference/injury-metrics.md section 4.5): x along the bone axis, (y, z) the
// principal centroidal axes of the section, right-handed. N > 0 is tension; a positive My (about +y) puts
// +z in tension; a positive Mz (about +z) puts +y in compression; T is the torsion about +x. Then
//     eps_xx(y, z) = N/(E A) + My z/(E Iy) - Mz y/(E Iz)
// on the outer surface (y, z) = (a cos(theta), b sin(theta)). Torsion shear on the outer boundary, from the
// Saint-Venant solution of an elliptic (or circular) section with a homothetic hole:
//     tau(theta) = 2 T a^2 b^2 / (J (a^2 + b^2)) * sqrt(y^2/a^4 + z^2/b^4)
// (= T r/J for a tube, exact); for a hole that is not homothetic, or a section given by its properties, the
// same formula with the given J is an approximation (documented in docs/injury.md). Transverse shear is
// neglected (zero at the extreme fibres). With sigma = E eps_xx (plane stress, isotropic, linear elastic):
//     sigma_1,2 = sigma/2 +- sqrt((sigma/2)^2 + tau^2),   eps_1 = (sigma_1 - nu sigma_2)/E.
// On a compressed face without torsion eps_1 = -nu eps_xx > 0 (Poisson expansion), as an FE "maximum
// principal strain" reports it. Valid while the bone is linear elastic (up to about 1/3 of the ultimate
// strain, Funk et al. 2004); beyond it beam theory underestimates the strain.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace ped::injury {

/// Linear-elastic cortical bone.
struct BoneMaterial {
  std::string name;
  double youngs_modulus_pa = 0;  ///< Young's modulus E [Pa]
  double poisson_ratio = 0.3;    ///< Poisson's ratio nu [-]
  double density_kg_m3 = 0;      ///< density rho [kg/m^3] (informative)
  std::string source;
};

enum class SectionShape { tube, hollow_ellipse, properties };

/// A long-bone cross-section (SI). Build it with tube_section(), hollow_ellipse_section() or
/// section_from_properties(); validate_section() checks it.
struct BoneSection {
  std::string name;
  SectionShape shape = SectionShape::tube;
  double area_m2 = 0;  ///< cortical area A [m^2]
  double iy_m4 = 0;    ///< second moment about y, integral of z^2 dA [m^4]
  double iz_m4 = 0;    ///< second moment about z, integral of y^2 dA [m^4]
  double j_m4 = 0;     ///< Saint-Venant torsion constant J [m^4]
  double a_m = 0;      ///< outer semi-axis along y [m]
  double b_m = 0;      ///< outer semi-axis along z [m]
  bool exact_torsion = true;  ///< false when tau(theta) is the elliptic approximation (see the header)
  std::string material;       ///< name of a BoneMaterial (data/injury/bone.yaml)
  std::string tolerance;      ///< name of a bending tolerance (data/injury/tolerances.yaml)
  std::string status;         ///< e.g. "illustrative"
  std::string source;
};

/// Circular tube of outer radius `ro_m` and inner radius `ri_m` [m] (0 <= ri < ro).
BoneSection tube_section(const std::string& name, double ro_m, double ri_m);
/// Hollow ellipse: outer semi-axes a (along y), b (along z) and inner ai, bi [m] (inside the outer one).
BoneSection hollow_ellipse_section(const std::string& name, double a_m, double b_m, double ai_m, double bi_m);
/// From properties: A [m^2], Iy, Iz, J [m^4] and the extreme-fibre semi-axes cy, cz [m].
BoneSection section_from_properties(const std::string& name, double area_m2, double iy_m4, double iz_m4, double j_m4,
                                    double cy_m, double cz_m);
void validate_section(const BoneSection& s);
void validate_material(const BoneMaterial& m);

/// Section forces [N, N*m] in the section frame above.
struct SectionLoads {
  double n = 0;   ///< axial force N [N], tension > 0
  double my = 0;  ///< bending moment My [N*m]
  double mz = 0;  ///< bending moment Mz [N*m]
  double t = 0;   ///< torsion T [N*m]
};

/// Strain state at one outer-surface point.
struct SurfacePoint {
  double theta = 0;     ///< parametric angle [rad]: (y, z) = (a cos, b sin)
  double y_m = 0, z_m = 0;
  double eps_axial = 0; ///< axial strain eps_xx [-]
  double tau_pa = 0;    ///< torsion shear stress [Pa]
  double eps_max = 0;   ///< maximum principal strain eps_1 [-]
  double eps_min = 0;   ///< minimum in-plane principal strain eps_2 [-]
};

/// The strain field at `points` equally spaced angles around the outer surface.
std::vector<SurfacePoint> surface_strain(const BoneSection& s, const BoneMaterial& m, const SectionLoads& f,
                                         std::size_t points = 360);
/// Strain state at one angle.
SurfacePoint surface_point(const BoneSection& s, const BoneMaterial& m, const SectionLoads& f, double theta);

/// The largest maximum principal strain around the circumference (sampled at 90 angles, 4 deg apart, then refined
/// by golden-section search to 1e-7 rad), with the axial extremes.
struct StrainPeak {
  SurfacePoint at;           ///< where eps_1 is largest
  double eps_axial_max = 0;  ///< largest eps_xx around the circumference [-]
  double eps_axial_min = 0;  ///< smallest eps_xx [-]
};
StrainPeak max_principal_strain(const BoneSection& s, const BoneMaterial& m, const SectionLoads& f);

/// Section-force time histories [s, N, N*m] (t may be empty for a single state). `t_nm` may be empty.
struct SectionHistory {
  std::vector<double> t_s, n_n, my_nm, mz_nm, t_nm;
};

/// Time-history assessment of one bone section.
struct BoneAssessment {
  std::string bone;      ///< "femur", "tibia"
  std::string section;   ///< section name
  std::string material;  ///< material name
  double fracture_strain = 0;     ///< threshold on eps_1 [-]
  double tolerance_moment_nm = 0; ///< bending tolerance [N*m] (0 if none)
  std::string tolerance_source;
  double peak_strain = 0;         ///< max over time and circumference of eps_1 [-]
  double peak_strain_t_s = 0;
  double peak_strain_theta_rad = 0;
  double peak_axial_strain = 0;   ///< max over time of eps_xx (tension) [-]
  double min_axial_strain = 0;    ///< min over time of eps_xx (compression) [-]
  double peak_moment_nm = 0;      ///< max over time of sqrt(My^2 + Mz^2) [N*m]
  double peak_moment_t_s = 0;
  double moment_ratio = 0;        ///< peak_moment / tolerance [-] (0 if no tolerance)
  double peak_axial_force_n = 0;  ///< largest |N| [N]
  bool fracture = false;          ///< peak_strain >= fracture_strain
  std::vector<double> strain_t;   ///< eps_1 max around the circumference, per sample [-]
  std::vector<double> moment_t;   ///< resultant bending moment per sample [N*m]
};

BoneAssessment assess_bone(const std::string& bone, const BoneSection& s, const BoneMaterial& m,
                           const SectionHistory& h, double fracture_strain, double tolerance_moment_nm = 0,
                           const std::string& tolerance_source = "");

// ---- data files ---------------------------------------------------------------------------------------

/// A bending-moment tolerance of a bone or joint.
struct BendingTolerance {
  std::string name;  ///< "femur", "tibia", "knee", ...
  double moment_nm = 0;  ///< mean failure moment [N*m]
  double sd_nm = 0;      ///< standard deviation [N*m]
  std::string loading;
  std::string source;
};

struct InjuryTolerances {
  std::vector<BendingTolerance> bending;
  double fracture_strain = 0;  ///< cortical maximum principal strain threshold [-]
  std::string fracture_strain_source;
  const BendingTolerance& bending_for(const std::string& name) const;  ///< InputError listing names if absent
};

/// data/injury/tolerances.yaml and data/injury/bone.yaml under PED_DATA_DIR.
std::string default_tolerances_file();
std::string default_bone_file();

InjuryTolerances load_tolerances(const std::string& path = default_tolerances_file());

/// Bone materials and cross-sections (the AM50 mid-shaft presets), converted to SI.
struct BoneData {
  std::vector<BoneMaterial> materials;
  std::vector<BoneSection> sections;
  const BoneMaterial& material(const std::string& name) const;  ///< InputError listing names if absent
  const BoneSection& section(const std::string& name) const;    ///< InputError listing names if absent
};
BoneData load_bone_data(const std::string& path = default_bone_file());
/// The sections of load_bone_data() (for the body models).
std::vector<BoneSection> load_bone_sections(const std::string& path = default_bone_file());

}  // namespace ped::injury
