// Tetrahedral volume of one muscle, swept along its OpenSim path in a posed AM50 body.
//
// Steps (each documented in docs/soft-muscles.md):
//  1. Path: the muscle's active OpenSim path points (default-pose selection of conditional points, moving
//     points at the default coordinates), mapped into their AM50 frames (am50_map.h) and posed with the given
//     frame poses; optionally cut after the first point on `end_body` (the quadriceps tendons insert on the
//     patella's base; the path over the patella and the patellar ligament are the body model's own patella and
//     ligament spring); wrapped over the muscle's wrap cylinders (wrap.h).
//  2. Centre line: centripetal Catmull-Rom through the path, rotation-minimising frames (centerline.h); the
//     cross-section's major axis is aligned at mid-belly with `major_axis` given in the origin body's frame.
//  3. Zones along the centre line of length L (Figure 3 of the paper: tendon, transition zone like an
//     aponeurosis, muscle belly): with the AM50-scaled Hill parameters l_CE,opt, l_SEE,0 and alpha and
//     s = L / (l_CE,opt cos alpha + l_SEE,0),
//       belly B = s * l_CE,opt cos alpha * belly_length_factor,
//       the rest L - B is tendon, split proximal / distal by proximal_tendon_share, and each end's share splits
//       into transition zone (transition_share, next to the belly) and free tendon. An end shorter than the
//       tendon section width w_t is fleshy (joins the belly), one shorter than 3 w_t is all transition zone,
//       longer ones keep >= 2 w_t of transition and >= w_t of free tendon (no single flat layers).
//  4. Cross-sections: ellipses (aspect major/minor). Belly: spindle profile A(u) = A_m (e + (1 - e) sin(pi u)),
//     u in [0, 1] along the belly, e = belly_end_area_fraction, with A_m such that the belly's tetrahedra hold
//     V = PCSA * l_CE,opt (PCSA = F_max / specific tension; set from the chord trapezoid, then corrected on the
//     mesh to 1e-4), so the mean belly area is PCSA / (s cos alpha) for belly_length_factor = 1. Tendon: round,
//     A_t = max(F_max / tendon stress, min_tendon_area_fraction * mean belly area, pi min_tendon_radius^2);
//     transition: radius and aspect linear from the tendon to the belly end.
//  5. Layers: elements_per_length layers along L, distributed over the zones (>= 1 each, the belly >= 2) to
//     minimise the largest layer length / section width, never splitting a zone below 2 cells of layer length;
//     cross_section_cells^2 hexahedra per layer, 6 tetrahedra each (tet_mesh.h).
//  6. Fibre strands: one per cross-section grid line (section nodes (i, j), k = 0..layers), weight = share
//     of the section area; fibre direction of each tetrahedron = centre-line tangent of its layer.
//  7. Anchors: the first section's nodes attach to the origin's OpenSim body, the last section's to the
//     insertion's; positions are given so the caller can pick the nearest rigid piece of a flexible bone.
//  8. Masses: rho_zone * V per tetrahedron, lumped 1/4 per node; attributed to the AM50 frame whose bone axis
//     is nearest to the tetrahedron centroid (mass bookkeeping against the lumped bone masses).
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "bodies/paths/am50_map.h"
#include "bodies/soft/material.h"
#include "bodies/paths/muscle_path.h"
#include "bodies/paths/osim.h"
#include "bodies/soft/tet_mesh.h"

