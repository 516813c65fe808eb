#include "bodies/soft/muscle_volume.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "bodies/kinematics.h"
#include "bodies/soft/centerline.h"
#include "bodies/paths/wrap.h"
#include "engine/core/error.h"

namespace ped::bodies::soft {

using paths::Pose;  // not bodies::Pose (kinematics.h, included for point_segment_distance)

std::string_view to_string(Zone z) {
  switch (z) {
    case Zone::proximal_tendon:
      return "proximal_tendon";
    case Zone::proximal_transition:
      return "proximal_transition";
    case Zone::belly:
      return "belly";
    case Zone::distal_transition:
      return "distal_transition";
    case Zone::distal_tendon:
      return "distal_tendon";
  }
  return "?";
}

Tissue tissue_of(Zone z) {
  switch (z) {
    case Zone::proximal_tendon:
    case Zone::distal_tendon:
      return Tissue::tendon;
    case Zone::proximal_transition:
    case Zone::distal_transition:
      return Tissue::transition;
    case Zone::belly:
      return Tissue::belly;
  }
  return Tissue::belly;
}

double MuscleVolume::volume(Tissue t) const {
  double v = 0.0;
  for (const auto& z : zones)
    if (tissue_of(z.zone) == t) v += z.volume;
  return v;
}

double MuscleVolume::mass() const {
  double m = 0.0;
  for (double x : node_mass) m += x;
  return m;
}

namespace {

std::string suffix(char side) { return side == 'r' ? "_r" : "_l"; }

PathSpec path_spec(const MuscleSpec& s) { return {s.name, s.osim, s.end_body}; }

void check_spec(const MuscleSpec& s) {
  require(s.proximal_tendon_share >= 0.0 && s.proximal_tendon_share <= 1.0, "muscle '" + s.name + "'",
          "proximal_tendon_share", "in [0, 1]", s.proximal_tendon_share);
  require(s.transition_share >= 0.0 && s.transition_share <= 1.0, "muscle '" + s.name + "'", "transition_share",
          "in [0, 1]", s.transition_share);
  require(s.belly_length_factor >= 1.0, "muscle '" + s.name + "'", "belly_length_factor", ">= 1",
          s.belly_length_factor);
  require(s.aspect >= 1.0, "muscle '" + s.name + "'", "aspect", ">= 1", s.aspect);
  check(s.major_axis.norm() > 0.0, "muscle '{}': major_axis must be non-zero", s.name);
}

/// Distributes `total` layers over the zones (lengths L, section widths w) minimising max (L / n) / w (the layer
/// aspect ratio); zones of zero length get none, the others at least one (the belly two when possible). A zone
/// is only split further while its layers stay at least 2 section cells long (2 w / cells), so the
/// smallest tetrahedron altitude is set by the cross-section, not by short layers.
std::array<int, kZoneCount> allocate_layers(const std::array<double, kZoneCount>& L,
                                            const std::array<double, kZoneCount>& w, int total, int cells,
                                            const std::string& muscle) {
  std::array<int, kZoneCount> n{};
  int used = 0, present = 0;
  for (int z = 0; z < kZoneCount; ++z)
    if (L[z] > 1e-9) {
      n[z] = 1;
      ++used;
      ++present;
    }
  check(total >= present, "muscle '{}': elements_per_length must be >= {} (one layer per zone), got {}", muscle,
        present, total);
  const int belly = static_cast<int>(Zone::belly);
  if (used < total && L[belly] > 1e-9) {
    ++n[belly];
    ++used;
  }
  while (used < total) {
    int best = -1, longest = -1;
    double worst = -1.0, longest_len = -1.0;
    for (int z = 0; z < kZoneCount; ++z) {
      if (n[z] == 0) continue;
      if (L[z] / n[z] > longest_len) {
        longest_len = L[z] / n[z];
        longest = z;
      }
      if (L[z] / (n[z] + 1) < 2.0 * w[z] / cells) continue;  // layers would get shorter than 2 cells
      const double r = (L[z] / n[z]) / w[z];
      if (r > worst) {
        worst = r;
        best = z;
      }
    }
    ++n[best >= 0 ? best : longest];
    ++used;
  }
  return n;
}

/// Stage 3 of build_muscle_volume(): the zone lengths along a centre line of length L [m] (muscle_volume.h, step 3).
/// `tendon_area(belly_length)` is the tendon section area [m^2] for a belly of that length.
template <class TendonArea>
std::array<double, kZoneCount> zone_lengths(const MuscleSpec& spec, const HillParameters& h, double L,
                                            const std::string& name, const TendonArea& tendon_area) {
  const double cos_a = std::cos(h.pennation);
  const double s = L / (h.l_opt * cos_a + h.l_slack);
  const double B = s * h.l_opt * cos_a * spec.belly_length_factor;
  check(B < 0.95 * L, "muscle '{}': belly length {:.4f} m must be < 95 % of the centre line {:.4f} m (lower "
        "belly_length_factor)", name, B, L);
  const double T = L - B;
  const double Tp = T * spec.proximal_tendon_share, Td = T - Tp;
  std::array<double, kZoneCount> len{};
  len[0] = Tp * (1.0 - spec.transition_share);
  len[1] = Tp * spec.transition_share;
  len[2] = B;
  len[3] = Td * spec.transition_share;
  len[4] = Td * (1.0 - spec.transition_share);
  // Each end's tendon length T_e (free tendon + transition) against the tendon section width w_t: an end
  // shorter than w_t is fleshy (it joins the belly: e.g. the origins of soleus, tibialis anterior and the
  // vasti); up to 3 w_t it is all transition zone; longer ends keep at least 2 w_t of transition (a gentle
  // taper from the belly to the tendon) and w_t of free tendon, so no zone is a single flat layer.
  const double w_t = std::sqrt(tendon_area(len[2]));
  for (int end = 0; end < 2; ++end) {
    const int zt = end == 0 ? 0 : 4, zr = end == 0 ? 1 : 3;
    const double Te = len[zt] + len[zr];
    if (Te < w_t) {
      len[2] += Te;
      len[zt] = len[zr] = 0.0;
    } else if (Te < 3.0 * w_t) {
      len[zr] = Te;
      len[zt] = 0.0;
    } else {
      len[zr] = std::clamp(len[zr], 2.0 * w_t, Te - w_t);
      len[zt] = Te - len[zr];
    }
  }
  return len;
}

/// Stage 5b: zone, fibre direction, volume and lumped mass of every tetrahedron.
void tet_bookkeeping(MuscleVolume& mv, const std::vector<Vec3>& tangents, const TissueMaterials& materials) {
  const TetMesh& m = mv.swept.mesh;
  const std::size_t nt = m.tets.size();
  mv.tet_zone.resize(nt);
  mv.tet_fibre.resize(nt);
  mv.node_mass.assign(m.nodes.size(), 0.0);
  for (std::size_t t = 0; t < nt; ++t) {
    const int layer = mv.swept.tet_layer[t];
    const Zone z = mv.layer_zone[static_cast<std::size_t>(layer)];
    mv.tet_zone[t] = z;
    mv.tet_fibre[t] = (tangents[static_cast<std::size_t>(layer)] + tangents[static_cast<std::size_t>(layer) + 1])
                          .normalized();
    const double vol = tet_volume(m, static_cast<int>(t));
    const double mass = materials.of(tissue_of(z)).rho * vol;
    auto& zi = mv.zones[static_cast<int>(z)];
    zi.volume += vol;
    zi.mass += mass;
    for (int k : m.tets[t]) mv.node_mass[static_cast<std::size_t>(k)] += 0.25 * mass;
  }
}

/// Stage 6: one fibre strand per cross-section grid line, weighted by its share of the section area.
void add_strands(MuscleVolume& mv, int c) {
  const auto weights = unit_disc_grid_weights(c);
  for (int j = 0; j <= c; ++j)
    for (int i = 0; i <= c; ++i) {
      FibreStrand fs;
      fs.i = i;
      fs.j = j;
      fs.weight = weights[static_cast<std::size_t>(j * (c + 1) + i)];
      for (int k = 0; k <= mv.swept.layers; ++k) fs.nodes.push_back(mv.swept.node(i, j, k));
      fs.segment_zone = mv.layer_zone;
      mv.strands.push_back(std::move(fs));
    }
}

/// Stage 7: the first section's nodes on the origin's body, the last section's on the insertion's.
void add_anchor_sets(MuscleVolume& mv, const Am50Map& map, const PosedPath& pp, int c) {
  const TetMesh& m = mv.swept.mesh;
  const auto fill = [&](NodeSet& ns, const std::string& body, int k) {
    ns.osim_body = body;
    ns.frame = map.body(body).frame;
    for (int j = 0; j <= c; ++j)
      for (int i = 0; i <= c; ++i) {
        const int n = mv.swept.node(i, j, k);
        ns.nodes.push_back(n);
        ns.positions.push_back(m.nodes[static_cast<std::size_t>(n)]);
      }
  };
  fill(mv.origin, pp.origin_body, 0);
  fill(mv.insertion, pp.insertion_body, mv.swept.layers);
}

/// Stage 8: each tetrahedron's mass to the AM50 frame whose bone axis is nearest to its centroid.
void attribute_mass(MuscleVolume& mv, const MuscleContext& ctx, const FramePoses& poses) {
  const TetMesh& m = mv.swept.mesh;
  struct Axis {
    std::string frame;
    Vec3 a, b;
  };
  std::vector<Axis> axes;
  for (const auto& [frame, ab] : ctx.reference->axes) {
    auto pit = poses.find(frame);
    auto rit = ctx.reference->frames.find(frame);
    if (pit == poses.end() || rit == ctx.reference->frames.end()) continue;
    const Pose X = pit->second * rit->second.inverse();  // reference body-model frame -> W for this frame
    axes.push_back({frame, X.transform(ab.first), X.transform(ab.second)});
  }
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const double mass = ctx.materials->of(tissue_of(mv.tet_zone[t])).rho * tet_volume(m, static_cast<int>(t));
    std::string best = mv.origin.frame;
    double dmin = std::numeric_limits<double>::infinity();
    const Vec3 x = tet_centroid(m, static_cast<int>(t));
    for (const auto& ax : axes) {
      const double dd = point_segment_distance(x, ax.a, ax.b);
      if (dd < dmin) {
        dmin = dd;
        best = ax.frame;
      }
    }
    mv.mass_by_frame[best] += mass;
  }
}

}  // namespace

