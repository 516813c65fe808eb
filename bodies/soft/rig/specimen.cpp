#include "bodies/soft/rig/specimen.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "bodies/soft/soft_body.h"
#include "bodies/soft/stability.h"
#include "engine/core/error.h"

namespace ped::bodies::soft::rig {

const char* to_string(FibreKind k) {
  switch (k) {
    case FibreKind::passive: return "passive";
    case FibreKind::ehtm: return "ehtm";
    case FibreKind::ehtm_modified: return "ehtm_modified";
    case FibreKind::mat_s15: return "mat_s15";
  }
  return "?";
}

namespace {

/// The two-body OpenSim model of a straight muscle of length L [m]: "upper" welded to the ground 1 m up, "lower"
/// 0.4 m below it on a pin joint "knee"; the muscle m_r runs from L/2 above the knee to L/2 below it.
std::string straight_osim(const muscles::EhtmParameters& p, double pennation, double L) {
  return fmt::format(R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="specimen">
    <BodySet name="bodyset"><objects>
      <Body name="upper"><mass>1</mass><mass_center>0 -0.2 0</mass_center></Body>
      <Body name="lower"><mass>1</mass><mass_center>0 -0.2 0</mass_center></Body>
    </objects></BodySet>
    <JointSet name="jointset"><objects>
      <WeldJoint name="hip">
        <socket_parent_frame>ground_offset</socket_parent_frame>
        <socket_child_frame>upper_offset</socket_child_frame>
        <frames>
          <PhysicalOffsetFrame name="ground_offset"><socket_parent>/ground</socket_parent>
            <translation>0 1 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
          <PhysicalOffsetFrame name="upper_offset"><socket_parent>/bodyset/upper</socket_parent>
            <translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
        </frames>
      </WeldJoint>
      <PinJoint name="knee">
        <socket_parent_frame>upper_offset</socket_parent_frame>
        <socket_child_frame>lower_offset</socket_child_frame>
        <coordinates>
          <Coordinate name="knee_angle"><default_value>0</default_value><range>-2 0.5</range></Coordinate>
        </coordinates>
        <frames>
          <PhysicalOffsetFrame name="upper_offset"><socket_parent>/bodyset/upper</socket_parent>
            <translation>0 -0.4 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
          <PhysicalOffsetFrame name="lower_offset"><socket_parent>/bodyset/lower</socket_parent>
            <translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
        </frames>
      </PinJoint>
    </objects></JointSet>
    <ForceSet name="forceset"><objects>
      <Thelen2003Muscle name="m_r">
        <GeometryPath name="geometrypath">
          <PathPointSet><objects>
            <PathPoint name="m_r-P1"><socket_parent_frame>/bodyset/upper</socket_parent_frame>
              <location>0 {:.17g} 0</location></PathPoint>
            <PathPoint name="m_r-P2"><socket_parent_frame>/bodyset/lower</socket_parent_frame>
              <location>0 {:.17g} 0</location></PathPoint>
          </objects></PathPointSet>
        </GeometryPath>
        <max_isometric_force>{:.17g}</max_isometric_force>
        <optimal_fiber_length>{:.17g}</optimal_fiber_length>
        <tendon_slack_length>{:.17g}</tendon_slack_length>
        <pennation_angle_at_optimal>{:.17g}</pennation_angle_at_optimal>
      </Thelen2003Muscle>
    </objects></ForceSet>
  </Model>
</OpenSimDocument>
)",
                     -0.4 + 0.5 * L, -0.5 * L, p.f_max, p.l_ce_opt, p.l_see0, pennation);
}

/// upper -> femur_r (origin: hip centre), lower -> tibia_r (origin: knee centre); scale thigh_length / |hip - knee| = 1.
MapSpec straight_map() {
  MapSpec s;
  s.model_file = "inline";
  BodyMapSpec u;
  u.osim_body = "upper";
  u.frame = "femur_r";
  u.origin = BodyMapSpec::Origin::joint;
  u.origin_joints = {"hip"};
  u.scale_joints = {"hip", "knee"};
  u.am50_length = "thigh_length";
  BodyMapSpec l;
  l.osim_body = "lower";
  l.frame = "tibia_r";
  l.origin = BodyMapSpec::Origin::joint;
  l.origin_joints = {"knee"};
  l.scale_same_as = "upper";
  s.bodies = {u, l};
  return s;
}

Am50Reference straight_reference() {
  Am50Reference r;
  r.lengths["thigh_length"] = 0.4;
  const Vec3 hip(0, 0, 1.0), knee(0, 0, 0.6), ankle(0, 0, 0.2);
  r.frames["femur_r"] = paths::Pose::from(hip);
  r.frames["tibia_r"] = paths::Pose::from(knee);
  r.axes["femur_r"] = {hip, knee};
  r.axes["tibia_r"] = {knee, ankle};
  return r;
}

Vec3 centroid(const std::vector<Vec3>& p) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& x : p) c += x / static_cast<double>(p.size());
  return c;
}

