#include "bodies/soft/body_muscles.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>

#include "bodies/soft/bone_contact.h"
#include "bodies/soft/stability.h"
#include "engine/core/error.h"

namespace ped::bodies::soft {

namespace {

const Segment& seg(const BodyModel& m, const std::string& name) { return m.segment(name); }

/// Unit fibre direction per node: the normalised sum of the fibre directions of the node's tetrahedra.
std::vector<Vec3> node_fibres(const MuscleVolume& v) {
  std::vector<Vec3> f(v.mesh().nodes.size(), Vec3::Zero());
  for (std::size_t t = 0; t < v.mesh().tets.size(); ++t)
    for (int n : v.mesh().tets[t]) f[static_cast<std::size_t>(n)] += v.tet_fibre[t];
  for (auto& x : f)
    if (x.norm() > 0.0) x.normalize();
  return f;
}

/// Deepest overlap r - d [m] of the given nodes (displaced by `offset` [m]) with the bones, and the shape of it
/// (-1: none inside).
std::pair<double, int> deepest_overlap(const std::vector<Vec3>& x, const std::vector<int>& nodes, const Vec3& offset,
                                       const std::vector<BoneGeometry>& shapes) {
  std::pair<double, int> out{0.0, -1};
  for (int n : nodes)
    for (std::size_t g = 0; g < shapes.size(); ++g) {
      const double pen = shapes[g].radius - closest_on_axis(x[static_cast<std::size_t>(n)] + offset, shapes[g]).distance;
      if (pen > out.first) out = {pen, static_cast<int>(g)};
    }
  return out;
}

/// Builds the inner sections of a volume around its bones: each section (not the anchored end sections) whose
/// nodes lie inside a bone moves rigidly away from it, along the perpendicular from the bone's axis to the
/// section's centre, by the smallest distance that clears every node by `margin` [m] (bisection; repeated for a
/// second bone), so that the section keeps its shape and its tetrahedra their quality. A section that would move
/// by more than 1.5 times its half-width stays (its nodes are carved afterwards). Returns the largest shift [m].
double shift_sections_off_bones(MuscleVolume& v, const std::vector<BoneGeometry>& shapes, double margin) {
  auto& x = v.swept.mesh.nodes;
  const int c = v.swept.cells;
  double largest = 0.0;
  std::vector<BoneGeometry> grown = shapes;  // clearance: outside r + margin
  for (auto& g : grown) g.radius += margin;
  for (int k = 1; k < v.swept.layers; ++k) {
    std::vector<int> nodes;
    Vec3 centre = Vec3::Zero();
    for (int j = 0; j <= c; ++j)
      for (int i = 0; i <= c; ++i) {
        nodes.push_back(v.swept.node(i, j, k));
        centre += x[static_cast<std::size_t>(nodes.back())];
      }
    centre /= static_cast<double>(nodes.size());
    double half_width = 0.0;
    for (int n : nodes) half_width = std::max(half_width, (x[static_cast<std::size_t>(n)] - centre).norm());
    Vec3 total = Vec3::Zero();
    for (int pass = 0; pass < 3; ++pass) {
      const auto [pen, g] = deepest_overlap(x, nodes, total, grown);
      if (g < 0) break;
      const AxisPoint ap = closest_on_axis(centre + total, shapes[static_cast<std::size_t>(g)]);
      Vec3 u = centre + total - ap.closest;
      const Vec3 axis = shapes[static_cast<std::size_t>(g)].b - shapes[static_cast<std::size_t>(g)].a;
      if (axis.norm() > 0.0) u -= u.dot(axis.normalized()) * axis.normalized();  // across the bone
      if (!(u.norm() > 1e-9)) break;
      u.normalize();
      double lo = 0.0, hi = 1.5 * half_width - total.norm();
      if (hi <= 0.0 || deepest_overlap(x, nodes, total + hi * u, grown).second >= 0) break;  // too far: carve instead
      for (int it = 0; it < 30; ++it) {
        const double mid = 0.5 * (lo + hi);
        (deepest_overlap(x, nodes, total + mid * u, grown).second >= 0 ? lo : hi) = mid;
      }
      total += hi * u;
    }
    for (int n : nodes) x[static_cast<std::size_t>(n)] += total;
    largest = std::max(largest, total.norm());
  }
  return largest;
}

/// Stage 1b of plan_soft_legs (with node-bone contact): the nodes of each volume that lie inside its own leg's
/// bones in the posture of t = 0 are moved out to the bone surface + margin [m] (carve_bone_overlaps), so that
/// the rest state is contact-free and stress-free; the anchored end sections stay (they ride on the bones).
void carve_volumes(SoftLegPlan& plan, const BodyModel& model, const std::vector<bodies::Pose>& poses, double margin) {
  std::map<char, std::vector<BoneGeometry>> bones;
  for (MuscleVolume& v : plan.legs.volumes) {
    if (!bones.count(v.side)) bones[v.side] = leg_bone_geometry(model, poses, v.side);
    const auto& shapes = bones[v.side];
    std::vector<char> skip(v.mesh().nodes.size(), 0);
    for (const NodeSet* set : {&v.origin, &v.insertion})
      for (int n : set->nodes) skip[static_cast<std::size_t>(n)] = 1;
    const BoneOverlapReport before = bone_overlaps(v.swept.mesh.nodes, shapes, skip);
    if (before.nodes_inside == 0) continue;
    const double shift = shift_sections_off_bones(v, shapes, margin);
    const int carved = carve_bone_overlaps(v.swept.mesh.nodes, shapes, margin, skip);
    plan.overlaps.push_back({v.name, before.nodes_inside, before.deepest, shift, carved});
    plan.carved_nodes += carved;
    for (std::size_t t = 0; t < v.mesh().tets.size(); ++t)
      if (!(tet_volume(v.mesh(), static_cast<int>(t)) > 0.0))
        throw NumericalError(fmt::format("muscle '{}': moving its nodes out of its bones inverted tetrahedron {} (a "
                                         "node {:.1f} mm deep; finer mesh or another posture?)",
                                         v.name, t, 1e3 * before.deepest));
  }
}

/// Reference position (body-model frame) of a segment's frame origin.
Vec3 origin_ref(const BodyModel& m, const std::string& name) { return seg(m, name).reference.p; }

/// The segment an AM50 frame rides on, and the frame's reference pose.
struct FrameCarrier {
  int segment = -1;
  bodies::Pose reference;  // body-model convention
};

FrameCarrier carrier(const BodyModel& m, const std::string& frame) {
  FrameCarrier c;
  if (frame == "pelvis") {
    c.segment = m.root;
    c.reference = bodies::Pose{0.5 * (origin_ref(m, "femur_r_1") + origin_ref(m, "femur_l_1")), Quat::Identity()};
    return c;
  }
  // flexible bones: the first (proximal) piece carries the bone frame (origin at the proximal joint centre)
  const int first_piece = m.segment_index(frame + "_1");
  c.segment = first_piece >= 0 && m.segments[static_cast<std::size_t>(first_piece)].bone == frame
                  ? first_piece
                  : m.segment_index(frame);
  check(c.segment >= 0, "body model '{}': no segment carries the AM50 frame '{}' (expected '{}_1' or '{}')", m.name,
        frame, frame, frame);
  const Segment& g = m.segments[static_cast<std::size_t>(c.segment)];
  c.reference = g.reference;
  // the patella segment is hinged at the knee joint centre; the OpenSim patella frame is the patella itself
  if (g.anatomical == "patella") c.reference.p = g.reference.apply(g.com);
  return c;
}

const std::vector<std::string>& frame_names() {
  static const std::vector<std::string> names{"pelvis",    "femur_r", "patella_r", "tibia_r", "foot_r",
                                              "femur_l",   "patella_l", "tibia_l", "foot_l"};
  return names;
}

}  // namespace

Am50Reference am50_reference(const BodyModel& m) {
  Am50Reference ref;
  for (const auto& f : frame_names()) ref.frames[f] = to_engine_pose(carrier(m, f).reference);
  const Vec3 hjc_r = origin_ref(m, "femur_r_1"), hjc_l = origin_ref(m, "femur_l_1");
  ref.lengths["hip_width"] = (hjc_r - hjc_l).norm();
  ref.lengths["thigh_length"] = (origin_ref(m, "tibia_r_1") - hjc_r).norm();
  ref.lengths["shank_length"] = (origin_ref(m, "foot_r") - origin_ref(m, "tibia_r_1")).norm();
  const Segment& foot_r = seg(m, "foot_r");
  ref.lengths["foot_length"] = (foot_r.axis_to - foot_r.axis_from).norm();
  for (const char* s : {"_r", "_l"}) {
    const std::string sx = s;
    const Vec3 hjc = origin_ref(m, "femur" + sx + "_1"), kjc = origin_ref(m, "tibia" + sx + "_1");
    const Segment& foot = seg(m, "foot" + sx);
    const Vec3 ajc = foot.reference.p;
    ref.axes["femur" + sx] = {hjc, kjc};
    ref.axes["tibia" + sx] = {kjc, ajc};
    ref.axes["foot" + sx] = {foot.reference.apply(foot.axis_from), foot.reference.apply(foot.axis_to)};
  }
  ref.axes["pelvis"] = {hjc_r, hjc_l};
  return ref;
}

FramePoses frame_poses(const BodyModel& m, const std::vector<bodies::Pose>& poses) {
  check(poses.size() == m.segments.size(), "frame_poses: body model '{}' has {} segments, got {} poses", m.name,
        m.segments.size(), poses.size());
  FramePoses out;
  for (const auto& f : frame_names()) {
    const FrameCarrier c = carrier(m, f);
    const Segment& g = m.segments[static_cast<std::size_t>(c.segment)];
    out[f] = to_engine_pose(poses[static_cast<std::size_t>(c.segment)] * (g.reference.inverse() * c.reference));
  }
  return out;
}

std::vector<int> frame_segments(const BodyModel& m, const std::string& frame) {
  std::vector<int> out;
  for (std::size_t i = 0; i < m.segments.size(); ++i)
    if (m.segments[i].bone == frame) out.push_back(static_cast<int>(i));
  if (out.empty()) {
    const int i = frame == "pelvis" ? m.root : m.segment_index(frame);
    if (i >= 0) out.push_back(i);
  }
  check(!out.empty(), "body model '{}': no segment for the AM50 frame '{}'", m.name, frame);
  return out;
}

int SoftLegPlan::substeps(double dt) const { return substeps_for(dt, h_stable); }

SoftLegPlan plan_soft_legs(const MuscleLibrary& lib, const BodyModel& model, const std::vector<bodies::Pose>& poses,
                           const MeshSettings& mesh, const SoftLegOptions& options) {
  SoftLegPlan plan;
  plan.tether = {lib.materials.tether_frequency_hz, lib.materials.tether_damping_ratio,
                 lib.materials.tether_nodes == "surface", lib.materials.tether_nodes == "belly",
                 lib.materials.tether_free_along_fibre};
  plan.bone_cover = lib.materials.bone_cover;
  plan.bone_contact_frequency_hz = lib.materials.bone_contact_frequency_hz;
  plan.bone_contact_damping_ratio = lib.materials.bone_contact_damping_ratio;
  const Am50Reference ref = am50_reference(model);
  plan.legs = build_leg_muscles(lib, ref, frame_poses(model, poses), mesh, options.sides);
  if (plan.bone_contact_frequency_hz > 0.0) carve_volumes(plan, model, poses, lib.materials.bone_contact_carve_margin);
  plan.mass = mass_report(plan.legs.volumes);

  // Soft mass out of the bones.
  plan.model = model;
  plan.segment_soft_mass.assign(model.segments.size(), 0.0);
  for (const auto& [frame, soft] : plan.mass.by_frame) {
    auto segs = frame_segments(model, frame);
    // A flexible bone's end pieces (at the joints) keep their mass: the soft mass is that of the bellies, which
    // lie along the shaft (the ends carry tendons), and the short end pieces set the explicit stability of the
    // joint laws and posture holding (bodies/assemble.h); the interior pieces take it in proportion to their mass.
    if (segs.size() >= 3) segs = std::vector<int>(segs.begin() + 1, segs.end() - 1);
    double carrier_mass = 0.0;
    for (int i : segs) carrier_mass += model.segments[static_cast<std::size_t>(i)].mass;
    const double keep = 1.0 - soft / carrier_mass;
    check(keep >= options.min_remaining_fraction,
          "body model '{}': the soft muscles attributed to '{}' weigh {:.3f} kg of its {:.3f} kg; at least {:g} of the "
          "mass must stay in the bones (coarser attribution or fewer muscles?)",
          model.name, frame, soft, carrier_mass, options.min_remaining_fraction);
    for (int i : segs) {
      Segment& g = plan.model.segments[static_cast<std::size_t>(i)];
      plan.segment_soft_mass[static_cast<std::size_t>(i)] += g.mass * (1.0 - keep);
      g.mass *= keep;
      g.inertia *= keep;
    }
  }

  // Engine descriptions (anchors come with the assembled bodies) and the stable sub-step.
  SoftBodyOptions so;
  so.surface = options.surface;
  for (const MuscleVolume& v : plan.legs.volumes) {
    SoftMuscleBody b = to_soft_body(v, carrier_materials(v, lib.materials), so);
    const engine::SoftStableStep st = engine::estimate_soft_stable_dt(b.desc);
    if (st.h_crit < plan.h_stable) {
      plan.h_stable = st.h_crit;
      plan.h_stable_body = v.name;
    }
    plan.bodies.push_back(std::move(b));
  }
  return plan;
}

SoftLegs add_soft_legs(engine::World& world, const AssembledBody& body, const SoftLegPlan& plan,
                       const SoftLegOptions& options) {
  const BodyModel& m = body.model;
  check(m.segments.size() == plan.model.segments.size() && body.bodies.size() == m.segments.size(),
        "add_soft_legs: the assembled body '{}' is not the planned model ({} vs {} segments)", m.name,
        m.segments.size(), plan.model.segments.size());
  for (std::size_t i = 0; i < m.segments.size(); ++i)
    check(std::abs(m.segments[i].mass - plan.model.segments[i].mass) <= 1e-12 * (1.0 + plan.model.segments[i].mass),
          "add_soft_legs: segment '{}' has {:g} kg, the plan {:g} kg: assemble plan.model", m.segments[i].name,
          m.segments[i].mass, plan.model.segments[i].mass);
  const std::vector<bodies::Pose> poses = segment_poses(world, body);
  const auto pick = [&](const NodeSet& set, const Vec3& x) {
    const auto segs = frame_segments(m, set.frame);
    int best = segs.front();
    double dmin = std::numeric_limits<double>::infinity();
    for (int i : segs) {
      const Segment& g = m.segments[static_cast<std::size_t>(i)];
      const bodies::Pose& X = poses[static_cast<std::size_t>(i)];
      const double d = point_segment_distance(x, X.apply(g.axis_from), X.apply(g.axis_to));
      if (d < dmin) {
        dmin = d;
        best = i;
      }
    }
    return body.bodies[static_cast<std::size_t>(best)];
  };
  SoftLegs out;
  for (std::size_t k = 0; k < plan.bodies.size(); ++k) {
    const MuscleVolume& v = plan.legs.volumes[k];
    engine::SoftBodyDesc d = plan.bodies[k].desc;
    d.anchors.clear();
    for (const NodeSet* set : {&plan.bodies[k].origin, &plan.bodies[k].insertion})
      for (std::size_t i = 0; i < set->nodes.size(); ++i)
        d.anchors.push_back({set->nodes[i], pick(*set, set->positions[i])});
    // the collision group of the muscle's leg (the filter of its femur's first piece)
    const int femur = m.segment_index(std::string("femur_") + v.side + "_1");
    check(femur >= 0, "add_soft_legs: body model '{}' has no segment 'femur_{}_1'", m.name, v.side);
    d.filter = world.body_desc(body.bodies[static_cast<std::size_t>(femur)]).filter;
    if (!options.collide_with_other_body_parts) {  // the body's own group bits out of the mask
      std::uint32_t body_bits = 0;
      for (auto b : body.bodies) body_bits |= world.body_desc(b).filter.group;
      d.filter.mask &= ~body_bits;
    }
    d.surface = options.surface;
    out.ids.push_back(world.add_soft_body(d));
    out.names.push_back(d.name);
    out.node_fibre.push_back(node_fibres(v));
    std::vector<char> belly(v.mesh().nodes.size(), 0);
    for (std::size_t t = 0; t < v.mesh().tets.size(); ++t)
      if (v.tet_zone[t] == Zone::belly)
        for (int n : v.mesh().tets[t]) belly[static_cast<std::size_t>(n)] = 1;
    out.node_belly.push_back(std::move(belly));
    out.nodes += d.nodes.size();
    out.tets += d.tets.size();
    out.anchors += d.anchors.size();
  }
  if (!options.soft_soft_between_legs)
    for (std::size_t a = 0; a < out.ids.size(); ++a)
      for (std::size_t b = a + 1; b < out.ids.size(); ++b)
        if (plan.legs.volumes[a].side != plan.legs.volumes[b].side) world.exclude_collision(out.ids[a], out.ids[b]);
  return out;
}

Tethers make_tethers(const engine::World& world, const AssembledBody& body, const SoftLegs& legs,
                     const TetherSettings& settings) {
  require(settings.frequency_hz >= 0.0 && std::isfinite(settings.frequency_hz), "soft-muscle tether", "frequency_hz",
          ">= 0 Hz", settings.frequency_hz, "Hz");
  require(settings.damping_ratio >= 0.0 && std::isfinite(settings.damping_ratio), "soft-muscle tether",
          "damping_ratio", ">= 0", settings.damping_ratio);
  Tethers t;
  if (settings.frequency_hz == 0.0) return t;
  const BodyModel& m = body.model;
  const std::vector<bodies::Pose> poses = segment_poses(world, body);
  const double w = 2.0 * std::numbers::pi * settings.frequency_hz;
  for (std::size_t k = 0; k < legs.ids.size(); ++k) {
    const auto& d = world.soft_body_desc(legs.ids[k]);
    // 1 = tethered: free (not anchored) and, with surface_only, on the volume's surface
    std::vector<char> tied(d.nodes.size(), settings.surface_only ? 0 : 1);
    if (settings.surface_only)
      for (const auto& tri : boundary_triangles(d.tets))
        for (int n : tri) tied[static_cast<std::size_t>(n)] = 1;
    for (const auto& a : d.anchors) tied[static_cast<std::size_t>(a.node)] = 0;
    if (settings.belly_only && k < legs.node_belly.size())
      for (std::size_t i = 0; i < tied.size(); ++i) tied[i] = tied[i] && legs.node_belly[k][i];
    // candidate segments: the muscle's leg (its collision group) and the pelvis
    std::vector<int> cand;
    for (std::size_t g = 0; g < m.segments.size(); ++g)
      if (static_cast<int>(g) == m.root ||
          world.body_desc(body.bodies[g]).filter.group == d.filter.group)
        cand.push_back(static_cast<int>(g));
    const auto x = world.node_positions(legs.ids[k]);
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!tied[i]) continue;
      int best = cand.front();
      double dmin = std::numeric_limits<double>::infinity();
      for (int g : cand) {
        const Segment& sg = m.segments[static_cast<std::size_t>(g)];
        const bodies::Pose& X = poses[static_cast<std::size_t>(g)];
        const double dd = point_segment_distance(x[i], X.apply(sg.axis_from), X.apply(sg.axis_to));
        if (dd < dmin) {
          dmin = dd;
          best = g;
        }
      }
      const engine::Pose X_WB = world.pose(body.bodies[static_cast<std::size_t>(best)]);
      const double mass = d.node_mass[i];
      Vec3 fibre = Vec3::Zero();
      if (settings.free_along_fibre && k < legs.node_fibre.size()) fibre = X_WB.inverse().rotate(legs.node_fibre[k][i]);
      t.links.push_back({static_cast<int>(k), static_cast<int>(i), best, X_WB.inverse().transform(x[i]), fibre,
                         mass * w * w, 2.0 * settings.damping_ratio * mass * w});
    }
  }
  return t;
}

