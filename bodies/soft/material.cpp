#include "bodies/soft/material.h"

#include <cmath>

#include "engine/core/config.h"
#include "engine/core/error.h"

namespace ped::bodies::soft {

std::string_view to_string(Tissue t) {
  switch (t) {
    case Tissue::tendon:
      return "tendon";
    case Tissue::transition:
      return "transition";
    case Tissue::belly:
      return "belly";
  }
  return "?";
}

LameParameters lame_from_young(double E, double nu, std::string_view what) {
  require(E > 0.0 && std::isfinite(E), what, "Young's modulus E", "> 0 Pa", E, "Pa");
  require(nu > -1.0 && nu < 0.5, what, "Poisson's ratio nu", "in (-1, 0.5)", nu);
  return {E / (2.0 * (1.0 + nu)), E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu))};
}

double young_from_shear(double mu, double nu) { return 2.0 * mu * (1.0 + nu); }

double TissueMaterial::p_wave_speed() const {
  require(rho > 0.0 && std::isfinite(rho), name, "density rho", "> 0 kg/m^3", rho, "kg/m^3");
  const LameParameters l = lame();
  return std::sqrt((l.lambda + 2.0 * l.mu) / rho);
}

const TissueMaterial& TissueMaterials::of(Tissue t) const {
  switch (t) {
    case Tissue::tendon:
      return tendon;
    case Tissue::transition:
      return transition;
    case Tissue::belly:
      return belly;
  }
  return belly;
}

namespace {

TissueMaterial read_tissue(const config::Value& v, const std::string& name) {
  TissueMaterial m;
  m.name = name;
  m.nu = v["poisson_ratio"].number(config::Range{-1.0, 0.5, true, true, ""}, 0.3);
  m.rho = v["density_kg_per_m3"].number(config::positive("kg/m^3"), 1000.0);
  const int given = static_cast<int>(v["youngs_modulus_MPa"].present()) +
                    static_cast<int>(v["youngs_modulus_kPa"].present()) +
                    static_cast<int>(v["shear_modulus_kPa"].present());
  if (given != 1) {
    v.error("needs exactly one of youngs_modulus_MPa, youngs_modulus_kPa, shear_modulus_kPa");
    for (const char* k : {"youngs_modulus_MPa", "youngs_modulus_kPa", "shear_modulus_kPa"}) v[k].accept_all();
    m.E = 1.0;
  } else if (v["youngs_modulus_MPa"].present()) {
    m.E = 1e6 * v["youngs_modulus_MPa"].number(config::positive("MPa"), 1.0);
  } else if (v["youngs_modulus_kPa"].present()) {
    m.E = 1e3 * v["youngs_modulus_kPa"].number(config::positive("kPa"), 1.0);
  } else {
    m.E = young_from_shear(1e3 * v["shear_modulus_kPa"].number(config::positive("kPa"), 1.0), m.nu);
  }
  return m;
}

}  // namespace

TissueMaterials read_tissue_materials(const config::Value& root) {
  TissueMaterials t;
  const config::Value tissues = root["tissues"];
  t.belly = read_tissue(tissues["belly"], "belly");
  t.transition = read_tissue(tissues["transition"], "transition");
  t.tendon = read_tissue(tissues["tendon"], "tendon");
  const config::Value sb = root["soft_body"];
  t.dt = sb["dt_s"].number(config::positive("s"), 1e-4);
  t.safety = sb["safety_factor"].number(config::Range{0.0, 1.0, true, false, ""}, 0.9);
  t.cap_stiff_tissues = sb["cap_stiff_tissues"].boolean(true);
  const config::Value te = root["tether"];
  t.tether_frequency_hz = te["frequency_hz"].number_or(0.0, config::between(0.0, 1000.0, "Hz"));
  t.tether_damping_ratio = te["damping_ratio"].number_or(0.0, config::between(0.0, 2.0));
  t.tether_nodes = te["nodes"].choice_or("all", {"all", "surface", "belly"});
  t.tether_free_along_fibre = te["free_along_fibre"].boolean_or(false);
  const config::Value bc = root["bone_contact"];
  t.bone_contact_frequency_hz = bc["frequency_hz"].number_or(0.0, config::between(0.0, 5000.0, "Hz"));
  t.bone_contact_damping_ratio = bc["damping_ratio"].number_or(0.0, config::between(0.0, 2.0));
  t.bone_contact_carve_margin = bc["carve_margin_mm"].number_or(0.0, config::between(0.0, 10.0, "mm")) * 1e-3;
  t.bone_cover = root["vehicle_contact"]["bone_cover_mm"].number_or(0.0, config::between(0.0, 100.0, "mm")) * 1e-3;
  return t;
}

TissueMaterials load_tissue_materials(const std::string& file) {
  auto doc = config::Document::load(file);
  TissueMaterials t = read_tissue_materials(doc.root());
  doc.finish();
  return t;
}

}  // namespace ped::bodies::soft
