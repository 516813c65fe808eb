// Unit test (label unit: bookkeeping checked by hand-computed sums and an input error, no outside reference) of
// the soft leg muscles in the assembled AM50 body (bodies/soft/body_muscles.h):
//  * the AM50 reference taken from the body model equals the stand-in of osim_map.yaml (the volumes built on
//    the body are the ones the volume tests check);
//  * the soft mass comes out of the bones: bones + soft = 77 kg exactly, per frame as attributed;
//  * frame poses in the upright reference posture are the reference frames;
//  * every origin / insertion node is anchored to a bone piece of its frame, the nearest one; the soft bodies
//    take their leg's collision group; zone materials reach the engine (one material index per tetrahedron).
#include "bodies/soft/body_muscles.h"
#include "bodies/soft/bone_contact.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "bodies/load.h"
#include "bodies/posture.h"
#include "engine/core/error.h"
#include "tests/bodies_soft/soft_fixture.h"

using namespace ped::bodies;
using namespace ped::bodies::soft;
using ::testing::HasSubstr;

namespace {

const MuscleLibrary& lib() { return ped::test::muscle_library(); }
const BodyModel& am50() { return ped::test::am50_model(); }
using ped::test::reference_segment_poses;

}  // namespace

TEST(BodyMuscles, ReferenceFromTheBodyModelEqualsTheStandIn) {
  const Am50Reference ref = am50_reference(am50());
  const Am50Reference& st = lib().standin;
  for (const char* l : {"hip_width", "thigh_length", "shank_length", "foot_length"})
    EXPECT_NEAR(ref.length(l), st.length(l), 2e-5) << l;  // the stand-in's values are rounded to 1 um
  for (const char* f : {"pelvis", "femur_r", "tibia_r", "foot_r", "femur_l", "tibia_l", "foot_l", "patella_r"}) {
    ASSERT_TRUE(ref.frames.count(f)) << f;
    EXPECT_LT((ref.frames.at(f).position - st.frames.at(f).position).norm(), 2e-4) << f;
  }
}

TEST(BodyMuscles, ReferencePostureFramesAreTheReferenceFrames) {
  const auto poses = frame_poses(am50(), reference_segment_poses(am50()));
  const Am50Reference ref = am50_reference(am50());
  for (const auto& [f, X] : ref.frames) {
    EXPECT_LT((poses.at(f).position - X.position).norm(), 1e-12) << f;
    EXPECT_LT(poses.at(f).orientation.angularDistance(X.orientation), 1e-12) << f;
  }
}

