// Where the vehicle starts: its orientation for a lateral impact, what it can touch on the pedestrian, and the
// distance at which it first touches (bisection), so that first contact happens at a planned time.
// World-reading only: nothing here steps or changes the world.
#pragma once

#include <cstddef>
#include <vector>

#include "bodies/assemble.h"
#include "bodies/soft/body_muscles.h"
#include "engine/api/world.h"
#include "vehicles/contact.h"
#include "vehicles/model.h"

namespace ped::scenarios {

/// Orientation of the vehicle frame V in W for a lateral impact: the vehicle travels along -x_V towards the
/// struck side of a pedestrian facing +x_W (struck right: the car comes from -y_W and moves along +y_W).
engine::Quat vehicle_orientation(bool struck_right);

/// What the vehicle can touch: rigid shapes and soft bodies' surface nodes.
struct VehicleTargets {
  std::vector<vehicles::ContactTarget> rigid;
  std::vector<vehicles::SoftContactTarget> soft;
  int bone_radius_pieces = 0;  ///< long-bone piece capsules at bone radius + cover (soft muscles)
  std::size_t soft_surface_nodes = 0;
};

/// Every collision shape of the body; with soft leg muscles the femur and tibia pieces' capsules (which carry the
/// flesh radius for the engine's own contacts) are replaced by capsules of the bone's periosteal radius (the
/// largest outer semi-axis of the bone's sections, data/injury/bone.yaml) plus `bone_cover` [m], and every soft
/// body is a node-contact target with its boundary triangles (docs/vehicles.md, "Soft bodies").
VehicleTargets vehicle_targets(const engine::World& world, const bodies::AssembledBody& body,
                               const bodies::soft::SoftLegs& soft, double bone_cover);

/// True if any target touches any zone with the vehicle frame at X_WV.
bool touches(const vehicles::VehicleModel& car, const engine::World& world, const VehicleTargets& targets,
             const engine::Pose& X_WV);

/// The vehicle frame at distance u [m] before the pedestrian along the travel direction: at u = 0 the vehicle's
/// front-most point passes the pelvis; the pedestrian's pelvis sits at lateral position lateral_offset [m] in V.
engine::Pose vehicle_frame_at(double u, const engine::Vec3& pelvis, const engine::Quat& q_WV, double lateral_offset);

/// Largest u [m] at which the vehicle touches the pedestrian (bisection to 0.01 mm). Throws InputError when the
/// vehicle misses the pedestrian entirely, or touches it 3 m before the pelvis.
double first_contact_distance(const vehicles::VehicleModel& car, const engine::World& world,
                              const VehicleTargets& targets, const engine::Vec3& pelvis, const engine::Quat& q_WV,
                              double lateral_offset);

struct VehiclePlacement {
  double contact_distance = 0.0;  ///< u of first touch [m]
  engine::Pose X_WV0;             ///< the vehicle frame at t = 0
};

/// The vehicle frame at t = 0 for first contact at `first_contact_time` [s] when it travels at `speed` [m/s]:
/// u0 = first-touch distance + speed * first_contact_time.
VehiclePlacement place_vehicle(const vehicles::VehicleModel& car, const engine::World& world,
                               const VehicleTargets& targets, const engine::Vec3& pelvis, bool struck_right,
                               double lateral_offset, double speed, double first_contact_time);

}  // namespace ped::scenarios
