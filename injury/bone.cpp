#include "injury/bone.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "engine/core/config.h"
#include "engine/core/error.h"
#include "engine/core/units.h"

namespace ped::injury {

namespace {

constexpr double kPi = std::numbers::pi;

std::string obj(const std::string& name) { return fmt::format("bone section '{}'", name); }

bool finite_positive(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

BoneSection tube_section(const std::string& name, double ro, double ri) {
  require(finite_positive(ro), obj(name), "outer radius", "> 0 m", ro, "m");
  require(std::isfinite(ri) && ri >= 0 && ri < ro, obj(name), "inner radius",
                fmt::format("in [0, {:g}) m (below the outer radius)", ro), ri, "m");
  BoneSection s;
  s.name = name;
  s.shape = SectionShape::tube;
  s.area_m2 = kPi * (ro * ro - ri * ri);
  s.iy_m4 = s.iz_m4 = kPi * (std::pow(ro, 4) - std::pow(ri, 4)) / 4.0;
  s.j_m4 = 2.0 * s.iy_m4;
  s.a_m = s.b_m = ro;
  s.exact_torsion = true;
  return s;
}

BoneSection hollow_ellipse_section(const std::string& name, double a, double b, double ai, double bi) {
  require(finite_positive(a), obj(name), "outer semi-axis a (along y)", "> 0 m", a, "m");
  require(finite_positive(b), obj(name), "outer semi-axis b (along z)", "> 0 m", b, "m");
  require(std::isfinite(ai) && ai >= 0 && ai < a, obj(name), "inner semi-axis ai (along y)",
                fmt::format("in [0, {:g}) m (inside the outer ellipse)", a), ai, "m");
  require(std::isfinite(bi) && bi >= 0 && bi < b, obj(name), "inner semi-axis bi (along z)",
                fmt::format("in [0, {:g}) m (inside the outer ellipse)", b), bi, "m");
  check((ai == 0) == (bi == 0), "{}: inner semi-axes must both be 0 (solid) or both > 0, got {:g} m and {:g} m",
          obj(name), ai, bi);
  BoneSection s;
  s.name = name;
  s.shape = SectionShape::hollow_ellipse;
  s.area_m2 = kPi * (a * b - ai * bi);
  s.iy_m4 = kPi / 4.0 * (a * b * b * b - ai * bi * bi * bi);
  s.iz_m4 = kPi / 4.0 * (a * a * a * b - ai * ai * ai * bi);
  s.a_m = a;
  s.b_m = b;
  const double solid = kPi * a * a * a * b * b * b / (a * a + b * b);  // Saint-Venant J of the solid ellipse
  const double ka = ai / a, kb = bi / b;
  if (std::abs(ka - kb) <= 1e-9) {
    s.j_m4 = solid * (1.0 - std::pow(ka, 4));  // homothetic hole: exact
    s.exact_torsion = true;
  } else {
    // Not homothetic: scale the solid J by the polar-moment ratio (approximation).
    const double k4 = (ai * bi * bi * bi + ai * ai * ai * bi) / (a * b * b * b + a * a * a * b);
    s.j_m4 = solid * (1.0 - k4);
    s.exact_torsion = false;
  }
  return s;
}

BoneSection section_from_properties(const std::string& name, double area, double iy, double iz, double j, double cy,
                                    double cz) {
  BoneSection s;
  s.name = name;
  s.shape = SectionShape::properties;
  s.area_m2 = area;
  s.iy_m4 = iy;
  s.iz_m4 = iz;
  s.j_m4 = j;
  s.a_m = cy;
  s.b_m = cz;
  s.exact_torsion = false;
  validate_section(s);
  return s;
}

void validate_section(const BoneSection& s) {
  const std::string o = obj(s.name);
  require(finite_positive(s.area_m2), o, "area A", "> 0 m^2", s.area_m2, "m^2");
  require(finite_positive(s.iy_m4), o, "second moment Iy", "> 0 m^4", s.iy_m4, "m^4");
  require(finite_positive(s.iz_m4), o, "second moment Iz", "> 0 m^4", s.iz_m4, "m^4");
  require(finite_positive(s.j_m4), o, "torsion constant J", "> 0 m^4", s.j_m4, "m^4");
  require(finite_positive(s.a_m), o, "outer semi-axis along y", "> 0 m", s.a_m, "m");
  require(finite_positive(s.b_m), o, "outer semi-axis along z", "> 0 m", s.b_m, "m");
  // Every area element lies within the extreme fibres: Iy <= A cz^2 and Iz <= A cy^2.
  require(s.iy_m4 <= s.area_m2 * s.b_m * s.b_m * (1 + 1e-12), o, "second moment Iy",
                fmt::format("<= A*cz^2 = {:g} m^4 (no material beyond the outer surface)", s.area_m2 * s.b_m * s.b_m),
                s.iy_m4, "m^4");
  require(s.iz_m4 <= s.area_m2 * s.a_m * s.a_m * (1 + 1e-12), o, "second moment Iz",
                fmt::format("<= A*cy^2 = {:g} m^4 (no material beyond the outer surface)", s.area_m2 * s.a_m * s.a_m),
                s.iz_m4, "m^4");
}

void validate_material(const BoneMaterial& m) {
  const std::string o = fmt::format("bone material '{}'", m.name);
  require(finite_positive(m.youngs_modulus_pa), o, "Young's modulus E", "> 0 Pa", m.youngs_modulus_pa, "Pa");
  require(std::isfinite(m.poisson_ratio) && m.poisson_ratio >= 0 && m.poisson_ratio < 0.5, o, "Poisson's ratio",
                "in [0, 0.5)", m.poisson_ratio);
}

namespace {

/// The surface point at the angle with cosine c and sine sn (see surface_point()).
SurfacePoint surface_point_cs(const BoneSection& s, const BoneMaterial& m, const SectionLoads& f, double theta,
                              double c, double sn) {
  const double E = m.youngs_modulus_pa, nu = m.poisson_ratio;
  const double a = s.a_m, b = s.b_m;
  SurfacePoint p;
  p.theta = theta;
  p.y_m = a * c;
  p.z_m = b * sn;
  p.eps_axial = f.n / (E * s.area_m2) + f.my * p.z_m / (E * s.iy_m4) - f.mz * p.y_m / (E * s.iz_m4);
  p.tau_pa = 2.0 * std::abs(f.t) * a * a * b * b / (s.j_m4 * (a * a + b * b)) *
             std::sqrt(p.y_m * p.y_m / (a * a * a * a) + p.z_m * p.z_m / (b * b * b * b));
  const double h = 0.5 * E * p.eps_axial;
  const double r = std::sqrt(h * h + p.tau_pa * p.tau_pa);  // stresses of bone: far from overflow
  const double s1 = h + r, s2 = h - r;
  p.eps_max = (s1 - nu * s2) / E;
  p.eps_min = (s2 - nu * s1) / E;
  return p;
}

}  // namespace

SurfacePoint surface_point(const BoneSection& s, const BoneMaterial& m, const SectionLoads& f, double theta) {
  return surface_point_cs(s, m, f, theta, std::cos(theta), std::sin(theta));
}

std::vector<SurfacePoint> surface_strain(const BoneSection& s, const BoneMaterial& m, const SectionLoads& f,
                                         std::size_t points) {
  validate_section(s);
  validate_material(m);
  check(points >= 4, "{}: surface strain needs at least 4 points around the circumference, got {}", obj(s.name),
          points);
  std::vector<SurfacePoint> out(points);
  for (std::size_t k = 0; k < points; ++k)
    out[k] = surface_point(s, m, f, 2.0 * kPi * static_cast<double>(k) / static_cast<double>(points));
  return out;
}

namespace {

constexpr std::size_t kPoints = 90;  // 4 deg: eps_1(theta) varies on the scale of the section (pi), the bracket is then refined

/// cos and sin of the kPoints scan angles (immutable, computed once).
const std::array<std::array<double, 2>, kPoints>& scan_angles() {
  static const auto table = [] {
    std::array<std::array<double, 2>, kPoints> t{};
    for (std::size_t k = 0; k < kPoints; ++k) {
      const double th = 2.0 * kPi / kPoints * static_cast<double>(k);
      t[k] = {std::cos(th), std::sin(th)};
    }
    return t;
  }();
  return table;
}

StrainPeak peak_unchecked(const BoneSection& s, const BoneMaterial& m, const SectionLoads& f) {
  const double step = 2.0 * kPi / kPoints;
  const auto& cs = scan_angles();
  SurfacePoint best = surface_point_cs(s, m, f, 0.0, cs[0][0], cs[0][1]);
  for (std::size_t k = 1; k < kPoints; ++k) {
    const SurfacePoint p = surface_point_cs(s, m, f, step * static_cast<double>(k), cs[k][0], cs[k][1]);
    if (p.eps_max > best.eps_max) best = p;
  }
  // Golden-section refinement on the bracket around the best sample.
  double lo = best.theta - step, hi = best.theta + step;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = surface_point(s, m, f, x1).eps_max, f2 = surface_point(s, m, f, x2).eps_max;
  while (hi - lo > 1e-7) {  // [rad]; the strain error is of order eps * 1e-14
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = surface_point(s, m, f, x2).eps_max;
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = surface_point(s, m, f, x1).eps_max;
    }
  }
  SurfacePoint refined = surface_point(s, m, f, 0.5 * (lo + hi));
  if (refined.eps_max > best.eps_max) best = refined;
  best.theta = std::remainder(best.theta, 2.0 * kPi);
  if (best.theta < 0) best.theta += 2.0 * kPi;

  StrainPeak r;
  r.at = best;
  // eps_xx(theta) = N/(EA) + P cos(theta) + Q sin(theta): exact extremes.
  const double E = m.youngs_modulus_pa;
  const double P = -f.mz * s.a_m / (E * s.iz_m4), Q = f.my * s.b_m / (E * s.iy_m4);
  const double mean = f.n / (E * s.area_m2), amp = std::hypot(P, Q);
  r.eps_axial_max = mean + amp;
  r.eps_axial_min = mean - amp;
  return r;
}

}  // namespace

StrainPeak max_principal_strain(const BoneSection& s, const BoneMaterial& m, const SectionLoads& f) {
  validate_section(s);
  validate_material(m);
  for (double v : {f.n, f.my, f.mz, f.t})
    check(std::isfinite(v), "{}: section loads must be finite numbers, got N = {} N, My = {} N*m, Mz = {} N*m, T = {} N*m",
            obj(s.name), f.n, f.my, f.mz, f.t);
  return peak_unchecked(s, m, f);
}

BoneAssessment assess_bone(const std::string& bone, const BoneSection& s, const BoneMaterial& m,
                           const SectionHistory& h, double fracture_strain, double tolerance_moment_nm,
                           const std::string& tolerance_source) {
  validate_section(s);
  validate_material(m);
  const std::string o = fmt::format("{} section '{}'", bone, s.name);
  require(finite_positive(fracture_strain), o, "fracture strain", "> 0", fracture_strain);
  require(std::isfinite(tolerance_moment_nm) && tolerance_moment_nm >= 0, o, "bending tolerance", ">= 0 N*m",
                tolerance_moment_nm, "N*m");
  const std::size_t n = h.n_n.size();
  check(n >= 1, "{}: no samples of the section forces", o);
  check(h.my_nm.size() == n && h.mz_nm.size() == n && (h.t_nm.empty() || h.t_nm.size() == n) &&
              (h.t_s.empty() || h.t_s.size() == n),
          "{}: the channels have different lengths (N {}, My {}, Mz {}, T {}, time {})", o, n, h.my_nm.size(),
          h.mz_nm.size(), h.t_nm.size(), h.t_s.size());

  BoneAssessment r;
  r.bone = bone;
  r.section = s.name;
  r.material = m.name;
  r.fracture_strain = fracture_strain;
  r.tolerance_moment_nm = tolerance_moment_nm;
  r.tolerance_source = tolerance_source;
  r.strain_t.resize(n);
  r.moment_t.resize(n);
  r.peak_strain = -std::numeric_limits<double>::infinity();
  r.peak_axial_strain = -std::numeric_limits<double>::infinity();
  r.min_axial_strain = std::numeric_limits<double>::infinity();
  r.peak_moment_nm = -1;
  for (std::size_t k = 0; k < n; ++k) {
    const SectionLoads f{h.n_n[k], h.my_nm[k], h.mz_nm[k], h.t_nm.empty() ? 0.0 : h.t_nm[k]};
    const double tk = h.t_s.empty() ? 0.0 : h.t_s[k];
    for (double v : {f.n, f.my, f.mz, f.t})
      check(std::isfinite(v), "{}: sample {} (t = {:.9g} s) has a non-finite section load", o, k + 1, tk);
    const StrainPeak p = peak_unchecked(s, m, f);
    r.strain_t[k] = p.at.eps_max;
    r.moment_t[k] = std::hypot(f.my, f.mz);
    if (p.at.eps_max > r.peak_strain) {
      r.peak_strain = p.at.eps_max;
      r.peak_strain_t_s = tk;
      r.peak_strain_theta_rad = p.at.theta;
    }
    r.peak_axial_strain = std::max(r.peak_axial_strain, p.eps_axial_max);
    r.min_axial_strain = std::min(r.min_axial_strain, p.eps_axial_min);
    if (r.moment_t[k] > r.peak_moment_nm) {
      r.peak_moment_nm = r.moment_t[k];
      r.peak_moment_t_s = tk;
    }
    r.peak_axial_force_n = std::max(r.peak_axial_force_n, std::abs(f.n));
  }
  r.moment_ratio = tolerance_moment_nm > 0 ? r.peak_moment_nm / tolerance_moment_nm : 0.0;
  r.fracture = r.peak_strain >= fracture_strain;
  return r;
}

// ---- data files ---------------------------------------------------------------------------------------

std::string default_tolerances_file() { return std::string(PED_DATA_DIR) + "/injury/tolerances.yaml"; }
std::string default_bone_file() { return std::string(PED_DATA_DIR) + "/injury/bone.yaml"; }

const BendingTolerance& InjuryTolerances::bending_for(const std::string& name) const {
  std::string names;
  for (const auto& b : bending) {
    if (b.name == name) return b;
    names += (names.empty() ? "" : ", ") + b.name;
  }
  throw InputError(fmt::format("bending tolerance '{}' is not defined (the tolerances are: {})", name, names));
}

InjuryTolerances load_tolerances(const std::string& path) {
  auto doc = config::Document::load(path);
  auto root = doc.root();
  InjuryTolerances t;
  auto bm = root["bending_moment"];
  for (const auto& name : bm.keys()) {
    auto v = bm[name];
    BendingTolerance b;
    b.name = name;
    b.moment_nm = v["value_Nm"].number(config::positive("N*m"));
    b.sd_nm = v["sd_Nm"].number_or(0.0, config::non_negative("N*m"));
    b.loading = v["loading"].string();
    b.source = v["source"].string();
    t.bending.push_back(std::move(b));
  }
  auto fs = root["fracture_strain"]["cortical_max_principal"];
  t.fracture_strain = fs["value"].number(config::between(1e-5, 0.5));
  fs["loading"].string();
  t.fracture_strain_source = fs["source"].string();
  doc.finish();
  return t;
}

BoneData load_bone_data(const std::string& path) {
  auto doc = config::Document::load(path);
  auto root = doc.root();
  BoneData d;
  auto mats = root["materials"];
  for (const auto& name : mats.keys()) {
    auto v = mats[name];
    BoneMaterial m;
    m.name = name;
    m.youngs_modulus_pa = v["youngs_modulus_GPa"].number(config::positive("GPa")) * 1e9;
    m.poisson_ratio = v["poisson_ratio"].number(config::Range{0.0, 0.5, false, true, ""});
    m.density_kg_m3 = v["density_kg_m3"].number_or(0.0, config::non_negative("kg/m^3"));
    m.source = v["source"].string();
    d.materials.push_back(std::move(m));
  }
  auto secs = root["sections"];
  for (const auto& name : secs.keys()) {
    auto v = secs[name];
    const std::string shape = v["shape"].choice({"tube", "hollow_ellipse", "properties"});
    const double mm = units::mm, mm4 = std::pow(units::mm, 4);
    BoneSection s;
    // Values that fail their range check are already reported; the fallbacks only keep the code going.
    try {
      if (shape == "tube") {
        const double d_o = v["outer_diameter_mm"].number(config::positive("mm"), 1.0);
        const double d_i = v["inner_diameter_mm"].number(config::non_negative("mm"), 0.0);
        s = tube_section(name, 0.5 * d_o * mm, 0.5 * d_i * mm);
      } else if (shape == "hollow_ellipse") {
        const auto o = v["outer_semi_axes_mm"].numbers(config::positive("mm"), 2);
        const auto i = v["inner_semi_axes_mm"].numbers(config::non_negative("mm"), 2);
        if (o.size() != 2) v["outer_semi_axes_mm"].error("expected 2 numbers [a_y, b_z] in mm");
        if (i.size() != 2) v["inner_semi_axes_mm"].error("expected 2 numbers [a_y, b_z] in mm");
        if (o.size() == 2 && i.size() == 2)
          s = hollow_ellipse_section(name, o[0] * mm, o[1] * mm, i[0] * mm, i[1] * mm);
      } else if (shape == "properties") {
        const double A = v["area_mm2"].number(config::positive("mm^2"), 1.0);
        const double Iy = v["Iy_mm4"].number(config::positive("mm^4"), 1.0);
        const double Iz = v["Iz_mm4"].number(config::positive("mm^4"), 1.0);
        const double J = v["J_mm4"].number(config::positive("mm^4"), 1.0);
        const auto c = v["outer_semi_axes_mm"].numbers(config::positive("mm"), 2);
        if (c.size() != 2) v["outer_semi_axes_mm"].error("expected 2 numbers [c_y, c_z] in mm");
        if (c.size() == 2) s = section_from_properties(name, A * mm * mm, Iy * mm4, Iz * mm4, J * mm4, c[0] * mm, c[1] * mm);
      }
    } catch (const InputError& e) {
      v.error(e.what());
    }
    s.name = name;
    s.material = v["material"].string();
    s.tolerance = v["tolerance"].string_or("");
    s.status = v["status"].string_or("");
    s.source = v["source"].string();
    bool known = false;
    for (const auto& m : d.materials) known = known || m.name == s.material;
    if (!known && !s.material.empty())
      v["material"].error(fmt::format("no material '{}' under 'materials'", s.material));
    d.sections.push_back(std::move(s));
  }
  doc.finish();
  return d;
}

std::vector<BoneSection> load_bone_sections(const std::string& path) { return load_bone_data(path).sections; }

const BoneMaterial& BoneData::material(const std::string& name) const {
  std::string names;
  for (const auto& m : materials) {
    if (m.name == name) return m;
    names += (names.empty() ? "" : ", ") + m.name;
  }
  throw InputError(fmt::format("bone material '{}' is not defined (the materials are: {})", name, names));
}

const BoneSection& BoneData::section(const std::string& name) const {
  std::string names;
  for (const auto& s : sections) {
    if (s.name == name) return s;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw InputError(fmt::format("bone section '{}' is not defined (the sections are: {})", name, names));
}

}  // namespace ped::injury