namespace ped::bodies::soft {

// The OpenSim reader, the AM50 mapping and the wrapping live in bodies/paths (shared with the 1D muscles).
using namespace ped::bodies::paths;

/// Zones along a muscle, from origin to insertion.
enum class Zone : int { proximal_tendon = 0, proximal_transition, belly, distal_transition, distal_tendon };
inline constexpr int kZoneCount = 5;
std::string_view to_string(Zone z);
Tissue tissue_of(Zone z);

/// Per-muscle shape data (muscles.yaml entry). Values are engineering estimates documented in the file.
struct MuscleSpec {
  std::string name;                    ///< e.g. "semitendinosus"
  std::string osim;                    ///< OpenSim muscle name without side suffix, e.g. "semiten"
  bool active = true;                  ///< false: passive bulk (strands generated, not driven)
  double proximal_tendon_share = 0.5;  ///< share of the tendon length at the origin end [-]
  double transition_share = 0.25;      ///< share of each end's tendon length that is transition zone [-]
  double belly_length_factor = 1.0;    ///< belly length / (s l_CE,opt cos alpha) [-] (>= 1)
  double aspect = 1.0;                 ///< cross-section semi-axis ratio major / minor [-] (>= 1)
  Vec3 major_axis = Vec3::UnitY();     ///< major-axis direction in the origin body's AM50 frame (right side; y mirrored for left)
  std::string end_body;                ///< OpenSim body (no side suffix) at whose first point the path ends; "" = full path
};

/// Settings shared by all muscles (muscles.yaml `shape`).
struct ShapeSettings {
  double specific_tension = 60.0e4;       ///< sigma [Pa]: PCSA = F_max / sigma
  double tendon_stress = 25.0e6;          ///< sigma_t [Pa]: tendon area = F_max / sigma_t
  double min_tendon_area_fraction = 0.15; ///< tendon area floor / mean belly area [-]
  double min_tendon_radius = 0.0;         ///< tendon section floor: area >= pi r^2 [m]
  double belly_end_area_fraction = 0.5;   ///< e [-]
};

/// Mesh resolution (scenario keys body.muscle_mesh.*; defaults in muscles.yaml `mesh`).
struct MeshSettings {
  int elements_per_length = 12;  ///< element layers along each muscle [-] (>= the number of zones present, 1..5)
  int cross_section_cells = 3;   ///< cells per cross-section side [-] ((c+1)^2 nodes per section)
  bool wrap = true;              ///< wrap paths over the OpenSim wrap cylinders
  int spline_samples = 32;       ///< dense centre-line samples per path segment
};

/// Nodes attached to one bone.
struct NodeSet {
  std::string osim_body;           ///< e.g. "tibia_r"
  std::string frame;               ///< AM50 frame, e.g. "tibia_r" (a flexible bone: pick the piece by position)
  std::vector<int> nodes;
  std::vector<Vec3> positions;     ///< W [m], as built
};

/// A node polyline from origin to insertion along the sweep.
struct FibreStrand {
  int i = 0, j = 0;                ///< cross-section grid position
  std::vector<int> nodes;          ///< one node per section, origin first
  double weight = 0.0;             ///< share of the cross-section area (sums to 1 over a muscle's strands)
  std::vector<Zone> segment_zone;  ///< zone of each segment (nodes.size() - 1)
};

struct ZoneInfo {
  Zone zone = Zone::belly;
  int first_layer = 0;
  int layers = 0;
  double length = 0.0;   ///< along the centre line [m]
  double volume = 0.0;   ///< mesh volume [m^3]
  double mass = 0.0;     ///< [kg]
};

// HillParameters (the AM50-scaled Hill parameters): bodies/paths/muscle_path.h.

struct MuscleVolume {
  std::string name;                ///< e.g. "semitendinosus_r"
  std::string osim_muscle;         ///< e.g. "semiten_r"
  char side = 'r';
  bool active = true;
  HillParameters hill;
  std::vector<Vec3> path;          ///< posed path incl. wrap points (W) [m]
  double length = 0.0;             ///< centre-line length [m]
  SweptMesh swept;                 ///< nodes in W
  std::vector<Zone> layer_zone;    ///< zone of each layer
  std::vector<Zone> tet_zone;
  std::vector<Vec3> tet_fibre;     ///< unit fibre direction per tetrahedron
  std::vector<double> section_area;  ///< discrete area of each section [m^2]
  std::vector<double> node_mass;   ///< lumped [kg]
  std::vector<FibreStrand> strands;
  NodeSet origin, insertion;
  std::array<ZoneInfo, kZoneCount> zones{};
  std::map<std::string, double> mass_by_frame;  ///< AM50 frame -> attributed mass [kg]

  const TetMesh& mesh() const { return swept.mesh; }
  double volume(Tissue t) const;   ///< [m^3]
  double mass() const;             ///< total [kg]
};

// FramePoses (AM50 frame name -> X_W, e.g. from the engine bodies, or the reference): bodies/paths/muscle_path.h.

/// Everything shared by the muscles of one model.
struct MuscleContext {
  const OsimModel* model = nullptr;
  const Am50Map* map = nullptr;
  const Am50Reference* reference = nullptr;  ///< reference poses (length scale) and bone axes (mass attribution)
  const ShapeSettings* shape = nullptr;
  const TissueMaterials* materials = nullptr;  ///< densities
};

/// The posed path of a muscle (W), with the wraps applied if settings.wrap. Also returns the OpenSim
/// bodies of the first and last point.
struct PosedPath {
  std::vector<Vec3> points;
  std::string origin_body, insertion_body;
  double cut_length = 0.0;   ///< length of the path part removed by end_body, in the reference pose [m]
  HillParameters hill;       ///< the path's AM50-scaled Hill parameters (bodies/paths/muscle_path.h)
};
PosedPath posed_path(const MuscleSpec& spec, char side, const MuscleContext& ctx, const FramePoses& poses,
                     const MeshSettings& mesh);

/// Builds the volume of one muscle of one side ('r' or 'l') in the posture given by `poses`.
/// Throws InputError for unknown names or inconsistent data (message names the muscle).
MuscleVolume build_muscle_volume(const MuscleSpec& spec, char side, const MuscleContext& ctx, const FramePoses& poses,
                                 const MeshSettings& mesh);

}  // namespace ped::bodies::soft
