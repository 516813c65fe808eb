// The run loop of `pedimpact run` (see run.h).
//
// Per step (fixed dt, on both backends):  passive joint laws -> vehicle zone contact -> World::step().
// The head COG acceleration is the finite difference of the head body's COM velocity over every step (so it is
// sampled at 1/dt, >= 10 kHz at the default step); every other output is sampled at output.sample_rate_hz.
#include "scenarios/run.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>

#include "bodies/assemble.h"
#include "bodies/load.h"
#include "bodies/measure.h"
#include "bodies/posture.h"
#include "bodies/soft/body_muscles.h"
#include "bodies/soft/tet_mesh.h"
#include "engine/core/csv.h"
#include "engine/core/error.h"
#include "engine/core/units.h"
#include "injury/bone.h"
#include "injury/head.h"
#include "injury/head_risk.h"
#include "scenarios/report.h"
#include "scenarios/vtk.h"
#include "vehicles/model.h"
#include "vehicles/vehicle.h"

namespace ped::scenarios {

namespace fs = std::filesystem;
using engine::Vec3;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- vehicle placement ---------------------------------------------------------------------------------

/// Orientation of the vehicle frame V in W for a lateral impact: the vehicle travels along -x_V towards the
/// struck side of a pedestrian facing +x_W (struck right: the car comes from -y_W and moves along +y_W).
engine::Quat vehicle_orientation(bool struck_right) {
  const Vec3 travel = struck_right ? Vec3(Vec3::UnitY()) : Vec3(-Vec3::UnitY());
  const Vec3 x_v = -travel;
  const Vec3 z_v = Vec3::UnitZ();
  const Vec3 y_v = z_v.cross(x_v);
  engine::Mat3 R;
  R.col(0) = x_v;
  R.col(1) = y_v;
  R.col(2) = z_v;
  return engine::Quat(R).normalized();
}

/// What the vehicle can touch: rigid shapes and soft bodies' surface nodes.
struct VehicleTargets {
  std::vector<vehicles::ContactTarget> rigid;
  std::vector<vehicles::SoftContactTarget> soft;
  int bone_radius_pieces = 0;  ///< long-bone piece capsules at bone radius + cover (soft muscles)
  std::size_t soft_surface_nodes = 0;
};

/// Every collision shape of the body; with soft leg muscles the femur and tibia pieces' capsules (which carry the
/// flesh radius for the engine's own contacts) are replaced by capsules of the bone's periosteal radius (the
/// largest outer semi-axis of the bone's sections, data/injury/bone.yaml) plus `bone_cover`, and every soft body
/// is a node-contact target with its boundary triangles (docs/vehicles.md, "Soft bodies").
VehicleTargets vehicle_targets(const engine::World& world, const bodies::AssembledBody& body,
                               const bodies::soft::SoftLegs& soft, double bone_cover) {
  VehicleTargets out;
  std::map<std::string, double> bone_radius;  // bone ("femur_r") -> periosteal radius [m]
  for (const auto& sec : body.model.sections) {
    const std::string& bone = body.model.springs[static_cast<std::size_t>(sec.spring)].bone;
    bone_radius[bone] = std::max(bone_radius[bone], std::max(sec.geometry.a_m, sec.geometry.b_m));
  }
  for (std::size_t i = 0; i < body.bodies.size(); ++i) {
    const engine::BodyId b = body.bodies[i];
    const auto& desc = world.body_desc(b);
    const auto& seg = body.model.segments[i];
    for (std::size_t k = 0; k < desc.shapes.size(); ++k) {
      engine::Shape sh = desc.shapes[k];
      if (!soft.ids.empty() && !seg.bone.empty() && sh.type == engine::ShapeType::capsule && bone_radius.count(seg.bone)) {
        sh.radius = std::min(sh.radius, bone_radius[seg.bone] + bone_cover);
        ++out.bone_radius_pieces;
      }
      out.rigid.push_back({b, sh, fmt::format("{}/{}", desc.name, k)});
    }
  }
  for (std::size_t k = 0; k < soft.ids.size(); ++k) {
    const auto& d = world.soft_body_desc(soft.ids[k]);
    vehicles::SoftContactTarget t;
    t.body = soft.ids[k];
    t.name = soft.names[k];
    t.surface = bodies::soft::boundary_triangles(d.tets);
    t.node_mass = d.node_mass;
    t.rest_nodes = d.nodes;
    std::vector<char> on(d.nodes.size(), 0);
    for (const auto& tri : t.surface)
      for (int v : tri) on[static_cast<std::size_t>(v)] = 1;
    out.soft_surface_nodes += static_cast<std::size_t>(std::count(on.begin(), on.end(), 1));
    out.soft.push_back(std::move(t));
  }
  return out;
}

/// True if any target touches any zone with the vehicle frame at X_WV.
bool touches(const vehicles::VehicleModel& car, const engine::World& world, const VehicleTargets& targets,
             const engine::Pose& X_WV) {
  const engine::Pose X_VW = X_WV.inverse();
  for (const auto& t : targets.rigid) {
    engine::Shape in_V = t.shape;
    in_V.pose = X_VW * world.pose(t.body) * t.shape.pose;
    for (int z = 0; z < static_cast<int>(car.zones.size()); ++z)
      if (vehicles::penetrate(car, z, in_V)) return true;
  }
  for (const auto& t : targets.soft)
    for (const auto& x : world.node_positions(t.body)) {
      const Vec3 p = X_VW.transform(x);
      for (int z = 0; z < static_cast<int>(car.zones.size()); ++z)
        if (vehicles::penetrate_point(car, z, p)) return true;
    }
  return false;
}

/// The vehicle frame at distance u [m] before the pedestrian along the travel direction: at u = 0 the vehicle's
/// front-most point passes the pelvis; the pedestrian's pelvis sits at lateral position lateral_offset in V.
engine::Pose vehicle_frame_at(double u, const Vec3& pelvis, const engine::Quat& q_WV, double lateral_offset) {
  const Vec3 x_v = q_WV * Vec3::UnitX(), y_v = q_WV * Vec3::UnitY();
  // The front is u metres upstream of the pelvis; upstream (against the travel direction -x_V) is +x_V.
  const Vec3 p = Vec3(pelvis.x(), pelvis.y(), 0.0) + x_v * u - y_v * lateral_offset;
  return engine::Pose::from(p, q_WV);
}

/// Largest u at which the vehicle touches the pedestrian (bisection to 0.01 mm). Throws InputError when the
/// vehicle misses the pedestrian entirely.
double first_contact_distance(const vehicles::VehicleModel& car, const engine::World& world,
                              const VehicleTargets& bodies, const Vec3& pelvis, const engine::Quat& q_WV,
                              double lateral_offset) {
  double lo = -0.5, hi = 3.0;  // lo: vehicle front 0.5 m past the pelvis (touching), hi: 3 m away (free)
  if (!touches(car, world, bodies, vehicle_frame_at(lo, pelvis, q_WV, lateral_offset)))
    throw InputError(fmt::format(
        "vehicle '{}': it does not reach the pedestrian at vehicle.lateral_offset_m = {:g} m (no zone touches the body "
        "even 0.5 m past the pelvis)",
        car.name, lateral_offset));
  if (touches(car, world, bodies, vehicle_frame_at(hi, pelvis, q_WV, lateral_offset)))
    throw InputError(fmt::format("vehicle '{}': it touches the pedestrian 3 m before the pelvis (profile data?)", car.name));
  while (hi - lo > 1.0e-5) {
    const double mid = 0.5 * (lo + hi);
    (touches(car, world, bodies, vehicle_frame_at(mid, pelvis, q_WV, lateral_offset)) ? lo : hi) = mid;
  }
  return lo;
}

// ---- output columns -----------------------------------------------------------------------------------

std::string coordinate_column(const bodies::BodyModel& m, const std::string& name) {
  const auto [j, c] = m.coordinate(name);
  return name + (m.joints[static_cast<std::size_t>(j)].coords[static_cast<std::size_t>(c)].translation ? "_m" : "_deg");
}

/// The named section of a bone on a side ("femur", "mid", 'r' -> "femur_mid_r"), -1 if absent.
int find_section(const bodies::BodyModel& m, const std::string& bone, const std::string& where, char side) {
  const std::string suffix = std::string("_") + side;
  for (std::size_t i = 0; i < m.sections.size(); ++i) {
    const std::string& n = m.sections[i].name;
    if (n.rfind(bone, 0) == 0 && n.find(where) != std::string::npos && n.size() > 2 &&
        n.compare(n.size() - 2, 2, suffix) == 0)
      return static_cast<int>(i);
  }
  return -1;
}

struct SectionTrace {
  injury::SectionHistory history;  // N, My, Mz, T at the output samples
  std::vector<double> shear_n;     // resultant shear sqrt(Vy^2 + Vz^2) [N]
};

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v)
    if (std::isfinite(x)) m = std::max(m, std::abs(x));
  return m;
}

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