void apply_tethers(engine::World& world, const AssembledBody& body, const SoftLegs& legs, Tethers& t, double dt) {
  if (t.links.empty()) return;
  std::vector<std::vector<Vec3>> x(legs.ids.size()), v(legs.ids.size());
  for (std::size_t k = 0; k < legs.ids.size(); ++k) {
    x[k] = world.node_positions(legs.ids[k]);
    v[k] = world.node_velocities(legs.ids[k]);
  }
  // one state query per segment (not per link: about 3 800 links share a few dozen segments)
  std::vector<engine::BodyState> seg(body.bodies.size());
  for (std::size_t g = 0; g < body.bodies.size(); ++g) seg[g] = world.body_state(body.bodies[g]);
  double stored = 0.0, power = 0.0;
  for (const auto& l : t.links) {
    const engine::BodyId b = body.bodies[static_cast<std::size_t>(l.segment)];
    const engine::BodyState& sb = seg[static_cast<std::size_t>(l.segment)];
    const Vec3 target = sb.pose.transform(l.local);
    const Vec3 v_target = sb.linear_velocity + sb.angular_velocity.cross(target - sb.pose.position);  // World::point_velocity
    Vec3 d = target - x[static_cast<std::size_t>(l.soft)][static_cast<std::size_t>(l.node)];
    Vec3 dv = v_target - v[static_cast<std::size_t>(l.soft)][static_cast<std::size_t>(l.node)];
    if (l.fibre != Vec3::Zero()) {  // free along the fibre: only the components across it
      const Vec3 f = sb.pose.rotate(l.fibre);
      d -= d.dot(f) * f;
      dv -= dv.dot(f) * f;
    }
    const Vec3 f = l.k * d + l.c * dv;
    world.add_nodal_force(legs.ids[static_cast<std::size_t>(l.soft)], l.node, f);
    world.add_force(b, -f, target);
    stored += 0.5 * l.k * d.squaredNorm();
    power += l.c * dv.squaredNorm();
  }
  t.stored = stored;
  t.dissipated += power * dt;
}

double soft_anchor_error_max(const engine::World& world, const SoftLegs& legs) {
  double e = 0.0;
  for (auto id : legs.ids) e = std::max(e, world.soft_anchor_error_max(id));
  return e;
}

double soft_min_volume_ratio(const engine::World& world, const SoftLegs& legs) {
  double j = std::numeric_limits<double>::infinity();
  for (auto id : legs.ids) j = std::min(j, world.soft_min_volume_ratio(id));
  return j;
}

}  // namespace ped::bodies::soft