PosedPath posed_path(const MuscleSpec& spec, char side, const MuscleContext& ctx, const FramePoses& poses,
                     const MeshSettings& mesh) {
  const MusclePath path =
      muscle_path(path_spec(spec), side, *ctx.model, *ctx.map, *ctx.reference, ctx.shape->specific_tension);
  PosedPath out;
  out.points = posed_points(path, poses);
  out.origin_body = path.points.front().osim_body;
  out.insertion_body = path.points.back().osim_body;
  out.cut_length = path.cut_length;
  out.hill = path.hill;
  if (mesh.wrap) out.points = wrap_path(out.points, posed_wraps(path, poses));
  return out;
}

MuscleVolume build_muscle_volume(const MuscleSpec& spec, char side, const MuscleContext& ctx, const FramePoses& poses,
                                 const MeshSettings& mesh) {
  check(ctx.model && ctx.map && ctx.reference && ctx.shape && ctx.materials,
        "muscle '{}': incomplete MuscleContext", spec.name);
  check(side == 'r' || side == 'l', "muscle '{}': side must be 'r' or 'l', got '{}'", spec.name, side);
  check_spec(spec);
  require(mesh.cross_section_cells >= 1, "muscle mesh", "cross_section_cells", ">= 1", mesh.cross_section_cells);
  require(mesh.elements_per_length >= 1, "muscle mesh", "elements_per_length", ">= 1", mesh.elements_per_length);
  const ShapeSettings& shape = *ctx.shape;
  const OsimMuscle& om = ctx.model->muscle(spec.osim + suffix(side));
  MuscleVolume mv;
  mv.name = spec.name + suffix(side);
  mv.osim_muscle = om.name;
  mv.side = side;
  mv.active = spec.active;

  // 1. Path and AM50-scaled Hill parameters (bodies/paths/muscle_path.h, shared with the 1D muscles).
  const PosedPath pp = posed_path(spec, side, ctx, poses, mesh);
  mv.path = pp.points;
  mv.hill = pp.hill;
  const HillParameters& h = mv.hill;

  // 2. Centre line.
  Centerline cl(pp.points, mesh.spline_samples, "muscle centre line");
  const double L = cl.length();
  mv.length = L;

  // 3. Zone lengths.
  const double V = h.pcsa * h.l_opt;
  const auto tendon_area = [&](double belly_length) {
    return std::max({h.f_max / shape.tendon_stress, shape.min_tendon_area_fraction * V / belly_length,
                     std::numbers::pi * shape.min_tendon_radius * shape.min_tendon_radius});
  };
  const std::array<double, kZoneCount> len = zone_lengths(spec, h, L, mv.name, tendon_area);

  // 4. Areas (continuous estimates for the layer allocation).
  const double Bz = len[2];
  const double e = shape.belly_end_area_fraction;
  const double A_mean = V / Bz;
  const double A_t = tendon_area(Bz);
  std::array<double, kZoneCount> width{};
  width[0] = width[4] = std::sqrt(A_t);
  width[1] = width[3] = std::sqrt(A_t);
  width[2] = std::sqrt(e * A_mean);
  const auto nl = allocate_layers(len, width, mesh.elements_per_length, mesh.cross_section_cells, mv.name);

  // Stations.
  std::vector<double> st{0.0};
  for (int z = 0; z < kZoneCount; ++z) {
    mv.zones[z].zone = static_cast<Zone>(z);
    mv.zones[z].first_layer = static_cast<int>(st.size()) - 1;
    mv.zones[z].layers = nl[z];
    mv.zones[z].length = len[z];
    const double s0 = st.back();
    for (int k = 1; k <= nl[z]; ++k) {
      st.push_back(s0 + len[z] * k / nl[z]);
      mv.layer_zone.push_back(static_cast<Zone>(z));
    }
  }
  st.back() = L;
  const double sb0 = len[0] + len[1], sb1 = sb0 + Bz;
  const auto g = [&](double sv) {
    const double u = std::clamp((sv - sb0) / Bz, 0.0, 1.0);
    return e + (1.0 - e) * std::sin(std::numbers::pi * u);
  };
  // 2b. Orientation of the major axis at mid-belly, and the station frames.
  {
    const BodyMap& bm = ctx.map->body(pp.origin_body);
    Vec3 d = spec.major_axis.normalized();
    if (side == 'l') d.y() = -d.y();
    cl.align_normal(0.5 * (sb0 + sb1), frame_pose(poses, bm.frame, mv.name).rotate(d));
  }
  std::vector<CurveFrame> frames;
  for (double sv : st) frames.push_back(cl.at(sv));

  // Belly peak area A_m: first from the trapezoidal volume over the belly stations (chord lengths), then
  // corrected on the mesh itself (bent layers lose volume against the chord estimate) until the belly's
  // tetrahedra hold V within 0.01 %.
  double integral = 0.0;
  for (std::size_t k = 0; k + 1 < st.size(); ++k)
    if (mv.layer_zone[k] == Zone::belly)
      integral += 0.5 * (g(st[k]) + g(st[k + 1])) * (frames[k + 1].p - frames[k].p).norm();
  double A_m = V / integral;
  // Where a station lies between tendon (0) and belly (1): 1 in the belly, 0 in a free tendon, linear across a
  // transition zone. Radius and ellipse aspect blend with it (tendons are round).
  const auto belly_weight = [&](std::size_t k) {
    const double sv = st[k];
    // The zone of a station: that of the layer after it (the last station: the last layer).
    const Zone z = mv.layer_zone[std::min(k, mv.layer_zone.size() - 1)];
    const double eps = 1e-12;
    if (sv >= sb0 - eps && sv <= sb1 + eps) return 1.0;
    if (z == Zone::proximal_tendon || z == Zone::distal_tendon) return 0.0;
    double u = 1.0;
    if (sv < sb0)
      u = len[1] > 0.0 ? (sv - len[0]) / len[1] : 1.0;
    else
      u = len[3] > 0.0 ? (sb1 + len[3] - sv) / len[3] : 1.0;
    return std::clamp(u, 0.0, 1.0);
  };
  const auto area = [&](std::size_t k) {
    const double sv = st[k];
    if (sv >= sb0 - 1e-12 && sv <= sb1 + 1e-12) return A_m * g(sv);
    const double r = std::sqrt(A_t) + (std::sqrt(e * A_m) - std::sqrt(A_t)) * belly_weight(k);
    return r * r;
  };
  const auto aspect = [&](std::size_t k) { return 1.0 + (spec.aspect - 1.0) * belly_weight(k); };

  // 5. Sections and mesh.
  const int c = mesh.cross_section_cells;
  const double grid_area = unit_disc_grid_area(c);
  std::vector<Vec3> tangents;
  for (const auto& f : frames) tangents.push_back(f.t);
  for (int iter = 0; iter < 8; ++iter) {
    std::vector<SweepSection> sections;
    mv.section_area.clear();
    for (std::size_t k = 0; k < st.size(); ++k) {
      const CurveFrame& f = frames[k];
      const double A = area(k);
      SweepSection sec;
      sec.centre = f.p;
      sec.n = f.n;
      sec.b = f.b;
      const double asp = aspect(k);
      sec.semi_n = std::sqrt(A * asp / grid_area);
      sec.semi_b = sec.semi_n / asp;
      sections.push_back(sec);
      mv.section_area.push_back(A);
    }
    try {
      mv.swept = sweep_mesh(sections, c);
    } catch (const NumericalError& err) {
      throw NumericalError(fmt::format("muscle '{}': {}", mv.name, err.what()));
    }
    double Vb = 0.0;
    for (std::size_t t = 0; t < mv.swept.mesh.tets.size(); ++t)
      if (mv.layer_zone[static_cast<std::size_t>(mv.swept.tet_layer[t])] == Zone::belly)
        Vb += tet_volume(mv.swept.mesh, static_cast<int>(t));
    if (std::abs(Vb / V - 1.0) < 1e-4) break;
    A_m *= V / Vb;
  }
  tet_bookkeeping(mv, tangents, *ctx.materials);
  add_strands(mv, c);
  add_anchor_sets(mv, *ctx.map, pp, c);
  attribute_mass(mv, ctx, poses);
  return mv;
}

}  // namespace ped::bodies::soft
