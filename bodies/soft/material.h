// Tissue materials of the soft muscle volumes (data/bodies/am50/muscles/materials.yaml): isotropic
// Neo-Hookean solids given by Young's modulus E (or shear modulus mu), Poisson's ratio nu and density rho.
//
// Small-strain Lame parameters (any isotropic hyperelastic law linearises to them at the rest state):
//   mu = E / (2 (1 + nu)),   lambda = E nu / ((1 + nu) (1 - 2 nu)),   K = lambda + 2 mu / 3,
// and the dilatational (p-) wave speed c_p = sqrt((lambda + 2 mu) / rho) that limits explicit time steps
// (stability.h).
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace ped::config {
class Value;
}

namespace ped::bodies::soft {

/// The three tissue kinds along a muscle (the paper, Fig. 3: muscle tissue, transition zone similar to an
/// aponeurosis, tendon).
enum class Tissue : int { tendon = 0, transition = 1, belly = 2 };
std::string_view to_string(Tissue t);

struct LameParameters {
  double mu = 0.0;      ///< shear modulus mu [Pa]
  double lambda = 0.0;  ///< Lame's first parameter lambda [Pa]
};

/// Lame parameters from Young's modulus E [Pa] > 0 and Poisson's ratio nu in (-1, 0.5).
/// Throws InputError naming `what` otherwise.
LameParameters lame_from_young(double E, double nu, std::string_view what = "material");
/// Young's modulus from shear modulus mu [Pa] and nu: E = 2 mu (1 + nu).
double young_from_shear(double mu, double nu);

/// One tissue's Neo-Hookean material.
struct TissueMaterial {
  std::string name;
  double E = 0.0;    ///< Young's modulus E [Pa]
  double nu = 0.0;   ///< Poisson's ratio nu [-]
  double rho = 0.0;  ///< density rho [kg/m^3]
  LameParameters lame() const { return lame_from_young(E, nu, name); }
  /// Dilatational wave speed c_p = sqrt((lambda + 2 mu) / rho) [m/s].
  double p_wave_speed() const;
};

/// The materials of the three zones plus the explicit-step settings of their 3D carriers.
struct TissueMaterials {
  TissueMaterial tendon, transition, belly;
  /// Requested simulation time step dt [s] and safety factor (stability.h) used to cap the 3D carriers of
  /// the stiff tissues (tendon, transition) when `cap_stiff_tissues` is set.
  double dt = 1.0e-4;
  double safety = 0.9;
  bool cap_stiff_tissues = true;
  /// Confinement tether (materials.yaml `tether`; STAND-IN for the fascia, skin and surrounding tissue that hold a
  /// muscle on its bones, UNCONFIRMED): free nodes are pulled towards their rest position in their nearest bone
  /// piece by a spring-damper of this natural frequency f [Hz] (0: off) and damping ratio zeta [-] with the node's
  /// mass (body_muscles.h Tethers).
  double tether_frequency_hz = 0.0;
  double tether_damping_ratio = 0.0;
  /// `tether.nodes`: which free nodes are tethered: "all", "surface" (the volume's surface nodes: fascia, skin; the
  /// interior is held by the matrix and the node-bone contact) or "belly" (the nodes of belly tetrahedra).
  std::string tether_nodes = "all";
  /// `tether.free_along_fibre`: the tether acts only across the local fibre direction, so that it does not resist
  /// a muscle's shortening or lengthening.
  bool tether_free_along_fibre = false;
  /// Node-bone contact inside the leg (materials.yaml `bone_contact`, bone_contact.h): penalty frequency f [Hz]
  /// (0: off) and damping ratio zeta [-] with the node's mass, and the clearance [m] to which the nodes that lie
  /// inside their own leg's bones in the posture of t = 0 are moved (carved) so that the rest state is contact-free.
  double bone_contact_frequency_hz = 0.0;
  double bone_contact_damping_ratio = 0.0;
  double bone_contact_carve_margin = 0.0;
  /// Soft-tissue cover of the bones where the vehicle meets them under soft muscles (materials.yaml
  /// `vehicle_contact.bone_cover_mm`, UNCONFIRMED) [m]: with the soft leg muscles the vehicle touches the muscle
  /// volumes node by node and the long-bone pieces as capsules of the bone's periosteal radius plus this cover.
  double bone_cover = 0.0;
  const TissueMaterial& of(Tissue t) const;
};

/// Reads materials.yaml (keys: tissues {belly, transition, tendon} and soft_body). Every tissue gives
/// either youngs_modulus_MPa / youngs_modulus_kPa or shear_modulus_kPa, plus poisson_ratio and
/// density_kg_per_m3.
TissueMaterials read_tissue_materials(const config::Value& root);
/// Loads and validates a materials file (Document::finish() reports unknown keys).
TissueMaterials load_tissue_materials(const std::string& file);

}  // namespace ped::bodies::soft