/// The belly segment range [first, last] of a strand (indices into its segments).
std::pair<int, int> belly_segments(const FibreStrand& s) {
  int first = -1, last = -1;
  for (std::size_t j = 0; j < s.segment_zone.size(); ++j)
    if (s.segment_zone[j] == Zone::belly) {
      if (first < 0) first = static_cast<int>(j);
      last = static_cast<int>(j);
    }
  return {first, last};
}

/// Area of section k of a swept mesh at node positions x, projected on `normal` (the quads of its grid) [m^2].
double section_area(const SweptMesh& m, int k, const std::vector<Vec3>& x, const Vec3& normal) {
  double a = 0.0;
  for (int j = 0; j < m.cells; ++j)
    for (int i = 0; i < m.cells; ++i) {
      const Vec3& p00 = x[static_cast<std::size_t>(m.node(i, j, k))];
      const Vec3& p10 = x[static_cast<std::size_t>(m.node(i + 1, j, k))];
      const Vec3& p11 = x[static_cast<std::size_t>(m.node(i + 1, j + 1, k))];
      const Vec3& p01 = x[static_cast<std::size_t>(m.node(i, j + 1, k))];
      a += 0.5 * std::abs((p11 - p00).cross(p01 - p10).dot(normal));
    }
  return a;
}

}  // namespace

MuscleVolume build_specimen_volume(const SpecimenSpec& spec) {
  const muscles::EhtmParameters& p = spec.ehtm;
  const double L = p.l_ce_opt * std::cos(spec.pennation) + p.l_see0;
  check(L > 0.0 && L < 0.79, "specimen '{}': length l_CE,opt cos(alpha) + l_SEE,0 must be in (0, 0.79) m, got {:g} m",
        spec.name, L);
  const OsimModel model = parse_osim(straight_osim(p, spec.pennation, L), spec.name + ".osim");
  const Am50Reference ref = straight_reference();
  const Am50Map map = build_am50_map(model, straight_map(), ref);
  const MuscleContext ctx{&model, &map, &ref, &spec.section, &spec.materials};
  MuscleSpec shape = spec.shape;
  shape.name = spec.name;
  shape.osim = "m";
  return build_muscle_volume(shape, 'r', ctx, ref.frames, spec.mesh);
}

// ---------------------------------------------------------------------------------------------------------------

struct SpecimenRun::Impl {
  SpecimenSettings settings;
  long steps_since_asked = 0;  ///< world steps since settings.keep_going was last asked
  MuscleVolume volume;
  std::unique_ptr<engine::World> world;
  engine::BodyId fixed, moving;
  engine::SoftBodyId id;
  SoftLegs legs;
  muscles::MuscleIntegratorContext context;  // before the fibres: they use it
  std::unique_ptr<TendonStrandLoads> tendons;
  std::unique_ptr<HybridFibres> fibres;
  std::vector<char> anchored;
  std::vector<double> node_mass;
  Vec3 axis = Vec3::UnitX(), start = Vec3::Zero();
  double belly_rest = 0.0, mid_area0 = 0.0, l_ref = 0.0;
  int mid = 0;

