#include "bodies/soft/soft_body.h"

#include <limits>

#include "bodies/soft/stability.h"
#include "engine/core/error.h"

namespace ped::bodies::soft {

engine::NeoHookeanMaterial neo_hookean(const TissueMaterial& m, double damping) {
  const LameParameters l = m.lame();
  require(damping >= 0.0, m.name, "damping", ">= 0 s", damping, "s");
  return {l.mu, l.lambda, damping};
}

std::array<TissueMaterial, 3> carrier_materials(const MuscleVolume& v, const TissueMaterials& mats) {
  std::array<TissueMaterial, 3> out{mats.tendon, mats.transition, mats.belly};
  if (!mats.cap_stiff_tissues) return out;
  for (Tissue t : {Tissue::tendon, Tissue::transition}) {
    std::vector<int> tets;
    for (std::size_t k = 0; k < v.tet_zone.size(); ++k)
      if (tissue_of(v.tet_zone[k]) == t) tets.push_back(static_cast<int>(k));
    if (tets.empty()) continue;
    const StableStep st = stable_step(v.mesh(), mats.of(t), mats.safety, tets);
    out[static_cast<std::size_t>(t)] = capped_for_step(mats.of(t), st, mats.dt);
  }
  return out;
}

SoftMuscleBody to_soft_body(const MuscleVolume& v, const std::array<TissueMaterial, 3>& materials,
                            const SoftBodyOptions& o, const AnchorBodyFn& anchor_body) {
  SoftMuscleBody out;
  engine::SoftBodyDesc& d = out.desc;
  d.name = v.name;
  d.nodes = v.mesh().nodes;
  d.tets = v.mesh().tets;
  d.node_mass = v.node_mass;
  for (std::size_t i = 0; i < d.node_mass.size(); ++i)
    check(d.node_mass[i] > 0.0, "muscle '{}': node {} has no mass (not in any tetrahedron)", v.name, i);
  for (std::size_t k = 0; k < 3; ++k) out.materials[k] = neo_hookean(materials[k], o.damping);
  d.material = out.materials[static_cast<std::size_t>(o.material_tissue)];
  d.surface = o.surface;
  d.filter = o.filter;
  out.tet_tissue.reserve(v.tet_zone.size());
  for (Zone z : v.tet_zone) out.tet_tissue.push_back(tissue_of(z));
  if (o.zone_materials) {
    require(o.damping == 0.0, v.name, "damping", "= 0 s with zone materials (per-tetrahedron materials are undamped)",
            o.damping, "s");
    d.materials.assign(out.materials.begin(), out.materials.end());
    d.tet_material.reserve(out.tet_tissue.size());
    for (Tissue t : out.tet_tissue) d.tet_material.push_back(static_cast<int>(t));
  }
  out.origin = v.origin;
  out.insertion = v.insertion;
  if (anchor_body) {
    const auto add = [&](const NodeSet& set) {
      for (std::size_t k = 0; k < set.nodes.size(); ++k) {
        const engine::BodyId b = anchor_body(set, set.nodes[k], set.positions[k]);
        check(b.valid(), "muscle '{}': no engine body for anchor node {} on '{}'", v.name, set.nodes[k],
              set.osim_body);
        d.anchors.push_back({set.nodes[k], b});
      }
    };
    if (o.anchor_origin) add(v.origin);
    if (o.anchor_insertion) add(v.insertion);
  }
  return out;
}

}  // namespace ped::bodies::soft
