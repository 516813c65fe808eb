// Unit tests (not validation: they check the engine's collision filtering, for which there is no outside
// reference) of soft-rigid filtering in the Bullet deformable world: group/mask filters and exclusions let a soft
// block pass through a rigid body; a muscle does not collide with the bones it is anchored to (unless asked to).
// Moved out of soft_contact_test.cpp (validation) unchanged.
#include "engine/api/world.h"
#include "tests/engine/soft_drop_util.h"
#include "tests/engine/soft_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace ped::engine::test {
namespace {

// What Bullet filters for soft-rigid pairs: the broadphase group/mask and per-pair exclusions
// (btCollisionDispatcher::needsCollision). A block falls from 2 cm onto a fixed slab (top at z = 0.1 m) above
// the ground; filtered, it falls through the slab and lands on the ground instead.
TEST(SoftContact, GroupMaskAndExclusionLetTheBlockPassThroughARigidBody) {
  for (int mode = 0; mode < 3; ++mode) {
    SCOPED_TRACE(mode);
    auto w = make_world(soft_settings());
    w->add_ground();
    BodyDesc slab = box_desc("slab", Motion::fixed, 0, Vec3(0.1, 0.1, 0.01), Vec3(0, 0, 0.09));
    Block b = drop_block("block", Vec3(-kSide / 2, -kSide / 2, 0.12));
    if (mode == 1) {  // the slab is in group 2, which the block's mask leaves out
      slab.filter = {2, 0xFFFFFFFFu};
      b.desc.filter = {1, ~2u};
    }
    const BodyId s = w->add_body(slab);
    const SoftBodyId sb = w->add_soft_body(b.desc);
    if (mode == 2) w->exclude_collision(sb, s);
    const DropResult r = run(*w, sb, mode == 0 ? 0.15 : 0.3);
    if (mode == 0) {
      EXPECT_GT(r.lowest, 0.1 - 1e-3);
      EXPECT_LT(r.final.z_min, 0.1 + 5e-3);
    } else {
      EXPECT_GT(r.lowest, -1e-3);
      EXPECT_LT(r.final.z_min, 5e-3);
    }
    EXPECT_GT(r.j_min, 0.5);
  }
}

// A muscle whose end nodes lie inside its bones' shapes (as meshes attached to bone surfaces do): by default
// it never collides with the bodies it is anchored to and stays at rest; with collide_with_anchor_bodies the
// contact pushes the unanchored nodes inside the bones out (Bullet exempts only the anchored nodes).
TEST(SoftContact, MuscleDoesNotCollideWithItsOwnBones) {
  for (bool collide : {false, true}) {
    SCOPED_TRACE(collide ? "collide_with_anchor_bodies" : "default");
    auto w = make_world(soft_settings(1e-4, Vec3::Zero()));
    // bones overlap the first and last 2 cm of the bar
    const BodyId a = w->add_body(box_desc("femur", Motion::fixed, 0, Vec3(0.02, 0.03, 0.03), Vec3(0.0, 0.01, 0.01)));
    const BodyId b = w->add_body(box_desc("tibia", Motion::fixed, 0, Vec3(0.02, 0.03, 0.03), Vec3(0.2, 0.01, 0.01)));
    Block bar = make_block("gastrocnemius", Vec3::Zero(), Vec3(0.2, 0.02, 0.02), 20, 2, 2, 1060);
    bar.desc.material = material_from(50e3, 0.45);
    anchor_nodes(bar.desc, bar.face_x(0), a);
    anchor_nodes(bar.desc, bar.face_x(20), b);
    bar.desc.collide_with_anchor_bodies = collide;
    const SoftBodyId sb = w->add_soft_body(bar.desc);
    double moved = 0;
    for (int i = 0; i < 200; ++i) {
      w->step();
      const auto x = w->node_positions(sb);
      for (size_t k = 0; k < x.size(); ++k) moved = std::max(moved, (x[k] - bar.desc.nodes[k]).norm());
    }
    if (collide) {
      EXPECT_GT(moved, 1e-3);
    } else {
      EXPECT_LT(moved, 1e-12);
      EXPECT_LT(w->soft_kinetic_energy(sb), 1e-20);
    }
  }
}

}  // namespace
}  // namespace ped::engine::test