bool run_scenario(const Scenario& s, output::RunDirectory& out, const RunOptions& opt) {
  auto& log = out.log();
  const fs::path data(opt.data_dir);
  const char side = s.body.struck_right ? 'r' : 'l';
  const double dt = s.simulation.dt_s;

  // ---- build: body model in its posture, soft leg muscles, world, ground, body, vehicle ------------------
  const bodies::BodyModel model = bodies::load_body_model((data / "bodies" / s.body.model).string());
  const bodies::Posture posture = bodies::for_struck_side(
      bodies::load_posture((data / "bodies" / s.body.model / "postures" / (s.body.posture + ".yaml")).string(), model),
      model, side);
  const std::vector<bodies::Pose> poses0 = bodies::solve_posture(model, posture);

  engine::WorldSettings ws;
  ws.backend = s.simulation.backend;
  ws.dt = dt;
  ws.substeps = s.simulation.substeps;
  ws.solver_iterations = s.simulation.solver_iterations;
  // Soft leg muscles (issue 5): built in the posture of t = 0, their mass taken out of the bones; the world's
  // sub-step is chosen so that every soft body is stable.
  std::optional<bodies::soft::SoftLegPlan> soft_plan;
  if (s.body.soft_muscles) {
    const auto lib = bodies::soft::load_muscle_library((data / "bodies" / s.body.model / "muscles").string());
    bodies::soft::MeshSettings mesh = lib.mesh;
    if (s.body.muscle_mesh.elements_per_length) mesh.elements_per_length = *s.body.muscle_mesh.elements_per_length;
    if (s.body.muscle_mesh.cross_section_cells) mesh.cross_section_cells = *s.body.muscle_mesh.cross_section_cells;
    soft_plan = bodies::soft::plan_soft_legs(lib, model, poses0, mesh);
    const int need = soft_plan->substeps(dt);
    log.info("soft leg muscles: {} volumes, {} nodes, {} tetrahedra, {:.3f} kg ({} elements per length, {} cross-section "
             "cells); stable sub-step {:.3g} s (set by {}), {} sub-step(s) needed at dt = {:g} s",
             soft_plan->legs.volumes.size(), soft_plan->mass.nodes, soft_plan->mass.tets, soft_plan->mass.total,
             mesh.elements_per_length, mesh.cross_section_cells, soft_plan->h_stable, soft_plan->h_stable_body, need, dt);
    if (need > ws.substeps) {
      log.info("simulation.substeps raised from {} to {} for the soft bodies", ws.substeps, need);
      ws.substeps = need;
    }
    ws.bullet_deformable_world = true;
  }
  auto world = engine::make_world(ws);
  log.info("engine: {}", world->describe());

  engine::GroundDesc ground;
  ground.material.friction = s.ground_friction;
  world->add_ground(ground);

  bodies::AssemblyOptions ao;
  ao.posture_hold = s.body.posture_hold;
  ao.fix_pelvis = s.body.hip_fixed;
  const bodies::AssembledBody body = bodies::assemble(*world, soft_plan ? soft_plan->model : model, poses0, ao);
  bodies::soft::SoftLegs soft;
  bodies::soft::Tethers tethers;
  if (soft_plan) {
    soft = bodies::soft::add_soft_legs(*world, body, *soft_plan);
    tethers = bodies::soft::make_tethers(*world, body, soft, soft_plan->tether_frequency_hz, soft_plan->tether_damping_ratio);
    log.info("soft leg muscles: {} anchors, {} confinement tethers ({:g} Hz, damping ratio {:g}; materials.yaml tether)",
             soft.anchors, tethers.links.size(), soft_plan->tether_frequency_hz, soft_plan->tether_damping_ratio);
  }
  const double soft_mass = soft_plan ? soft_plan->mass.total : 0.0;
  log.info("body {}: {} segments, {} joints, {} bone springs, mass {:.3f} kg (bones {:.3f} kg + soft muscles {:.3f} kg), "
           "posture {} (struck side {})",
           model.name, body.model.segments.size(), body.model.joints.size(), body.model.springs.size(),
           body.model.total_mass() + soft_mass, body.model.total_mass(), soft_mass, s.body.posture,
           s.body.struck_right ? "right" : "left");

  const int head_seg = body.model.segment_index("head");
  if (head_seg < 0) throw InputError(fmt::format("body model '{}': no segment named 'head' (needed for HIC)", model.name));
  const engine::BodyId head = body.bodies[static_cast<std::size_t>(head_seg)];

  std::optional<vehicles::Vehicle> car;
  bool car_stepped = false;    // the vehicle's contact exists after its first before_step()
  engine::Pose X_WV_initial;   // the vehicle frame at t = 0
  vehicles::VehicleModel vmodel;  // a copy: Vehicle::model() needs its first step
  double contact_distance = kNaN;
  std::size_t soft_surface_nodes = 0;  // soft bodies' surface nodes the vehicle touches
  int bone_radius_pieces = 0;          // long-bone pieces the vehicle meets at bone radius (soft muscles)
  if (s.vehicle) {
    vehicles::VehicleModel vm = vehicles::load_vehicle(vehicles::vehicle_file(s.vehicle->type, data.string()));
    const engine::Quat q_WV = vehicle_orientation(s.body.struck_right);
    const Vec3 pelvis = world->pose(body.bodies[static_cast<std::size_t>(body.model.root)]).position;
    const VehicleTargets targets = vehicle_targets(*world, body, soft, soft_plan ? soft_plan->bone_cover : 0.0);
    soft_surface_nodes = targets.soft_surface_nodes;
    bone_radius_pieces = targets.bone_radius_pieces;
    contact_distance = first_contact_distance(vm, *world, targets, pelvis, q_WV, s.vehicle->lateral_offset_m);
    const double u0 = contact_distance + s.vehicle->speed_mps * s.vehicle->first_contact_time_s;
    vehicles::VehicleMotion motion;
    motion.speed = s.vehicle->speed_mps;
    if (s.vehicle->braking) {
      motion.brake_start = s.vehicle->braking->start_s;
      motion.deceleration = s.vehicle->braking->deceleration_mps2;
    }
    X_WV_initial = vehicle_frame_at(u0, pelvis, q_WV, s.vehicle->lateral_offset_m);
    vmodel = vm;
    car.emplace(std::move(vm), motion, X_WV_initial);
    car->add_to(*world);
    for (const auto& t : targets.rigid) car->add_target(t);
    for (const auto& t : targets.soft) car->add_soft_target(t);
    if (!targets.soft.empty())
      log.info("vehicle contact: {} rigid shapes ({} long-bone pieces at bone radius + {:g} mm cover), {} soft bodies "
               "with {} surface nodes (node contact)",
               targets.rigid.size(), targets.bone_radius_pieces, 1e3 * soft_plan->bone_cover, targets.soft.size(),
               targets.soft_surface_nodes);
    log.info("vehicle {} at {:.2f} km/h, first contact planned at t = {:.4f} s (front {:.4f} m from first touch)",
             s.vehicle->type, units::to_kmh(s.vehicle->speed_mps), s.vehicle->first_contact_time_s,
             s.vehicle->speed_mps * s.vehicle->first_contact_time_s);
  }

  // ---- outputs -----------------------------------------------------------------------------------------
  const std::vector<std::string> landmark_names = [&] {
    std::vector<std::string> v;
    for (const auto& l : body.model.landmarks) v.push_back(l.name);
    return v;
  }();
  std::vector<std::string> traj_cols{"t_s"};
  for (const auto& l : landmark_names)
    for (const char* ax : {"x", "y", "z"}) traj_cols.push_back(fmt::format("{}_{}_m", l, ax));
  if (car)
    for (const auto& l : landmark_names)
      for (const char* ax : {"x", "y", "z"}) traj_cols.push_back(fmt::format("{}_veh_{}_m", l, ax));
  const auto coord_names = body.model.coordinate_names();
  std::vector<std::string> joint_cols{"t_s"};
  for (const auto& c : coord_names) joint_cols.push_back(coordinate_column(body.model, c));
  for (char sd : {'r', 'l'}) {
    joint_cols.push_back(fmt::format("knee_{}_included_deg", sd));
    joint_cols.push_back(fmt::format("hip_{}_included_deg", sd));
  }
  std::vector<std::string> ts_cols{"t_s", "head_acc_x_mps2", "head_acc_y_mps2", "head_acc_z_mps2", "head_acc_res_g",
                                   "com_x_m", "com_y_m", "com_z_m"};
  for (const auto& sec : body.model.sections)
    for (const char* q : {"N_N", "Vy_N", "Vz_N", "T_Nm", "My_Nm", "Mz_Nm"}) ts_cols.push_back(sec.name + "_" + q);
  if (car)
    for (const auto& z : vmodel.zones) ts_cols.push_back("contact_" + z.name + "_N");
  for (const char* e : {"kinetic_J", "potential_J", "elastic_J", "contact_stored_J", "vehicle_work_J", "joint_work_J",
                        "contact_dissipated_J", "spring_damping_J", "body_contact_dissipated_J", "joint_constraint_work_J",
                        "error_J"})
    ts_cols.push_back(std::string("energy_") + e);

  csv::Writer traj(out.path("trajectories.csv"), traj_cols);
  csv::Writer joints(out.path("joints.csv"), joint_cols);
  csv::Writer ts(out.path("timeseries.csv"), ts_cols);

  // Records kept for the summary and the report.
  std::vector<double> head_t, ax, ay, az;        // every step
  std::vector<char> head_contact;                // every step: the head touched the vehicle
  std::string hic_warning;                       // set when the HIC15 window holds no head contact
  std::vector<double> sample_t;                  // output samples
  std::map<std::string, std::vector<double>> rec;  // named report traces at the output samples
  // Joint coordinates resolved once (joint, coordinate) and their report traces (std::map nodes are stable).
  std::vector<std::pair<int, int>> coord_index;
  std::vector<std::vector<double>*> coord_rec;
  for (const auto& c : coord_names) {
    coord_index.push_back(body.model.coordinate(c));
    coord_rec.push_back(&rec[c]);
  }
  std::vector<SectionTrace> sections(body.model.sections.size());
  struct Snapshot {
    double t;
    std::vector<bodies::Pose> poses;
    engine::Pose X_WV;
  };
  std::vector<Snapshot> snapshots;
  std::vector<double> snapshot_times{0.0, 0.100, 0.200, 0.250};

  const std::int64_t n_steps = std::llround(s.simulation.duration_s / dt);
  const std::int64_t every = std::max<std::int64_t>(1, std::llround(1.0 / (s.output.sample_rate_hz * dt)));
  log.info("stepping {} steps of {:g} s ({} sub-step(s) each), output every {} step(s) ({:g} Hz)", n_steps, dt,
           ws.substeps, every, 1.0 / (every * dt));

  // Energy bookkeeping: E = KE + PE + bone-spring elastic + vehicle-contact stored; inputs = work of the vehicle
  // contact on the pedestrian + work of the passive joint loads (elastic and damping, applied by our code).
  // Dissipation reported: vehicle contact (hysteresis, damping, friction: inside W_vehicle), passive joint damping
  // (inside W_joints), the joints' constraint reactions (hard limits, W_constraints), bone-spring damping
  // (D_springs), the engine's rigid contacts (D_contacts, below), the soft muscles' tethers. The residual contains
  // what is not reported (soft anchors, soft-rigid contacts) and the O(h) error of the held loads.
  double joint_work = 0.0;
  // Rigid body-ground and body-body contacts (the engine's own contacts): minus the work of their normal and
  // friction impulses as the engines report it per sub-step (World::contact_work()).
  double body_contact_dissipated = 0.0;
  const double contact_work0 = world->contact_work();
  // Work of the joints' constraint reactions (hard limits and the engines' position correction; ideal locked
  // directions do no work): per step, the reaction the engine reports (body1 on body2 at the J2 origin) times the
  // mean relative velocity of body2 with respect to body1 there over the step.
  double joint_constraint_work = 0.0;
  std::vector<engine::JointId> all_joints = body.joints;
  if (body.pelvis_fix.valid()) all_joints.push_back(body.pelvis_fix);
  const auto joint_rel_velocity = [&](engine::JointId j) {
    const auto& d = world->joint_desc(j);
    const Vec3 p = (world->pose(d.body2) * d.frame2).position;
    Vec3 v = world->point_velocity(d.body2, p), w = world->angular_velocity(d.body2);
    if (d.body1.valid()) {
      v -= world->point_velocity(d.body1, p);
      w -= world->angular_velocity(d.body1);
    }
    return std::pair<Vec3, Vec3>{v, w};
  };
  std::vector<std::pair<Vec3, Vec3>> joint_rel_prev;
  for (auto j : all_joints) joint_rel_prev.push_back(joint_rel_velocity(j));
  const auto joint_constraint_work_step = [&]() {
    double work = 0.0;
    for (std::size_t i = 0; i < all_joints.size(); ++i) {
      const auto now = joint_rel_velocity(all_joints[i]);
      const engine::Wrench r = world->joint_reaction(all_joints[i], engine::Frame::world);
      work += dt * (r.force.dot(0.5 * (now.first + joint_rel_prev[i].first)) +
                    r.moment.dot(0.5 * (now.second + joint_rel_prev[i].second)));
      joint_rel_prev[i] = now;
    }
    return work;
  };
  // Energies of the whole pedestrian: rigid bodies plus soft-body nodes (kinetic, gravity, strain).
  const auto soft_sum = [&](double (engine::World::*f)(engine::SoftBodyId) const) {
    double e = 0.0;
    for (auto id : soft.ids) e += ((*world).*f)(id);
    return e;
  };
  const auto kinetic = [&]() { return world->kinetic_energy() + soft_sum(&engine::World::soft_kinetic_energy); };
  const auto potential = [&]() { return world->potential_energy() + soft_sum(&engine::World::soft_potential_energy); };
  const auto elastic = [&]() {
    return world->spring_energy() + soft_sum(&engine::World::soft_elastic_energy) + tethers.stored;
  };
  double soft_j_min = std::numeric_limits<double>::infinity(), soft_anchor_err = 0.0;
  const auto contact_energy = [&]() {
    return car && car_stepped ? car->contact().energy() : vehicles::ContactEnergy{};
  };
  const auto vehicle_frame = [&]() { return car_stepped ? car->frame() : X_WV_initial; };
  const auto mech_energy = [&]() {
    const double stored = contact_energy().stored;
    return kinetic() + potential() + elastic() + stored;
  };
  const double e0 = mech_energy();
  double e_scale = std::max(1.0, kinetic());
  double energy_error_abs = 0.0;  // max |residual| [J]
  std::string failure;
  Vec3 v_head_prev = world->linear_velocity(head);

  const auto sample = [&](double t) {
    const auto poses = bodies::segment_poses(*world, body);
    const engine::Pose X_VW = car ? vehicle_frame().inverse() : engine::Pose{};
    std::vector<double> row{t};
    std::map<std::string, Vec3> lm;
    for (const auto& l : landmark_names) lm[l] = bodies::landmark_position(body.model, poses, l);
    for (const auto& l : landmark_names)
      for (int k = 0; k < 3; ++k) row.push_back(lm[l][k]);
    if (car)
      for (const auto& l : landmark_names) {
        const Vec3 p = X_VW.transform(lm[l]);
        for (int k = 0; k < 3; ++k) row.push_back(p[k]);
      }
    traj.row(row);
    for (const auto& l : {"HC", "T12", "AC_R", "AC_L", "KR", "KL", "AR", "AL"}) {
      if (!lm.count(l)) continue;
      const Vec3 p = car ? X_VW.transform(lm[l]) : lm[l];
      rec[std::string(l) + "_x"].push_back(car ? p.x() : p.y());
      rec[std::string(l) + "_z"].push_back(p.z());
    }

    row.assign(1, t);
    const auto js = bodies::joint_state(*world, body);
    for (std::size_t ci = 0; ci < coord_names.size(); ++ci) {
      const auto [j, k] = coord_index[ci];
      const double q = js.q[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)];
      row.push_back(body.model.joints[static_cast<std::size_t>(j)].coords[static_cast<std::size_t>(k)].translation
                        ? q
                        : units::to_deg(q));
      coord_rec[ci]->push_back(row.back());
    }
    for (char sd : {'r', 'l'}) {
      row.push_back(units::to_deg(bodies::included_knee_angle(body.model, poses, sd)));
      row.push_back(units::to_deg(bodies::included_hip_angle(body.model, poses, sd)));
    }
    joints.row(row);

    row.assign(1, t);
    const double n = static_cast<double>(ax.size());
    const Vec3 a = n > 0 ? Vec3(ax.back(), ay.back(), az.back()) : Vec3::Zero();
    for (int k = 0; k < 3; ++k) row.push_back(a[k]);
    row.push_back(a.norm() / units::g0);
    {  // whole-body COM: rigid segments and soft-body nodes
      const double m_rigid = body.model.total_mass();
      Vec3 mx = m_rigid * bodies::body_com(*world, body);
      double mt = m_rigid;
      for (auto id : soft.ids) {
        const auto x = world->node_positions(id);
        const auto& nm = world->soft_body_desc(id).node_mass;
        for (std::size_t i = 0; i < x.size(); ++i) {
          mx += nm[i] * x[i];
          mt += nm[i];
        }
      }
      const Vec3 com = mx / mt;
      for (int k = 0; k < 3; ++k) row.push_back(com[k]);
    }
    for (std::size_t i = 0; i < body.model.sections.size(); ++i) {
      const auto L = bodies::section_load(*world, body, body.model.sections[i].name);
      for (double v : {L.force.x(), L.force.y(), L.force.z(), L.moment.x(), L.moment.y(), L.moment.z()}) row.push_back(v);
      auto& h = sections[i].history;
      h.t_s.push_back(t);
      h.n_n.push_back(L.force.x());
      h.my_nm.push_back(L.moment.y());
      h.mz_nm.push_back(L.moment.z());
      h.t_nm.push_back(L.moment.x());
      sections[i].shear_n.push_back(std::hypot(L.force.y(), L.force.z()));
    }
    if (car)
      for (int z = 0; z < static_cast<int>(vmodel.zones.size()); ++z) {
        row.push_back(car_stepped ? car->contact().zone(z).normal_force : 0.0);
        rec["zone_" + vmodel.zones[static_cast<std::size_t>(z)].name].push_back(row.back());
      }
    const double ke = kinetic(), pe = potential(), el = elastic();
    if (!soft.ids.empty()) {
      const double j = bodies::soft::soft_min_volume_ratio(*world, soft);
      soft_j_min = std::min(soft_j_min, j);
      soft_anchor_err = std::max(soft_anchor_err, bodies::soft::soft_anchor_error_max(*world, soft));
      rec["soft_j_min"].push_back(j);
      if (!(j > 0.0)) {
        std::string which;
        for (std::size_t k = 0; k < soft.ids.size(); ++k)
          if (world->soft_min_volume_ratio(soft.ids[k]) == j) which = soft.names[k];
        throw NumericalError(fmt::format("a tetrahedron of the soft muscle '{}' inverted at t = {:.6f} s (volume ratio J = {:.3g})",
                                         which, t, j));
      }
    }
    const auto ce = contact_energy();
    const double stored = ce.stored, w_vehicle = ce.work_on_targets, dissipated = ce.dissipated();
    const double spring_damping = world->spring_damping_work();
    const double err = (ke + pe + el + stored) - e0 - w_vehicle - joint_work - joint_constraint_work + spring_damping +
                       body_contact_dissipated + tethers.dissipated;
    e_scale = std::max({e_scale, std::abs(w_vehicle), ke});
    energy_error_abs = std::max(energy_error_abs, std::abs(err));
    for (double v : {ke, pe, el, stored, w_vehicle, joint_work, dissipated, spring_damping, body_contact_dissipated,
                     joint_constraint_work, err})
      row.push_back(v);
    rec["energy_kinetic"].push_back(ke);
    rec["energy_error"].push_back(err);
    ts.row(row);
    sample_t.push_back(t);
    for (double st : snapshot_times)
      if (std::abs(t - st) < 0.5 * every * dt && (snapshots.empty() || snapshots.back().t != t))
        snapshots.push_back({t, poses, car ? vehicle_frame() : engine::Pose{}});
  };

  // ---- VTK series (output.vtk): bones (the collision shapes) and soft muscle volumes --------------------------
  std::optional<vtk::Series> vtk_series;
  const std::int64_t vtk_every = std::max<std::int64_t>(1, std::llround(1.0 / (s.output.vtk_sample_rate_hz * dt)));
  std::vector<std::vector<double>> rest_volume(soft.ids.size());  // per soft body and tetrahedron [m^3]
  std::vector<std::vector<double>> tet_zone(soft.ids.size());     // tissue index per tetrahedron
  if (s.output.vtk) {
    vtk_series.emplace(fs::path(out.path("vtk")), std::vector<std::string>{"bones", "muscles"});
    for (std::size_t k = 0; k < soft.ids.size(); ++k) {
      const auto& d = world->soft_body_desc(soft.ids[k]);
      for (std::size_t t = 0; t < d.tets.size(); ++t) {
        const auto& T = d.tets[t];
        rest_volume[k].push_back(engine::tet_volume(d.nodes[T[0]], d.nodes[T[1]], d.nodes[T[2]], d.nodes[T[3]]));
        tet_zone[k].push_back(d.tet_material.empty() ? 2.0 : d.tet_material[t]);
      }
    }
    log.info("vtk: {}/series.pvd every {} step(s) ({:g} Hz); parts bones, muscles", out.path("vtk"), vtk_every,
             1.0 / (vtk_every * dt));
  }
  const auto write_vtk = [&](double t) {
    vtk::Mesh bones, muscles;
    for (std::size_t g = 0; g < body.bodies.size(); ++g) {
      const engine::Pose X = world->pose(body.bodies[g]);
      for (const auto& shape : world->body_desc(body.bodies[g]).shapes) {
        vtk::Mesh m = vtk::tessellate(shape, X);
        m.cell_scalars["segment"] = std::vector<double>(static_cast<std::size_t>(m.cell_count()), double(g));
        bones.append(m);
      }
    }
    for (std::size_t k = 0; k < soft.ids.size(); ++k) {
      const auto& d = world->soft_body_desc(soft.ids[k]);
      const auto x = world->node_positions(soft.ids[k]);
      vtk::Mesh m;
      m.add_tets(x, d.tets);
      std::vector<double> J(d.tets.size());
      for (std::size_t e = 0; e < d.tets.size(); ++e) {
        const auto& T = d.tets[e];
        J[e] = engine::tet_volume(x[T[0]], x[T[1]], x[T[2]], x[T[3]]) / rest_volume[k][e];
      }
      m.cell_scalars["volume_ratio_J"] = std::move(J);
      m.cell_scalars["zone_tendon0_transition1_belly2"] = tet_zone[k];
      m.cell_scalars["muscle"] = std::vector<double>(d.tets.size(), double(k));
      m.point_vectors["velocity_mps"] = world->node_velocities(soft.ids[k]);
      muscles.append(m);
    }
    vtk_series->write(t, {bones, muscles});
  };

  // ---- stepping ----------------------------------------------------------------------------------------
  sample(0.0);
  if (vtk_series) write_vtk(0.0);
  std::int64_t step = 0;
  double engine_wall = 0.0;  // wall time inside World::step() [s]
  try {
    auto js = bodies::joint_state(*world, body);  // carried from one step's end to the next step's start
    for (step = 1; step <= n_steps; ++step) {
      const auto loads = bodies::passive_joint_loads(body, js);
      bodies::apply_passive_loads(*world, body, loads);
      bodies::soft::apply_tethers(*world, body, soft, tethers, dt);
      bool head_touches = false;  // the head is in contact with the vehicle over this step
      if (car) {
        car->before_step(*world);
        car_stepped = true;
        for (const auto& c : car->contact().contacts()) head_touches |= c.body == head;
      }
      const auto t_step0 = std::chrono::steady_clock::now();
      world->step();
      engine_wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_step0).count();
      // Work of the passive joint loads over the step (load held, rates averaged over the step).
      auto js1 = bodies::joint_state(*world, body);
      for (std::size_t j = 0; j < loads.size(); ++j)
        for (std::size_t k = 0; k < loads[j].size(); ++k)
          joint_work += loads[j][k] * 0.5 * (js.qdot[j][k] + js1.qdot[j][k]) * dt;
      js = std::move(js1);
      body_contact_dissipated = -(world->contact_work() - contact_work0);
      joint_constraint_work += joint_constraint_work_step();

      const Vec3 v_head = world->linear_velocity(head);
      const Vec3 a = (v_head - v_head_prev) / dt;
      v_head_prev = v_head;
      if (!a.allFinite() || !std::isfinite(world->kinetic_energy()))
        throw NumericalError(fmt::format("the solution is no longer finite at t = {:.6f} s (step {})", world->time(), step));
      head_t.push_back(world->time());
      head_contact.push_back(head_touches ? 1 : 0);
      ax.push_back(a.x());
      ay.push_back(a.y());
      az.push_back(a.z());
      if (vtk_series && step % vtk_every == 0) write_vtk(world->time());
      if (step % every == 0) {
        sample(world->time());
        if (opt.on_sample && !opt.on_sample(world->time())) {
          failure = fmt::format("interrupted by a signal at t = {:.6f} s", world->time());
          break;
        }
      }
    }
  } catch (const NumericalError& e) {
    failure = e.what();
  }
  traj.close();
  joints.close();
  ts.close();
  const double t_end = world->time();

  // ---- injury metrics ----------------------------------------------------------------------------------
  auto& sm = out.summary();
  sm["simulated_time_s"] = t_end;
  sm["steps"] = world->step_count();
  sm["engine_step_wall_s"] = engine_wall;  // wall time inside the engine's step (the rest: our loads, outputs)
  sm["dt_s"] = dt;
  sm["substeps"] = ws.substeps;
  sm["backend"] = engine::to_string(ws.backend);
  sm["engine"] = world->describe();
  sm["body_count"] = world->body_count();
  sm["joint_count"] = world->joint_count();
  sm["spring_count"] = world->spring_count();
  sm["body_segments"] = body.model.segments.size();
  sm["body_mass_kg"] = body.model.total_mass() + soft_mass;
  sm["soft_muscles"] = !soft.ids.empty();
  if (vtk_series) sm["vtk"] = {{"pvd", "vtk/series.pvd"}, {"frames", vtk_series->frames()}};
  if (soft_plan) {
    sm["soft_bodies"] = soft.ids.size();
    sm["soft_nodes"] = soft.nodes;
    sm["soft_tets"] = soft.tets;
    sm["soft_anchors"] = soft.anchors;
    sm["soft_mass_kg"] = soft_mass;
    sm["bone_mass_kg"] = body.model.total_mass();
    sm["soft_min_volume_ratio"] = finite_or_null(soft_j_min);
    sm["soft_anchor_error_max_m"] = soft_anchor_err;
    sm["soft_stable_substep_s"] = soft_plan->h_stable;
    sm["soft_stable_substep_body"] = soft_plan->h_stable_body;
    sm["soft_substeps_needed"] = soft_plan->substeps(dt);
  }
  sm["muscles"] = to_string(s.muscles);
  // Relative to the largest energy in play (vehicle work, kinetic energy, or 1 J), taken over the whole run.
  const double energy_error_max = energy_error_abs / e_scale;
  sm["energy_error_max"] = energy_error_max;
  sm["energy_error_max_J"] = energy_error_abs;
  sm["energy_error_note"] =
      "max over time of |E - E0 - W_vehicle - W_joints - W_constraints + D_springs + D_contacts + D_tethers| / max over time of (vehicle "
      "work, kinetic energy, 1 J); W_constraints is the work of the joints' reported constraint reactions (hard limits), D_contacts "
      "minus the work of the engine's rigid contact impulses (normal and friction); the residual holds what is not reported "
      "(soft-body anchors and soft-rigid contacts) and the O(h) error of loads held over a step";

  const bool enough_head = head_t.size() >= 16;
  injury::HeadAssessment head_res;
  if (enough_head) {
    injury::HeadInput hin;
    hin.t_s = head_t;
    hin.acc_mps2 = {ax, ay, az};
    injury::HeadOptions hopt;
    const double fs_hz = 1.0 / dt;
    hopt.cfc_hz = fs_hz >= hopt.filter.min_rate_ratio * 1000.0 * (1.0 - 1e-9) ? 1000.0 : 0.0;
    if (hopt.cfc_hz == 0.0)
      log.warn("head acceleration sampled at {:g} Hz < 10 kHz: CFC 1000 needs 10 kHz, HIC is computed unfiltered", fs_hz);
    const auto curves = injury::load_head_risk_curves();
    head_res = injury::assess_head(hin, hopt, curves.front());
    sm["hic15"] = head_res.hic15.value;
    sm["hic15_t1_s"] = head_res.hic15.t1_s;
    sm["hic15_t2_s"] = head_res.hic15.t2_s;
    if (car) {
      // Share of the HIC15 window with the head touching the vehicle: 0 means the peak is not the head impact but
      // a load through the neck (a joint reaching its hard limit gives a one-step spike).
      std::size_t in = 0, touch = 0;
      for (std::size_t i = 0; i < head_t.size(); ++i)
        if (head_t[i] >= head_res.hic15.t1_s && head_t[i] <= head_res.hic15.t2_s) ++in, touch += head_contact[i];
      const double share = in > 0 ? static_cast<double>(touch) / static_cast<double>(in) : 0.0;
      sm["hic15_head_contact_share"] = share;
      // The neck coordinates at a hard limit at the HIC15 peak (a limit reached within one step is an impulse
      // that the head acceleration shows as a spike).
      std::string at_limit;
      const double t_pk = head_res.peak_g.t_s >= head_res.hic15.t1_s && head_res.peak_g.t_s <= head_res.hic15.t2_s
                              ? head_res.peak_g.t_s
                              : 0.5 * (head_res.hic15.t1_s + head_res.hic15.t2_s);
      const auto it = std::lower_bound(sample_t.begin(), sample_t.end(), t_pk);
      if (it != sample_t.end()) {
        const auto si = static_cast<std::size_t>(it - sample_t.begin());
        for (std::size_t ci = 0; ci < coord_names.size(); ++ci) {
          const auto [j, k] = coord_index[ci];
          const auto& jt = body.model.joints[static_cast<std::size_t>(j)];
          const auto& co = jt.coords[static_cast<std::size_t>(k)];
          if (co.translation || jt.name.rfind("neck", 0) != 0 || si >= coord_rec[ci]->size()) continue;
          const double q = (*coord_rec[ci])[si] * units::deg, tol = 0.25 * units::deg;
          if (q >= co.hi - tol || q <= co.lo + tol)
            at_limit += fmt::format("{}{} ({:.1f} deg)", at_limit.empty() ? "" : ", ", coord_names[ci], units::to_deg(q));
        }
      }
      const double window = head_res.hic15.t2_s - head_res.hic15.t1_s;
      if (head_res.hic15.value > 0.0 && (share == 0.0 || window < 1.0e-3)) {
        hic_warning = fmt::format(
            "the HIC15 window ({:.2f}-{:.2f} ms, {:.2f} ms long, head on the vehicle in {:.0f} % of it) is an impulsive "
            "spike of the head acceleration ({:.0f} g), not a head-impact pulse{}",
            1e3 * head_res.hic15.t1_s, 1e3 * head_res.hic15.t2_s, 1e3 * window, 100.0 * share, head_res.peak_g.value,
            at_limit.empty() ? "" : "; at its peak the neck is at a hard joint limit: " + at_limit);
        sm["hic15_warning"] = hic_warning;
        log.warn("{}", hic_warning);
      }
    }
    sm["hic36"] = head_res.hic36.value;
    sm["hic36_t1_s"] = head_res.hic36.t1_s;
    sm["hic36_t2_s"] = head_res.hic36.t2_s;
    sm["head_acc_peak_g"] = head_res.peak_g.value;
    sm["head_acc_peak_t_s"] = head_res.peak_g.t_s;
    sm["head_a3ms_g"] = head_res.a3ms_g ? nlohmann::json(*head_res.a3ms_g) : nlohmann::json();
    sm["head_cfc"] = head_res.cfc_hz;
    sm["risk_curve"] = head_res.risk_curve;
    sm["risk_ais2plus"] = head_res.risk.ais2plus;
    sm["risk_ais3plus"] = head_res.risk.ais3plus;
    sm["risk_ais4plus"] = head_res.risk.ais4plus;
  }

  // Head impact: first head-vehicle contact after the first vehicle-body contact.
  if (car && car_stepped) {
    const auto first = car->contact().first_contact();
    const auto hf = car->contact().first_contact(head);
    sm["first_contact_time_s"] = first.occurred ? nlohmann::json(first.time) : nlohmann::json();
    sm["first_contact_zone"] =
        first.occurred ? nlohmann::json(vmodel.zones[static_cast<std::size_t>(first.zone)].name) : nlohmann::json();
    if (hf.occurred && first.occurred) {
      sm["head_impact_time_s"] = hf.time - first.time;
      sm["head_impact_zone"] = vmodel.zones[static_cast<std::size_t>(hf.zone)].name;
      sm["wad_head_m"] = hf.wad;
      sm["head_impact_speed_mps"] = hf.relative_velocity_W.norm();
    } else {
      sm["head_impact_time_s"] = nlohmann::json();
      sm["head_impact_zone"] = "none";
      sm["wad_head_m"] = nlohmann::json();
      sm["head_impact_speed_mps"] = nlohmann::json();
    }
    nlohmann::json zones = nlohmann::json::object();
    for (int z = 0; z < static_cast<int>(vmodel.zones.size()); ++z) {
      const auto& zr = car->contact().zone(z);
      zones[vmodel.zones[static_cast<std::size_t>(z)].name] = {
          {"peak_force_N", zr.peak_normal_force},
          {"peak_time_s", zr.peak_time},
          {"first_contact_s", zr.first.occurred ? nlohmann::json(zr.first.time) : nlohmann::json()}};
    }
    sm["zones"] = zones;
    sm["vehicle"] = {{"type", s.vehicle->type},
                     {"speed_kmh", units::to_kmh(s.vehicle->speed_mps)},
                     {"status", vmodel.status},
                     {"first_contact_distance_m", contact_distance}};
    const auto& en = car->contact().energy();
    sm["contact_energy_J"] = {{"work_on_pedestrian", en.work_on_targets}, {"stored", en.stored},
                              {"hysteresis", en.hysteresis}, {"damping", en.damping}, {"friction", en.friction}};
    sm["vehicle_contact_depth_limited"] = {{"count", car->contact().depth_limit().count},
                                           {"max_cut_m", car->contact().depth_limit().max_cut}};
    if (!car->contact().soft_targets().empty()) {
      vehicles::FirstContact sf;
      for (int k = 0; k < static_cast<int>(car->contact().soft_targets().size()); ++k) {
        const auto f = car->contact().first_contact_soft(k);
        if (f.occurred && (!sf.occurred || f.time < sf.time)) sf = f;
      }
      sm["vehicle_soft_contact"] = {
          {"soft_bodies", car->contact().soft_targets().size()},
          {"surface_nodes", soft_surface_nodes},
          {"bone_radius_pieces", bone_radius_pieces},
          {"bone_cover_m", soft_plan->bone_cover},
          {"first_contact_s", sf.occurred ? nlohmann::json(sf.time) : nlohmann::json()},
          {"first_contact_body", sf.occurred ? nlohmann::json(soft.names[static_cast<std::size_t>(sf.soft)]) : nlohmann::json()},
          {"peak_normal_force_N", car->contact().soft_peak_normal_force()},
          {"peak_time_s", car->contact().soft_peak_time()}};
    }
  }

  // Long bones: section forces, moments and strain of every named section; the struck leg's headline numbers.
  const injury::InjuryTolerances tol = injury::load_tolerances();
  nlohmann::json strain = nlohmann::json::object();
  bool any_fracture = false;
  for (std::size_t i = 0; i < body.model.sections.size() && !sample_t.empty(); ++i) {
    const auto& sec = body.model.sections[i];
    const std::string bone = sec.name.rfind("femur", 0) == 0 ? "femur" : "tibia";
    double tol_m = 0.0;
    std::string tol_src;
    for (const auto& b : tol.bending)
      if (b.name == bone) {
        tol_m = b.moment_nm;
        tol_src = b.source;
      }
    const auto a = injury::assess_bone(bone, sec.geometry, sec.material, sections[i].history, tol.fracture_strain, tol_m, tol_src);
    any_fracture = any_fracture || a.fracture;
    strain[sec.name] = {{"value", a.peak_strain},        {"time_s", a.peak_strain_t_s},
                        {"angle_deg", units::to_deg(a.peak_strain_theta_rad)},
                        {"fracture", a.fracture},        {"threshold", a.fracture_strain},
                        {"moment_peak_Nm", a.peak_moment_nm}, {"moment_ratio", a.moment_ratio},
                        {"shear_peak_N", max_abs(sections[i].shear_n)}};
  }
  sm["bone_strain_max"] = strain;
  sm["bone_fracture"] = any_fracture;
  sm["bone_fracture_strain_source"] = tol.fracture_strain_source;
  const int fem = find_section(body.model, "femur", "mid", side);
  int tib = find_section(body.model, "tibia", "bumper", side);
  if (tib < 0) tib = find_section(body.model, "tibia", "mid", side);
  const auto section_peaks = [&](int i, const char* force_key, const char* moment_key) {
    if (i < 0 || sample_t.empty()) {
      sm[force_key] = nlohmann::json();
      sm[moment_key] = nlohmann::json();
      return;
    }
    sm[force_key] = max_abs(sections[static_cast<std::size_t>(i)].shear_n);
    std::vector<double> m;
    const auto& h = sections[static_cast<std::size_t>(i)].history;
    for (std::size_t k = 0; k < h.my_nm.size(); ++k) m.push_back(std::hypot(h.my_nm[k], h.mz_nm[k]));
    sm[moment_key] = max_abs(m);
  };
  section_peaks(fem, "femur_force_peak_N", "femur_moment_peak_Nm");
  section_peaks(tib, "tibia_force_peak_N", "tibia_moment_peak_Nm");
  sm["femur_section"] = fem >= 0 ? body.model.sections[static_cast<std::size_t>(fem)].name : "";
  sm["tibia_section"] = tib >= 0 ? body.model.sections[static_cast<std::size_t>(tib)].name : "";

  // Knee of the struck leg: bending (varus/valgus) and shear.
  const std::string knee = fmt::format("knee_{}", side);
  const auto coord_max = [&](const std::string& suffix) -> double {
    const auto it = rec.find(knee + "_" + suffix);
    return it == rec.end() ? kNaN : max_abs(it->second);
  };
  sm["knee_bending_max_deg"] = finite_or_null(coord_max("varus"));
  const double sap = coord_max("shear_ap"), sml = coord_max("shear_ml");
  sm["knee_shear_max_m"] = finite_or_null(std::isfinite(sap) && std::isfinite(sml) ? std::max(sap, sml) : kNaN);

  // ---- report ------------------------------------------------------------------------------------------
  if (opt.report && !sample_t.empty()) {
    Report r;
    r.title = fmt::format("pedimpact run: {}", s.name);
    r.subtitle = car ? fmt::format("{} at {:.0f} km/h, AM50 {} posture, struck {}, {} muscles, {} backend",
                                   s.vehicle->type, units::to_kmh(s.vehicle->speed_mps), s.body.posture,
                                   s.body.struck_right ? "right" : "left", to_string(s.muscles), engine::to_string(ws.backend))
                     : fmt::format("no vehicle, AM50 {} posture, {} backend", s.body.posture, engine::to_string(ws.backend));
    const auto num = [&](const char* key, const char* fmt_s, double scale = 1.0) -> std::string {
      if (!sm.contains(key) || !sm[key].is_number()) return "n/a";
      return fmt::format(fmt::runtime(fmt_s), sm[key].get<double>() * scale);
    };
    r.facts = {{"status", failure.empty() ? std::string(output::kNormal) : std::string(output::kError) + ": " + failure},
               {"simulated time", fmt::format("{:.1f} ms ({} steps of {:g} ms)", t_end * 1e3, world->step_count(), dt * 1e3)}};
    r.facts.push_back(
        {"body", soft_plan ? fmt::format("AM50 with soft leg muscles: {} volumes, {} nodes, {} tetrahedra, {:.2f} kg; "
                                         "smallest volume ratio J {:.3f}, largest anchor error {:.2g} mm",
                                         soft.ids.size(), soft.nodes, soft.tets, soft_mass, soft_j_min,
                                         soft_anchor_err * 1e3)
                           : std::string("AM50, rigid bones and lumped soft tissue (no soft muscle volumes)")});
    if (enough_head) {
      r.facts.push_back({"HIC15", fmt::format("{:.1f} (window {:.1f} – {:.1f} ms){}", head_res.hic15.value,
                                              head_res.hic15.t1_s * 1e3, head_res.hic15.t2_s * 1e3,
                                              hic_warning.empty() ? "" : "; WARNING: " + hic_warning)});
      r.facts.push_back({"head acceleration peak", fmt::format("{:.1f} g", head_res.peak_g.value)});
      r.facts.push_back({"AIS3+ risk (" + head_res.risk_curve + ")", fmt::format("{:.1f} %", 100 * head_res.risk.ais3plus)});
    }
    if (car && car_stepped) {
      r.facts.push_back({"head impact time", num("head_impact_time_s", "{:.1f} ms", 1e3)});
      r.facts.push_back({"head impact zone", sm["head_impact_zone"].get<std::string>()});
      r.facts.push_back({"WAD of head contact", num("wad_head_m", "{:.3f} m")});
      r.facts.push_back({"head impact speed", num("head_impact_speed_mps", "{:.2f} m/s")});
    }
    r.facts.push_back({"femur shear force peak", num("femur_force_peak_N", "{:.0f} N")});
    r.facts.push_back({"tibia shear force peak", num("tibia_force_peak_N", "{:.0f} N")});
    r.facts.push_back({"femur bending moment peak", num("femur_moment_peak_Nm", "{:.0f} N·m")});
    r.facts.push_back({"tibia bending moment peak", num("tibia_moment_peak_Nm", "{:.0f} N·m")});
    r.facts.push_back({"knee bending max", num("knee_bending_max_deg", "{:.1f}°")});
    r.facts.push_back({"bone fracture predicted", any_fracture ? "yes" : "no"});
    if (sm.contains("vehicle_soft_contact")) {
      const auto& sc = sm["vehicle_soft_contact"];
      r.facts.push_back(
          {"vehicle contact on the soft muscles",
           fmt::format("{} surface nodes of {} volumes (bones under them at bone radius + {:g} mm); first: {}; "
                       "node force peak {:.0f} N at {:.1f} ms",
                       sc["surface_nodes"].get<std::size_t>(), sc["soft_bodies"].get<std::size_t>(),
                       1e3 * sc["bone_cover_m"].get<double>(),
                       sc["first_contact_body"].is_string()
                           ? fmt::format("{} at {:.2f} ms", sc["first_contact_body"].get<std::string>(),
                                         1e3 * sc["first_contact_s"].get<double>())
                           : std::string("none"),
                       sc["peak_normal_force_N"].get<double>(), 1e3 * sc["peak_time_s"].get<double>())});
    }
    r.facts.push_back({"energy balance error (max)", fmt::format("{:.2f} %", 100 * energy_error_max)});

    std::vector<double> t_ms;
    for (double t : sample_t) t_ms.push_back(t * 1e3);
    // Trajectories in the x-z plane (vehicle frame when there is a vehicle).
    ReportPlot traj_plot{car ? "Landmark trajectories, vehicle frame (x rearward, z up)" : "Landmark trajectories (y, z)",
                         car ? "x [m]" : "y [m]", "z [m]", {}, std::nullopt, "", true};
    for (const auto& l : {"HC", "T12", "AC_R", "KR", "AR", "AC_L", "KL", "AL"})
      if (rec.count(std::string(l) + "_x"))
        traj_plot.series.push_back({l, rec[std::string(l) + "_x"], rec[std::string(l) + "_z"], false, ""});
    if (car) {
      const auto hf = car_stepped ? car->contact().first_contact(head) : vehicles::FirstContact{};
      if (hf.occurred)
        traj_plot.series.push_back({"head contact", {hf.point_V.x()}, {hf.point_V.z()}, true, "#000000"});
      ReportSeries prof{"vehicle profile", {}, {}, false, "#888888"};
      for (int i = 0; i < vmodel.profile.point_count(); ++i) {
        prof.x.push_back(vmodel.profile.point(i).x());
        prof.y.push_back(vmodel.profile.point(i).y());
      }
      traj_plot.series.push_back(prof);
    }
    r.plots.push_back(traj_plot);
    if (enough_head) {
      std::vector<double> ht_ms;
      for (double t : head_t) ht_ms.push_back(t * 1e3);
      ReportPlot acc{"Head COG acceleration (resultant, CFC " + fmt::format("{:g}", head_res.cfc_hz) + ")", "t [ms]", "a [g]",
                     {{"resultant", ht_ms, head_res.resultant_g, false, ""}},
                     std::pair{head_res.hic15.t1_s * 1e3, head_res.hic15.t2_s * 1e3},
                     fmt::format("HIC15 = {:.1f}", head_res.hic15.value), false};
      r.plots.push_back(acc);
    }
    ReportPlot sec_plot{"Section shear force (resultant)", "t [ms]", "V [N]", {}, std::nullopt, "", false};
    ReportPlot mom_plot{"Section bending moment (resultant)", "t [ms]", "M [N·m]", {}, std::nullopt, "", false};
    for (std::size_t i = 0; i < body.model.sections.size(); ++i) {
      const auto& nm = body.model.sections[i].name;
      if (nm.size() < 2 || nm.back() != side) continue;
      sec_plot.series.push_back({nm, t_ms, sections[i].shear_n, false, ""});
      std::vector<double> m;
      for (std::size_t k = 0; k < sections[i].history.my_nm.size(); ++k)
        m.push_back(std::hypot(sections[i].history.my_nm[k], sections[i].history.mz_nm[k]));
      mom_plot.series.push_back({nm, t_ms, m, false, ""});
    }
    r.plots.push_back(sec_plot);
    r.plots.push_back(mom_plot);
    if (car) {
      ReportPlot zp{"Contact force per vehicle zone", "t [ms]", "F [N]", {}, std::nullopt, "", false};
      for (const auto& z : vmodel.zones) zp.series.push_back({z.name, t_ms, rec["zone_" + z.name], false, ""});
      r.plots.push_back(zp);
    }
    ReportPlot kp{"Struck-side knee", "t [ms]", "angle [deg]", {}, std::nullopt, "", false};
    for (const char* c : {"flexion", "varus"})
      if (rec.count(knee + "_" + c)) kp.series.push_back({knee + "_" + c, t_ms, rec[knee + "_" + c], false, ""});
    r.plots.push_back(kp);
    ReportPlot ep{"Energy", "t [ms]", "E [J]",
                  {{"kinetic", t_ms, rec["energy_kinetic"], false, ""}, {"balance error", t_ms, rec["energy_error"], false, ""}},
                  std::nullopt, "", false};
    r.plots.push_back(ep);
    // Kinematic snapshots (the paper's Appendix 1): segment axes in the x-z plane of the vehicle frame.
    for (const auto& snap : snapshots) {
      ReportPlot sp{fmt::format("t = {:.0f} ms", snap.t * 1e3), car ? "x [m]" : "y [m]", "z [m]", {}, std::nullopt, "", true};
      const engine::Pose X_VW = snap.X_WV.inverse();
      ReportSeries segs{"body", {}, {}, false, "#1f77b4"};
      for (std::size_t g = 0; g < body.model.segments.size(); ++g) {
        const auto& seg = body.model.segments[g];
        if ((seg.axis_to - seg.axis_from).norm() < 1e-6) continue;
        Vec3 a = snap.poses[g].apply(seg.axis_from), b = snap.poses[g].apply(seg.axis_to);
        if (car) {
          a = X_VW.transform(a);
          b = X_VW.transform(b);
        }
        // One line per segment: a NaN point breaks the line between segments.
        for (const Vec3& p : {a, b}) {
          segs.x.push_back(car ? p.x() : p.y());
          segs.y.push_back(p.z());
        }
        segs.x.push_back(kNaN);
        segs.y.push_back(kNaN);
      }
      sp.series.push_back(segs);
      if (car) {
        ReportSeries prof{"vehicle", {}, {}, false, "#888888"};
        for (int i = 0; i < vmodel.profile.point_count(); ++i) {
          prof.x.push_back(vmodel.profile.point(i).x());
          prof.y.push_back(vmodel.profile.point(i).y());
        }
        sp.series.push_back(prof);
      }
      r.snapshots.push_back(sp);
    }
    r.footer = fmt::format("pedimpact {} · scenario {} · {} · vehicle numbers: {}", sm.value("pedimpact_version", ""),
                           s.source, world->describe(), car ? vmodel.status : "no vehicle");
    write_report(r, out.path("report.html"));
  }

  if (!failure.empty()) {
    out.finish_error(failure);
    return false;
  }
  out.finish_normal();
  return true;
}

}  // namespace ped::scenarios
