// Unit test (not validation: no reference outside the code) of thread independence with soft bodies: two
// Bullet deformable worlds (each with a soft bar anchored to a fixed and a dynamic bone, a nodal fibre load and
// a soft block dropped on the ground) stepped concurrently in two threads give bit-identical results to the
// same worlds stepped one after the other.
// (Bullet is built without BT_THREADSAFE; each world owns its solver, its sparse SDF and its forces, and
// pedimpact's backend has no global state.)
#include "engine/api/world.h"
#include "tests/engine/soft_test_util.h"

#include <gtest/gtest.h>

#include <cstring>
#include <thread>
#include <vector>

namespace ped::engine::test {
namespace {

/// A small scene; `variant` changes the load so that the two worlds differ from each other.
std::unique_ptr<World> make_scene(int variant) {
  auto w = make_world(soft_settings());
  w->add_ground();
  const BodyId a = w->add_body(box_desc("a", Motion::fixed, 0, Vec3(0.01, 0.02, 0.02), Vec3(-0.01, 0.01, 0.31)));
  const BodyId b = w->add_body(box_desc("b", Motion::dynamic, 0.3, Vec3(0.01, 0.02, 0.02), Vec3(0.11, 0.01, 0.31)));
  Block bar = make_block("bar", Vec3(0, 0, 0.3), Vec3(0.1, 0.02, 0.02), 10, 2, 2, 1060);
  bar.desc.material = material_from(50e3, 0.45);
  anchor_nodes(bar.desc, bar.face_x(0), a);
  anchor_nodes(bar.desc, bar.face_x(10), b);
  w->add_soft_body(bar.desc);
  Block blk = make_block("block", Vec3(0.2, 0, 0.05), Vec3(0.03, 0.03, 0.03), 3, 3, 3, 1060);
  blk.desc.material = material_from(50e3 * (1 + 0.2 * variant), 0.45, 1e-3);
  w->add_soft_body(blk.desc);
  return w;
}

void advance(World& w, int variant, int steps) {
  for (int i = 0; i < steps; ++i) {
    const int mid = 5 + 11 * (1 + 3 * 1);  // node (5, 1, 1) of the 10 x 2 x 2-cell bar
    w.add_nodal_force(SoftBodyId{0}, mid, Vec3(0, 0, -0.5 - 0.1 * variant));
    w.step();
  }
}

std::vector<double> snapshot(const World& w) {
  std::vector<double> out;
  for (int s = 0; s < w.soft_body_count(); ++s) {
    for (const Vec3& x : w.node_positions(SoftBodyId{s})) out.insert(out.end(), x.data(), x.data() + 3);
    for (const Vec3& v : w.node_velocities(SoftBodyId{s})) out.insert(out.end(), v.data(), v.data() + 3);
  }
  for (int b = 0; b < w.body_count(); ++b) {
    const BodyState st = w.body_state(BodyId{b});
    out.insert(out.end(), st.pose.position.data(), st.pose.position.data() + 3);
    out.insert(out.end(), st.linear_velocity.data(), st.linear_velocity.data() + 3);
  }
  return out;
}

TEST(SoftThreads, ConcurrentWorldsAreBitIdenticalToSequentialOnes) {
  const int steps = 1500;
  std::vector<double> sequential[2], threaded[2];
  for (int v = 0; v < 2; ++v) {
    auto w = make_scene(v);
    advance(*w, v, steps);
    sequential[v] = snapshot(*w);
  }
  std::thread t[2];
  for (int v = 0; v < 2; ++v)
    t[v] = std::thread([&threaded, v, steps] {
      auto w = make_scene(v);
      advance(*w, v, steps);
      threaded[v] = snapshot(*w);
    });
  for (auto& th : t) th.join();
  for (int v = 0; v < 2; ++v) {
    ASSERT_EQ(sequential[v].size(), threaded[v].size());
    EXPECT_EQ(std::memcmp(sequential[v].data(), threaded[v].data(), sizeof(double) * sequential[v].size()), 0)
        << "world " << v;
  }
  EXPECT_NE(sequential[0], sequential[1]);  // the two scenes really differ
}

}  // namespace
}  // namespace ped::engine::test
