// Conversion of a posed muscle volume into the engine's soft-body description (engine/api/world.h).
//
// Each tetrahedron gets the material of its zone (engine::SoftBodyDesc::materials / tet_material: tendon,
// transition zone, belly; the tendon and transition carriers capped for the explicit step, see
// carrier_materials()); `SoftBodyDesc::material` is the belly's. The fibre strands (EHTM elements of the
// active-muscle issue) carry the tendon's axial stiffness.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "bodies/soft/material.h"
#include "bodies/soft/muscle_volume.h"
#include "engine/api/world.h"

namespace ped::bodies::soft {

/// Neo-Hookean Lame parameters of a tissue (small-strain equivalent mu, lambda) with a damping coefficient.
engine::NeoHookeanMaterial neo_hookean(const TissueMaterial& m, double damping = 0.0);

struct SoftBodyOptions {
  Tissue material_tissue = Tissue::belly;  ///< whose material the single-material soft body gets
  double damping = 0.0;                    ///< NeoHookeanMaterial::damping [s]
  engine::SurfaceMaterial surface;
  engine::CollisionFilter filter;
  bool anchor_origin = true;
  bool anchor_insertion = true;
  /// Each tetrahedron gets the material of its zone (SoftBodyDesc::materials / tet_material: tendon, transition,
  /// belly); false: the whole body gets the material of `material_tissue`. Needs damping = 0.
  bool zone_materials = true;
};

/// Chooses the engine body of one anchor node: the set (its OpenSim body and AM50 frame) and the node's
/// position [m] in W, so that the nearest rigid piece of a flexible bone can be picked.
using AnchorBodyFn = std::function<engine::BodyId(const NodeSet& set, int node, const Vec3& position)>;

struct SoftMuscleBody {
  engine::SoftBodyDesc desc;
  std::vector<Tissue> tet_tissue;                      ///< per tetrahedron of desc.tets
  std::array<engine::NeoHookeanMaterial, 3> materials; ///< indexed by Tissue (tendon, transition, belly)
  NodeSet origin, insertion;
};

/// Nodes, tetrahedra and lumped masses of the volume, the chosen material, and anchors for every node of the
/// origin / insertion sets (if `anchor_body` is given; otherwise no anchors). `materials` are the materials
/// actually used (e.g. capped_for_step carriers).
SoftMuscleBody to_soft_body(const MuscleVolume& volume, const std::array<TissueMaterial, 3>& materials,
                            const SoftBodyOptions& options = {}, const AnchorBodyFn& anchor_body = {});

/// The materials for the soft body: physiological belly; tendon and transition capped so that their own
/// tetrahedra are stable at materials.dt with materials.safety (if materials.cap_stiff_tissues).
std::array<TissueMaterial, 3> carrier_materials(const MuscleVolume& volume, const TissueMaterials& materials);

}  // namespace ped::bodies::soft