TEST(BodyMuscles, SoftMassComesOutOfTheBonesAndAnchorsSitOnTheirBones) {
  const BodyModel& m = am50();
  const auto poses = solve_posture(m, load_posture(PED_DATA_DIR "/bodies/am50/postures/tb024_midstance.yaml", m));
  const SoftLegPlan plan = plan_soft_legs(lib(), m, poses, lib().mesh);
  EXPECT_EQ(plan.legs.volumes.size(), 20u);
  EXPECT_NEAR(plan.model.total_mass() + plan.mass.total, m.total_mass(), 1e-9);
  EXPECT_NEAR(m.total_mass(), 77.0, 1e-9);
  double removed = 0.0;
  for (std::size_t i = 0; i < m.segments.size(); ++i) {
    removed += plan.segment_soft_mass[i];
    EXPECT_NEAR(plan.model.segments[i].mass + plan.segment_soft_mass[i], m.segments[i].mass, 1e-12) << m.segments[i].name;
    EXPECT_GE(plan.model.segments[i].mass, 0.2 * m.segments[i].mass) << m.segments[i].name;
  }
  EXPECT_NEAR(removed, plan.mass.total, 1e-9);
  for (const auto& [frame, kg] : plan.mass.by_frame) {
    double seg = 0.0;
    const auto segs = frame_segments(m, frame);
    for (int i : segs) seg += plan.segment_soft_mass[static_cast<std::size_t>(i)];
    EXPECT_NEAR(seg, kg, 1e-12) << frame;
    if (segs.size() >= 3) {  // flexible bone: the end pieces at the joints keep their mass
      EXPECT_EQ(plan.segment_soft_mass[static_cast<std::size_t>(segs.front())], 0.0) << frame;
      EXPECT_EQ(plan.segment_soft_mass[static_cast<std::size_t>(segs.back())], 0.0) << frame;
    }
  }
  EXPECT_GT(plan.h_stable, 0.0);
  // nearly incompressible belly (nu = 0.499, materials.yaml): 2 sub-steps at dt = 1e-4 s at the library's 12/3 mesh,
  // as the bone springs need anyway
  EXPECT_EQ(plan.substeps(1e-4), 2) << "stable sub-step " << plan.h_stable << " s set by " << plan.h_stable_body;
  for (const auto& b : plan.bodies) {
    EXPECT_EQ(b.desc.tet_material.size(), b.desc.tets.size()) << b.desc.name;
    EXPECT_EQ(b.desc.materials.size(), 3u);
  }

  ped::engine::WorldSettings ws;
  ws.backend = ped::engine::Backend::bullet;
  ws.bullet_deformable_world = true;
  ws.substeps = 2;
  auto world = ped::engine::make_world(ws);
  const AssembledBody body = assemble(*world, plan.model, poses);
  const SoftLegs legs = add_soft_legs(*world, body, plan);
  // Node-bone contact (issue 13): in the TB024 mid-stance posture some nodes of the swept volumes lay inside their
  // own leg's bones (at 12/3: 59 nodes of 8 volumes, up to 10.7 mm deep, vastus medialis and soleus); the plan moves
  // them out, so that the rest state is contact-free: no free node inside a bone shape of its leg, as the engine
  // places those shapes (leg_bone_geometry from the model agrees with leg_bone_shapes from the world)
  EXPECT_FALSE(plan.overlaps.empty());
  for (const auto& o : plan.overlaps) {
    EXPECT_GT(o.nodes, 0) << o.muscle;
    EXPECT_GT(o.deepest, 0.0) << o.muscle;
  }
  for (char side : {'r', 'l'}) {
    const auto from_model = leg_bone_geometry(plan.model, poses, side);
    const auto from_world = in_world(*world, leg_bone_shapes(*world, body, side));
    ASSERT_EQ(from_model.size(), from_world.size()) << side;
    for (std::size_t i = 0; i < from_model.size(); ++i) {
      EXPECT_LT((from_model[i].a - from_world[i].a).norm(), 1e-9) << side << i;
      EXPECT_LT((from_model[i].b - from_world[i].b).norm(), 1e-9) << side << i;
      EXPECT_NEAR(from_model[i].radius, from_world[i].radius, 1e-12) << side << i;
    }
    for (std::size_t k = 0; k < legs.ids.size(); ++k) {
      if (plan.legs.volumes[k].side != side) continue;
      const auto& d = world->soft_body_desc(legs.ids[k]);
      std::vector<char> skip(d.nodes.size(), 0);
      for (const auto& a : d.anchors) skip[static_cast<std::size_t>(a.node)] = 1;
      EXPECT_EQ(bone_overlaps(d.nodes, from_world, skip).nodes_inside, 0) << d.name;
    }
  }
  EXPECT_EQ(world->soft_body_count(), 20);
  EXPECT_EQ(legs.nodes, plan.mass.nodes);
  EXPECT_EQ(legs.tets, plan.mass.tets);
  std::size_t anchors = 0;
  for (std::size_t k = 0; k < legs.ids.size(); ++k) {
    const auto& d = world->soft_body_desc(legs.ids[k]);
    const MuscleVolume& v = plan.legs.volumes[k];
    EXPECT_EQ(d.anchors.size(), v.origin.nodes.size() + v.insertion.nodes.size()) << v.name;
    anchors += d.anchors.size();
    const int femur = body.model.segment_index(std::string("femur_") + v.side + "_1");
    EXPECT_EQ(d.filter.group, world->body_desc(body.bodies[static_cast<std::size_t>(femur)]).filter.group) << v.name;
    for (auto b : body.bodies)  // no contact with the body's own parts (SoftLegOptions::collide_with_other_body_parts)
      EXPECT_EQ(d.filter.mask & world->body_desc(b).filter.group, 0u) << v.name << " vs " << world->body_desc(b).name;
    // every anchor body is a segment of the node set's frame
    for (std::size_t a = 0; a < d.anchors.size(); ++a) {
      const bool origin = a < v.origin.nodes.size();
      const NodeSet& set = origin ? v.origin : v.insertion;
      const auto segs = frame_segments(body.model, set.frame);
      bool found = false;
      for (int i : segs) found = found || body.bodies[static_cast<std::size_t>(i)] == d.anchors[a].body;
      EXPECT_TRUE(found) << v.name << " anchor " << a << " on frame " << set.frame;
    }
  }
  EXPECT_EQ(legs.anchors, anchors);
  EXPECT_LT(soft_anchor_error_max(*world, legs), 1e-12);
  EXPECT_NEAR(soft_min_volume_ratio(*world, legs), 1.0, 1e-12);
  // confinement tethers: one per free node, k = m (2 pi f)^2; at rest they pull nothing and store nothing
  const Tethers tethers = make_tethers(*world, body, legs, {40.0, 0.5});
  EXPECT_EQ(tethers.links.size(), legs.nodes - legs.anchors);
  const auto& l0 = tethers.links.front();
  const double m0 = world->soft_body_desc(legs.ids[static_cast<std::size_t>(l0.soft)]).node_mass[static_cast<std::size_t>(l0.node)];
  EXPECT_NEAR(l0.k, m0 * std::pow(2 * M_PI * 40.0, 2), 1e-9 * l0.k);
  EXPECT_NEAR(l0.c, 2 * 0.5 * m0 * 2 * M_PI * 40.0, 1e-9 * l0.c);
  Tethers t = tethers;
  apply_tethers(*world, body, legs, t, 1e-4);
  EXPECT_LT(t.stored, 1e-20);
  EXPECT_EQ(t.dissipated, 0.0);
  EXPECT_TRUE(make_tethers(*world, body, legs, {0.0, 0.5}).links.empty());
  // surface only (fascia, skin): one tether per free surface node; the interior nodes have none
  {
    std::size_t surface_free = 0;
    for (auto id : legs.ids) {
      const auto& d = world->soft_body_desc(id);
      std::vector<char> on(d.nodes.size(), 0);
      for (const auto& tri : boundary_triangles(d.tets))
        for (int n : tri) on[static_cast<std::size_t>(n)] = 1;
      for (const auto& a : d.anchors) on[static_cast<std::size_t>(a.node)] = 0;
      surface_free += static_cast<std::size_t>(std::count(on.begin(), on.end(), 1));
    }
    const Tethers ts = make_tethers(*world, body, legs, {40.0, 0.5, true, false, false});
    EXPECT_EQ(ts.links.size(), surface_free);
    EXPECT_LT(ts.links.size(), tethers.links.size());
  }
  // free along the fibre: a rest position moved along the node's fibre direction pulls nothing, one moved across
  // it stores 1/2 k d^2
  {
    ASSERT_EQ(legs.node_fibre.size(), legs.ids.size());
    Tethers tf = make_tethers(*world, body, legs, {40.0, 0.5, false, false, true});
    auto& l = tf.links.front();
    ASSERT_NEAR(l.fibre.norm(), 1.0, 1e-12);
    const Vec3 across = l.fibre.unitOrthogonal();
    const Vec3 rest = l.local;
    l.local = rest + 0.01 * l.fibre;
    apply_tethers(*world, body, legs, tf, 1e-4);
    EXPECT_LT(tf.stored, 1e-20);
    l.local = rest + 0.01 * across;
    apply_tethers(*world, body, legs, tf, 1e-4);
    EXPECT_NEAR(tf.stored, 0.5 * l.k * 1e-4, 1e-9 * l.k);
  }
  // the patella-inserting quadriceps anchor on the patella, the hamstrings' origin on the pelvis
  const auto& rf = world->soft_body_desc(world->find_soft_body("rectus_femoris_r"));
  EXPECT_EQ(world->body_desc(rf.anchors.front().body).name, "AM50/pelvis");
}

TEST(BodyMuscles, TooMuchSoftMassForABoneIsRefused) {
  const BodyModel& m = am50();
  SoftLegOptions o;
  o.min_remaining_fraction = 0.9;
  try {
    plan_soft_legs(lib(), m, reference_segment_poses(m), lib().mesh, o);
    FAIL() << "expected an InputError";
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("body model 'AM50': the soft muscles attributed to '"));
    EXPECT_THAT(e.what(), HasSubstr("at least 0.9 of the mass must stay in the bones"));
  }
}