  void build_world(const SpecimenSpec& spec);
  void build_elements(const SpecimenSpec& spec);
  double belly_length(const std::vector<Vec3>& x) const;
  std::vector<double> layer_lengths(const std::vector<Vec3>& x) const;
  double axial_tension(engine::BodyId body) const;
};

void SpecimenRun::Impl::build_world(const SpecimenSpec& spec) {
  const std::array<TissueMaterial, 3> mats = carrier_materials(volume, spec.materials);
  SoftBodyOptions so;
  SoftMuscleBody sb = to_soft_body(volume, mats, so);
  engine::WorldSettings ws;
  ws.backend = engine::Backend::bullet;
  ws.bullet_deformable_world = true;
  ws.gravity = Vec3::Zero();
  ws.dt = settings.dt;
  std::vector<int> belly;
  for (std::size_t t = 0; t < volume.tet_zone.size(); ++t)
    if (volume.tet_zone[t] == Zone::belly) belly.push_back(static_cast<int>(t));
  const int cap = static_cast<int>(std::ceil(settings.dt / spec.materials.dt * (1.0 - 1e-12)));
  ws.substeps = std::max({cap, engine::estimate_soft_stable_dt(sb.desc).substeps(settings.dt),
                          stable_step(volume.mesh(), mats[static_cast<std::size_t>(Tissue::belly)], spec.materials.safety,
                                      belly)
                              .substeps(settings.dt)});
  world = engine::make_world(ws);
  const Vec3 a = centroid(volume.origin.positions), b = centroid(volume.insertion.positions);
  axis = (b - a).normalized();
  start = b;
  engine::BodyDesc f;
  f.name = "fixed_body";
  f.motion = engine::Motion::fixed;
  f.pose.position = a;
  engine::BodyDesc m;
  m.name = "moving_body";
  m.motion = engine::Motion::kinematic;
  m.pose.position = b;
  fixed = world->add_body(f);
  moving = world->add_body(m);
  for (int n : volume.origin.nodes) sb.desc.anchors.push_back({n, fixed});
  for (int n : volume.insertion.nodes) sb.desc.anchors.push_back({n, moving});
  node_mass = sb.desc.node_mass;
  anchored.assign(node_mass.size(), 0);
  for (const auto& an : sb.desc.anchors) anchored[static_cast<std::size_t>(an.node)] = 1;
  id = world->add_soft_body(sb.desc);
  legs.ids = {id};
  legs.names = {volume.name};
}

void SpecimenRun::Impl::build_elements(const SpecimenSpec& spec) {
  const FibreKind k = settings.kind;
  if (k != FibreKind::ehtm) {
    std::vector<TendonLaw> laws{TendonLaw{volume.name, muscles::Ehtm(spec.ehtm)}};
    tendons = std::make_unique<TendonStrandLoads>(make_tendon_strands(volume, 0), std::move(laws), legs.ids, *world);
  }
  if (k == FibreKind::passive) return;
  muscles::ModelSpec fibre = settings.fibre;
  fibre.kind = k == FibreKind::ehtm            ? muscles::ModelKind::ehtm
               : k == FibreKind::ehtm_modified ? muscles::ModelKind::ehtm_modified
                                               : muscles::ModelKind::mat_s15;
  if (k == FibreKind::ehtm_modified) fibre.ehtm.l_see0 = 0.0;  // no series part: the tendon strands carry the SEE
  if (k == FibreKind::mat_s15) fibre.s15.l_tendon = 0.0;
  l_ref = k == FibreKind::ehtm ? volume.length
                               : muscles::Ehtm(spec.ehtm).equilibrium_l_ce(volume.length, muscles::resting_q(settings.activation));
  HybridPlan plan;
  plan.model = k == FibreKind::ehtm ? FibreModel::ehtm : FibreModel::ehtm_modified;
  plan.activation = settings.activation;
  plan.muscles.push_back(hybrid_muscle(fibre, volume, 0, l_ref));
  MuscleDriveSettings ds;
  ds.activation = settings.activation;
  ds.integrator = settings.integrator;
  fibres = std::make_unique<HybridFibres>(plan, legs, *world, std::vector<MuscleDrive>{settings.drive}, ds, context);
}

