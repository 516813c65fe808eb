#include "scenarios/placement.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <string>

#include "bodies/soft/tet_mesh.h"
#include "engine/core/error.h"

namespace ped::scenarios {

using engine::Vec3;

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

engine::Pose vehicle_frame_at(double u, const Vec3& pelvis, const engine::Quat& q_WV, double lateral_offset) {
  const Vec3 x_v = q_WV * Vec3::UnitX(), y_v = q_WV * Vec3::UnitY();
  // The front is u metres upstream of the pelvis; upstream (against the travel direction -x_V) is +x_V.
  const Vec3 p = Vec3(pelvis.x(), pelvis.y(), 0.0) + x_v * u - y_v * lateral_offset;
  return engine::Pose::from(p, q_WV);
}

double first_contact_distance(const vehicles::VehicleModel& car, const engine::World& world,
                              const VehicleTargets& targets, const Vec3& pelvis, const engine::Quat& q_WV,
                              double lateral_offset) {
  double lo = -0.5, hi = 3.0;  // lo: vehicle front 0.5 m past the pelvis (touching), hi: 3 m away (free)
  if (!touches(car, world, targets, vehicle_frame_at(lo, pelvis, q_WV, lateral_offset)))
    throw InputError(fmt::format(
        "vehicle '{}': it does not reach the pedestrian at vehicle.lateral_offset_m = {:g} m (no zone touches the body "
        "even 0.5 m past the pelvis)",
        car.name, lateral_offset));
  if (touches(car, world, targets, vehicle_frame_at(hi, pelvis, q_WV, lateral_offset)))
    throw InputError(fmt::format("vehicle '{}': it touches the pedestrian 3 m before the pelvis (profile data?)", car.name));
  while (hi - lo > 1.0e-5) {
    const double mid = 0.5 * (lo + hi);
    (touches(car, world, targets, vehicle_frame_at(mid, pelvis, q_WV, lateral_offset)) ? lo : hi) = mid;
  }
  return lo;
}

VehiclePlacement place_vehicle(const vehicles::VehicleModel& car, const engine::World& world,
                               const VehicleTargets& targets, const Vec3& pelvis, bool struck_right,
                               double lateral_offset, double speed, double first_contact_time) {
  const engine::Quat q_WV = vehicle_orientation(struck_right);
  VehiclePlacement p;
  p.contact_distance = first_contact_distance(car, world, targets, pelvis, q_WV, lateral_offset);
  p.X_WV0 = vehicle_frame_at(p.contact_distance + speed * first_contact_time, pelvis, q_WV, lateral_offset);
  return p;
}

}  // namespace ped::scenarios
