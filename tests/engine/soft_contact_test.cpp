// Validation of soft-rigid and soft-soft contact in the Bullet deformable world: a soft block dropped onto the
// ground and onto a rigid box comes to rest on top without tunnelling or inversion; soft bodies rest on each
// other unless filtered. Reference: static equilibrium of a body resting on a support (analytic: at rest, on
// the surface within the collision margin, squashed by its own weight by rho g h / E, linear elasticity).
// The pure collision-filter checks (group/mask, exclusions, a muscle and its own bones) are unit tests:
// soft_contact_filter_test.cpp.
#include "engine/api/world.h"
#include "tests/engine/soft_drop_util.h"
#include "tests/engine/soft_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace ped::engine::test {
namespace {

// Dropped from 5 cm (1 m/s at impact). Soft-rigid contact is a hard velocity constraint on the nodes,
// kept at the soft body's collision margin (contact.bullet_margin = 0.5 mm) from the surface; 1 mm below
// the surface would be tunnelling. "At rest": COM speed below 1 cm/s after 0.6 s.
// Reference: static equilibrium on a rigid support. Tolerances: lowest node never more than 1 mm below the
// surface (tunnelling), final lowest node on the surface within 1 mm (twice the 0.5 mm margin), COM speed
// < 0.01 m/s, volume ratio J > 0.5 (no inversion), height = 40 mm within 3 mm (the weight squashes it by
// rho g h / E ~ 1 %, 0.4 mm; the rest is the margin and the residual rocking).
TEST(SoftContact, BlockDroppedOnTheGroundComesToRestOnIt) {
  auto w = make_world(soft_settings());
  w->add_ground();
  const SoftBodyId sb = w->add_soft_body(drop_block("block", Vec3(-kSide / 2, -kSide / 2, 0.05)).desc);
  const DropResult r = run(*w, sb, 0.6);
  EXPECT_GT(r.lowest, -1e-3);
  EXPECT_NEAR(r.final.z_min, 0.0, 1e-3);
  EXPECT_LT(r.final.com_velocity.norm(), 0.01);
  EXPECT_GT(r.j_min, 0.5);
  EXPECT_NEAR(r.final.z_max, kSide, 3e-3);  // squashed by its weight only (rho g h / E ~ 1 %)
}

// Reference: static equilibrium on a dynamic rigid box that itself rests on the ground; the same tolerances
// (1 mm on the contact heights, 0.01 m/s, J > 0.5), and the box stays on the ground within 1 mm.
TEST(SoftContact, BlockDroppedOnARigidBoxRestsOnTop) {
  auto w = make_world(soft_settings());
  w->add_ground();
  const BodyId box = w->add_body(box_desc("box", Motion::dynamic, 2.0, Vec3(0.05, 0.05, 0.05), Vec3(0, 0, 0.05)));
  const SoftBodyId sb = w->add_soft_body(drop_block("block", Vec3(-kSide / 2, -kSide / 2, 0.15)).desc);
  const DropResult r = run(*w, sb, 0.6);
  const double top = w->pose(box).position.z() + 0.05;
  EXPECT_GT(r.lowest, 0.1 - 1e-3);
  EXPECT_NEAR(r.final.z_min, top, 1e-3);
  EXPECT_LT(r.final.com_velocity.norm(), 0.01);
  EXPECT_GT(r.j_min, 0.5);
  EXPECT_NEAR(w->pose(box).position.z(), 0.05, 1e-3);  // the box carries the block on the ground
}

// Soft-soft contact: a block dropped from 1 cm onto a second block standing on the ground stays on top of
// it. Bullet's deformable world collides every pair of soft bodies and ignores their groups; the engine
// applies the group/mask filter and exclude_collision to soft-soft pairs itself, and then the upper block
// falls through the lower one to the ground. Soft-soft contact is node-face with a margin of twice the
// collision margin (1 mm), resolved by impulses after the solve; the tolerance on the overlap of the two
// bodies (upper's lowest node below lower's highest) is 2 mm, measured 1.2 mm at the impact.
// Reference: static equilibrium of a body on a soft support (mode 0: at the end the upper block's lowest node
// on the lower block's top within 3 mm); modes 1 and 2 (filtered) check the engine's filter through the same
// drop: the block ends on the ground (within 5 mm, never more than 1 mm below it).
TEST(SoftContact, SoftBodiesRestOnEachOtherUnlessFiltered) {
  for (int mode = 0; mode < 3; ++mode) {
    SCOPED_TRACE(mode);
    auto w = make_world(soft_settings());
    w->add_ground();
    Block lower = drop_block("lower", Vec3(-kSide / 2, -kSide / 2, 0.0));
    Block upper = drop_block("upper", Vec3(-kSide / 2 + 0.005, -kSide / 2, kSide + 0.01));
    if (mode == 1) {
      lower.desc.filter = {1, ~2u};
      upper.desc.filter = {2, ~2u};
    }
    const SoftBodyId l = w->add_soft_body(lower.desc);
    const SoftBodyId u = w->add_soft_body(upper.desc);
    if (mode == 2) w->exclude_collision(u, l);
    double overlap = -1, lowest = 1, j_min = 1;
    while (w->time() < 0.25) {
      w->step();
      const Extent eu = extent(*w, u), el = extent(*w, l);
      overlap = std::max(overlap, el.z_max - eu.z_min);
      lowest = std::min(lowest, eu.z_min);
      j_min = std::min({j_min, w->soft_min_volume_ratio(u), w->soft_min_volume_ratio(l)});
    }
    if (mode == 0) {
      EXPECT_LT(overlap, 2e-3);
      EXPECT_NEAR(extent(*w, u).z_min, extent(*w, l).z_max, 3e-3);
    } else {
      EXPECT_GT(lowest, -1e-3);
      EXPECT_LT(extent(*w, u).z_min, 5e-3);  // on the ground, inside the lower block
    }
    EXPECT_GT(j_min, 0.5);
  }
}

}  // namespace
}  // namespace ped::engine::test