double SpecimenRun::Impl::belly_length(const std::vector<Vec3>& x) const {
  double l = 0.0;
  for (const FibreStrand& s : volume.strands) {
    const auto [first, last] = belly_segments(s);
    for (int j = first; j >= 0 && j <= last; ++j)
      l += s.weight * (x[static_cast<std::size_t>(s.nodes[static_cast<std::size_t>(j) + 1])] -
                       x[static_cast<std::size_t>(s.nodes[static_cast<std::size_t>(j)])])
                          .norm();
  }
  return l;
}

std::vector<double> SpecimenRun::Impl::layer_lengths(const std::vector<Vec3>& x) const {
  const ZoneInfo& z = volume.zones[static_cast<std::size_t>(Zone::belly)];
  std::vector<double> out(static_cast<std::size_t>(z.layers), 0.0);
  for (const FibreStrand& s : volume.strands)
    for (int j = 0; j < z.layers; ++j) {
      const auto seg = static_cast<std::size_t>(z.first_layer + j);
      out[static_cast<std::size_t>(j)] +=
          s.weight * (x[static_cast<std::size_t>(s.nodes[seg + 1])] - x[static_cast<std::size_t>(s.nodes[seg])]).norm();
    }
  return out;
}

double SpecimenRun::Impl::axial_tension(engine::BodyId body) const {
  Vec3 f = world->soft_anchor_load(id, body).force;
  if (fibres)
    for (const auto& bl : fibres->bone_loads(0))
      if (bl.body == body) f += bl.force;
  // the pull on the origin body points to the insertion (+axis), on the insertion body back to the origin
  return body == fixed ? f.dot(axis) : -f.dot(axis);
}

SpecimenRun::SpecimenRun(const SpecimenSpec& spec, const SpecimenSettings& settings) : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  require(settings.dt > 0.0 && std::isfinite(settings.dt), "specimen '" + spec.name + "'", "dt_s", "> 0 s", settings.dt,
          "s");
  require(settings.node_damping >= 0.0, "specimen '" + spec.name + "'", "node_damping_per_s", ">= 0 1/s",
          settings.node_damping, "1/s");
  im.settings = settings;
  im.volume = build_specimen_volume(spec);
  im.build_world(spec);
  im.build_elements(spec);
  const std::vector<Vec3>& x0 = im.volume.mesh().nodes;
  im.belly_rest = im.belly_length(x0);
  // the mid-belly section: the node section in the middle of the belly's layers (for an odd number of belly layers,
  // which the zone layout rarely gives, the one half a layer towards the origin: the belly layers are equally long)
  const ZoneInfo& z = im.volume.zones[static_cast<std::size_t>(Zone::belly)];
  im.mid = z.first_layer + z.layers / 2;
  im.mid_area0 = section_area(im.volume.swept, im.mid, x0, im.axis);
}

SpecimenRun::~SpecimenRun() = default;

void SpecimenRun::step(double speed) {
  Impl& im = *impl_;
  engine::World& w = *im.world;
  engine::BodyState s = w.body_state(im.moving);
  s.linear_velocity = speed * im.axis;
  s.angular_velocity = Vec3::Zero();
  w.set_body_state(im.moving, s);
  if (im.tendons) im.tendons->apply(w);
  if (im.fibres) im.fibres->apply(w);
  if (im.settings.node_damping > 0.0) {
    const std::vector<Vec3> v = w.node_velocities(im.id);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!im.anchored[i]) w.add_nodal_force(im.id, static_cast<int>(i), -im.settings.node_damping * im.node_mass[i] * v[i]);
  }
  w.step();
  if (im.fibres) im.fibres->settle(w);
  if (im.tendons) im.tendons->settle(w);
  const double j = w.soft_min_volume_ratio(im.id);
  if (!(j > 0.0))
    throw NumericalError(fmt::format("specimen '{}' at t = {:.6f} s: a tetrahedron inverted (smallest volume ratio J = "
                                     "{:.4g})",
                                     im.volume.name, w.time(), j));
  if (im.settings.keep_going && ++im.steps_since_asked >= kKeepGoingEvery) {
    im.steps_since_asked = 0;
    if (!im.settings.keep_going())
      throw NumericalError(fmt::format("specimen '{}': interrupted at t = {:.6f} s", im.volume.name, w.time()));
  }
}

