// A small soft block dropped in a Bullet deformable world and its extent, shared by the soft contact
// validation (soft_contact_test.cpp) and the collision-filter unit tests (soft_contact_filter_test.cpp).
#pragma once

#include "engine/api/world.h"
#include "tests/engine/soft_test_util.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ped::engine::test {

inline constexpr double kSide = 0.04;  // block side [m]

/// 3 x 3 x 3 cells (64 nodes, 162 tetrahedra), E = 50 kPa, nu = 0.45, with a little stiffness-proportional
/// damping (beta = 1 ms) so that the impact vibration decays within the test (undamped, the elastic block
/// bounces and rocks on its edges for over a second).
inline Block drop_block(const std::string& name, const Vec3& lower_corner) {
  Block b = make_block(name, lower_corner, Vec3(kSide, kSide, kSide), 3, 3, 3, 1060);
  b.desc.material = material_from(50e3, 0.45, 1e-3);
  return b;
}

struct Extent {
  double z_min = 1e9, z_max = -1e9;
  Vec3 com_velocity = Vec3::Zero();
};
inline Extent extent(const World& w, SoftBodyId sb) {
  Extent e;
  const auto x = w.node_positions(sb);
  const auto v = w.node_velocities(sb);
  const auto& m = w.soft_body_desc(sb).node_mass;
  double M = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    e.z_min = std::min(e.z_min, x[i].z());
    e.z_max = std::max(e.z_max, x[i].z());
    e.com_velocity += m[i] * v[i];
    M += m[i];
  }
  e.com_velocity /= M;
  return e;
}

struct DropResult {
  double lowest = 1e9;   // lowest node over the whole run [m]
  double j_min = 1.0;    // smallest volume ratio over the run
  Extent final;
};
inline DropResult run(World& w, SoftBodyId sb, double t_end) {
  DropResult r;
  while (w.time() < t_end - 1e-9) {
    w.step();
    r.lowest = std::min(r.lowest, extent(w, sb).z_min);
    r.j_min = std::min(r.j_min, w.soft_min_volume_ratio(sb));
  }
  r.final = extent(w, sb);
  return r;
}

}  // namespace ped::engine::test