SpecimenSample SpecimenRun::sample() const {
  const Impl& im = *impl_;
  const engine::World& w = *im.world;
  SpecimenSample s;
  s.t = w.time();
  const std::vector<Vec3> x = w.node_positions(im.id);
  for (const Vec3& p : x)
    if (!p.allFinite()) throw NumericalError(fmt::format("specimen '{}' at t = {:.6f} s: a node position is not finite",
                                                         im.volume.name, s.t));
  s.force_fixed = im.axial_tension(im.fixed);
  s.force_moving = im.axial_tension(im.moving);
  if (im.fibres) {
    for (double t : im.fibres->strand_tensions(0)) s.fibre_force += t;
    const muscles::MuscleState& ms = im.fibres->muscle(0).state();
    s.q = ms.q;
    s.l_ce = ms.l_ce;
    s.v_ce = ms.v_ce;
  }
  if (im.tendons)
    for (const TendonStrandState& st : im.tendons->states()) s.tendon_force += st.tension;
  s.end_position = (w.pose(im.moving).position - im.start).dot(im.axis);
  s.belly_length = im.belly_length(x);
  s.layer_length = im.layer_lengths(x);
  s.mid_area = section_area(im.volume.swept, im.mid, x, im.axis);
  s.j_min = w.soft_min_volume_ratio(im.id);
  return s;
}

SpecimenState SpecimenRun::save_state() const {
  const Impl& im = *impl_;
  SpecimenState st;
  st.world = im.world->state();
  if (im.fibres) im.fibres->save_state(st.fibres);
  if (im.tendons) im.tendons->save_state(st.tendons);
  return st;
}

void SpecimenRun::restore_state(const SpecimenState& state) {
  Impl& im = *impl_;
  im.world->set_state(state.world);
  if (im.fibres) im.fibres->restore_state(state.fibres, *im.world);
  if (im.tendons) im.tendons->restore_state(state.tendons, *im.world);
}

double SpecimenRun::time() const { return impl_->world->time(); }
const MuscleVolume& SpecimenRun::volume() const { return impl_->volume; }
double SpecimenRun::rest_length() const { return impl_->volume.length; }
double SpecimenRun::belly_rest_length() const { return impl_->belly_rest; }
double SpecimenRun::mid_area_rest() const { return impl_->mid_area0; }
int SpecimenRun::mid_section() const { return impl_->mid; }
int SpecimenRun::substeps() const { return impl_->world->settings().substeps; }
double SpecimenRun::dt() const { return impl_->world->settings().dt; }
double SpecimenRun::fibre_reference_length() const { return impl_->l_ref; }
double SpecimenRun::fibre_stable_step() const {
  return impl_->fibres ? impl_->fibres->stable_step().h : std::numeric_limits<double>::infinity();
}
std::string SpecimenRun::fibre_stable_at() const { return impl_->fibres ? impl_->fibres->stable_step().at : ""; }
const engine::World& SpecimenRun::world() const { return *impl_->world; }
engine::SoftBodyId SpecimenRun::soft_id() const { return impl_->id; }

double fibre_stable_step(const SpecimenSpec& spec, const SpecimenSettings& settings) {
  if (settings.kind == FibreKind::passive) return std::numeric_limits<double>::infinity();
  SpecimenSettings probe = settings;
  probe.dt = 1.0e-8;  // small enough for every design check; the probe takes no step
  return SpecimenRun(spec, probe).fibre_stable_step();
}

}  // namespace ped::bodies::soft::rig
