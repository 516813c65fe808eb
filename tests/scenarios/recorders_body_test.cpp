// The body's kinematic recorders (scenarios/recorders_body.cpp) on a real Sim, without files: landmarks in W and in
// the vehicle frame, joint coordinates and included angles, the whole-body COM and the kinematic snapshots, each
// against a computation of the test's own from the world (engine body poses, joint centres, body masses).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "bodies/assemble.h"
#include "bodies/measure.h"
#include "engine/core/units.h"
#include "scenarios/recorders.h"
#include "tests/scenarios/sim_fixture.h"

using namespace ped::scenarios;
using test::kRigidOde;
using test::sample;
namespace bd = ped::bodies;
namespace en = ped::engine;
namespace units = ped::units;

namespace {



std::size_t column(const Recorder& rec, const std::string& name) {
  const auto c = rec.columns();
  const auto it = std::find(c.begin(), c.end(), name);
  EXPECT_NE(it, c.end()) << name;
  return static_cast<std::size_t>(it - c.begin());
}

/// A joint centre from the engine: the child's (or the parent's) body pose applied to the joint centre in that
/// segment's frame (engine body frames are the segment axes with the origin at the segment COM). The two differ by
/// the joint's translations (the knee's on bullet).
en::Vec3 joint_centre_W(const Sim& s, const std::string& joint, bool child = true) {
  const auto& j = s.body.model.joint(joint);
  const int g = child ? j.child : j.parent;
  const auto& seg = s.body.model.segments[static_cast<std::size_t>(g)];
  return s.world->pose(s.body.bodies[static_cast<std::size_t>(g)]).transform((child ? j.in_child : j.in_parent) - seg.com);
}

double angle_deg(const en::Vec3& a, const en::Vec3& b) {
  return units::to_deg(std::atan2(a.cross(b).norm(), a.dot(b)));
}

}  // namespace

TEST(LandmarkRecorder, WorldAndVehicleFrameColumnsAreTheLandmarksOfTheSegmentPoses) {
  auto sim = test::sim("tb024/fcr-40kmh.yaml", kRigidOde);
  ASSERT_FALSE(sim->vehicle->vehicle->model().dynamics.has_value());
  auto rec = landmark_recorder(*sim);
  const auto& m = sim->body.model;
  const std::size_t L = m.landmarks.size();
  ASSERT_GT(L, 8u);
  EXPECT_EQ(rec->file(), "trajectories.csv");
  std::vector<std::string> expect;
  for (const char* frame : {"_", "_veh_"})
    for (const auto& l : m.landmarks)
      for (const char* ax : {"x", "y", "z"}) expect.push_back(l.name + frame + ax + "_m");
  EXPECT_EQ(rec->columns(), expect);

  std::vector<double> t, hc_xv, hc_zv;
  for (int n = 0; n <= 30; ++n) {
    if (n > 0) test::step(*sim);
    if (n % 10 != 0) continue;
    const auto row = sample(*rec, *sim);
    ASSERT_EQ(row.size(), 6 * L);
    const auto poses = bd::segment_poses(*sim->world, sim->body);
    // The vehicle frame at t: the fcr is kinematic, its body's pose is the frame V (vehicles/vehicle.h).
    const en::Pose X_VW = sim->world->pose(sim->vehicle->vehicle->body()).inverse();
    for (std::size_t i = 0; i < L; ++i) {
      const std::string& name = m.landmarks[i].name;
      const en::Vec3 p = bd::landmark_position(m, poses, name);
      // The same point through the engine body's pose (origin at the COM) instead of the segment pose.
      EXPECT_LT((p - bd::landmark(*sim->world, sim->body, name)).norm(), 1e-12) << name;
      const en::Vec3 pv = X_VW.transform(p);
      for (int k = 0; k < 3; ++k) {
        EXPECT_DOUBLE_EQ(row[3 * i + k], p[k]) << name << " " << k;
        EXPECT_NEAR(row[3 * L + 3 * i + k], pv[k], 1e-9) << name << " veh " << k;
      }
      if (name == "HC") {
        t.push_back(sim->world->time());
        hc_xv.push_back(row[3 * L + 3 * i]);
        hc_zv.push_back(row[3 * L + 3 * i + 2]);
      }
    }
  }
  ASSERT_EQ(t.size(), 4u);
  // The vehicle moves along -x_V at its speed, the head hardly moves in 3 ms: the head's x_V grows by v * t.
  const double v = sim->vehicle->speed_mps;
  for (std::size_t k = 1; k < t.size(); ++k) EXPECT_NEAR(hc_xv[k] - hc_xv[0], v * t[k], 1e-4) << t[k];

  RunResult r;
  rec->finish(*sim, r);
  for (const char* l : {"HC", "C7", "T12", "AC_R", "AC_L", "KR", "KL", "AR", "AL"}) {
    ASSERT_TRUE(r.traces.series.count(std::string(l) + "_x")) << l;
    EXPECT_EQ(r.traces.series.at(std::string(l) + "_x").size(), 4u) << l;
    EXPECT_EQ(r.traces.series.at(std::string(l) + "_z").size(), 4u) << l;
  }
  EXPECT_EQ(r.traces.series.size(), 18u);  // only the report's and the paper's (Figure 12) landmarks
  EXPECT_EQ(r.traces.series.at("HC_x"), hc_xv);  // in the vehicle frame
  EXPECT_EQ(r.traces.series.at("HC_z"), hc_zv);
}

TEST(LandmarkRecorder, WithoutAVehicleOnlyWorldColumnsAndTracesInTheYZPlane) {
  auto sim = test::sim("standing.yaml", kRigidOde);
  auto rec = landmark_recorder(*sim);
  const auto& m = sim->body.model;
  const auto cols = rec->columns();
  ASSERT_EQ(cols.size(), 3 * m.landmarks.size());
  for (const auto& c : cols) EXPECT_EQ(c.find("_veh_"), std::string::npos) << c;
  EXPECT_EQ(cols[0], m.landmarks[0].name + "_x_m");
  std::vector<double> hc_y, hc_z;
  for (int n = 0; n < 3; ++n) {
    if (n > 0)
      for (int i = 0; i < 10; ++i) test::step(*sim);
    const auto row = sample(*rec, *sim);
    const en::Vec3 hc = bd::landmark(*sim->world, sim->body, "HC");
    const std::size_t i = static_cast<std::size_t>(m.landmark_index("HC"));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(row[3 * i + k], hc[k], 1e-12);
    hc_y.push_back(row[3 * i + 1]);
    hc_z.push_back(row[3 * i + 2]);
  }
  RunResult r;
  rec->finish(*sim, r);
  EXPECT_EQ(r.traces.series.at("HC_x"), hc_y);  // the y-z plane without a vehicle
  EXPECT_EQ(r.traces.series.at("HC_z"), hc_z);
}

class JointRecorder : public ::testing::TestWithParam<const char*> {};

// Both engines: on ode the knee's translations are locked (they read 0), on bullet they move.
TEST_P(JointRecorder, ColumnsCarryTheirUnitsAndValuesAreTheJointStateInDegrees) {
  auto sim = test::sim("tb024/fcr-40kmh.yaml", {"body.soft_muscles=false", std::string("simulation.backend=") + GetParam()});
  auto rec = joint_recorder(*sim);
  const auto& m = sim->body.model;
  EXPECT_EQ(rec->file(), "joints.csv");
  const auto names = m.coordinate_names();
  const auto cols = rec->columns();
  ASSERT_EQ(cols.size(), names.size() + 4);
  int translations = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto [j, k] = m.coordinate(names[i]);
    const bool tr = m.joints[static_cast<std::size_t>(j)].coords[static_cast<std::size_t>(k)].translation;
    translations += tr;
    EXPECT_EQ(cols[i], names[i] + (tr ? "_m" : "_deg"));
  }
  EXPECT_GT(translations, 0);  // the knee's shear and axial play
  for (const char* c : {"knee_r_flexion_deg", "knee_r_varus_deg", "knee_r_shear_ap_m", "knee_r_shear_ml_m", "hip_l_flexion_deg"})
    EXPECT_NE(std::find(cols.begin(), cols.end(), c), cols.end()) << c;
  const std::vector<std::string> tail(cols.end() - 4, cols.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"knee_r_included_deg", "hip_r_included_deg", "knee_l_included_deg",
                                            "hip_l_included_deg"}));

  const std::size_t varus = column(*rec, "knee_r_varus_deg"), sap = column(*rec, "knee_r_shear_ap_m"),
                    sml = column(*rec, "knee_r_shear_ml_m"), flex = column(*rec, "knee_r_flexion_deg");
  double varus_max = 0.0, shear_max = 0.0;
  std::vector<double> flexion;
  // 7 ms: the bumper reaches the struck leg at about 5 ms.
  for (int n = 0; n <= 70; ++n) {
    if (n > 0) test::step(*sim);
    if (n % 5 != 0) continue;
    const auto row = sample(*rec, *sim);
    const auto js = bd::joint_state(*sim->world, sim->body);
    const auto poses = bd::segment_poses(*sim->world, sim->body);
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto [j, k] = m.coordinate(names[i]);
      const auto& joint = m.joints[static_cast<std::size_t>(j)];
      const bool tr = joint.coords[static_cast<std::size_t>(k)].translation;
      const double q = js.value(m, names[i]);
      EXPECT_DOUBLE_EQ(row[i], tr ? q : units::to_deg(q)) << names[i];
      // The model's own convention from the two segment poses (measure.h), not the engine's joint angles.
      const double q_poses = bd::joint_coordinates(joint, poses[static_cast<std::size_t>(joint.parent)],
                                                   poses[static_cast<std::size_t>(joint.child)])[static_cast<std::size_t>(k)];
      EXPECT_NEAR(row[i], tr ? q_poses : units::to_deg(q_poses), tr ? 1e-6 : 1e-4) << names[i] << " at " << sim->world->time();
    }
    for (char sd : {'r', 'l'}) {
      const std::string s(1, sd);
      // The knee angle at the shank's knee centre between the hip (femur side) and the ankle (shank side); the hip
      // angle between the pelvis' z axis and the femur's knee centre (measure.h).
      const en::Vec3 H = joint_centre_W(*sim, "hip_" + s), K = joint_centre_W(*sim, "knee_" + s),
                     A = joint_centre_W(*sim, "ankle_" + s, false), K_femur = joint_centre_W(*sim, "knee_" + s, false);
      const en::Vec3 up = sim->world->pose(sim->body.bodies[static_cast<std::size_t>(m.root)]).rotate(en::Vec3::UnitZ());
      const std::size_t base = names.size() + (sd == 'r' ? 0 : 2);
      EXPECT_NEAR(row[base], angle_deg(H - K, A - K), 1e-3) << s;
      EXPECT_NEAR(row[base + 1], angle_deg(up, K_femur - H), 1e-3) << s;
    }
    varus_max = std::max(varus_max, std::abs(row[varus]));
    shear_max = std::max({shear_max, std::abs(row[sap]), std::abs(row[sml])});
    flexion.push_back(row[flex]);
  }
  EXPECT_GT(varus_max, 0.0);
  if (std::string(GetParam()) == "bullet") {
    EXPECT_GT(shear_max, 0.0);
  } else {
    EXPECT_LT(shear_max, 1e-6);  // locked: only the engine's drift
  }

  RunResult r;
  rec->finish(*sim, r);
  ASSERT_TRUE(r.bones.knee_bending_max_deg.has_value());
  EXPECT_EQ(*r.bones.knee_bending_max_deg, varus_max);
  ASSERT_TRUE(r.bones.knee_shear_max_m.has_value());
  EXPECT_EQ(*r.bones.knee_shear_max_m, shear_max);
  EXPECT_EQ(r.traces.series.size(), names.size());  // one trace per coordinate, by its name, as written
  EXPECT_EQ(r.traces.series.at("knee_r_flexion"), flexion);
}

INSTANTIATE_TEST_SUITE_P(Engines, JointRecorder, ::testing::Values("ode", "bullet"));

// Steps at an engine hard limit: every joint is keyed (0 included); a coordinate counts when it is within 0.25 deg
// (0.25 mm) of its range after the step, the locked knee translations on ode never. The struck knee's flexion range
// is moved (in the model the recorder reads, not in the engine) to 0.2 deg above its starting value, so that the
// knee is at the limit for a counted number of steps.
TEST(JointLimitRecorder, CountsTheStepsWithinTheToleranceOfAHardLimitPerJoint) {
  auto sim = test::sim("tb024/fcr-40kmh.yaml", kRigidOde);
  auto& m = sim->body.model;
  const auto [kj, kc] = m.coordinate("knee_r_flexion");
  auto& knee = m.joints[static_cast<std::size_t>(kj)].coords[static_cast<std::size_t>(kc)];
  knee.hi = bd::joint_state(*sim->world, sim->body).value(m, "knee_r_flexion") + 0.2 * units::deg;
  auto rec = joint_limit_recorder(*sim);
  EXPECT_TRUE(rec->columns().empty());  // summary.json only
  std::map<std::string, std::int64_t> want;
  std::map<std::string, std::vector<double>> times;
  for (const auto& j : m.joints) want[j.name] = 0;
  for (int n = 1; n <= 40; ++n) {
    test::step(*sim);
    rec->on_step(*sim);
    const auto js = bd::joint_state(*sim->world, sim->body);
    for (std::size_t j = 0; j < m.joints.size(); ++j) {
      bool at = false;
      for (std::size_t k = 0; k < m.joints[j].coords.size(); ++k) {
        const auto& c = m.joints[j].coords[k];
        if (c.translation && sim->body.translations_locked) continue;
        const double tol = c.translation ? 0.25e-3 : 0.25 * units::deg, q = js.q[j][k];
        at = at || q >= c.hi - tol || q <= c.lo + tol;
      }
      if (at) ++want[m.joints[j].name], times[m.joints[j].name].push_back(sim->world->time());
    }
  }
  RunResult r;
  rec->finish(*sim, r);
  EXPECT_EQ(r.joint_limits.steps, want);
  EXPECT_GT(want["knee_r"], 0);
  EXPECT_EQ(r.joint_limits.times_s, times);
  EXPECT_DOUBLE_EQ(r.joint_limits.tolerance_rad, 0.25 * units::deg);
  EXPECT_DOUBLE_EQ(r.joint_limits.tolerance_m, 0.25e-3);
}

TEST(ComRecorder, IsTheMassWeightedMeanOfTheBodies) {
  auto sim = test::sim("standing.yaml", kRigidOde);
  auto rec = com_recorder(*sim);
  EXPECT_EQ(rec->file(), "timeseries.csv");
  EXPECT_EQ(rec->columns(), (std::vector<std::string>{"com_x_m", "com_y_m", "com_z_m"}));
  double z0 = 0.0;
  for (int n = 0; n < 3; ++n) {
    if (n > 0)
      for (int i = 0; i < 20; ++i) test::step(*sim);
    const auto row = sample(*rec, *sim);
    // The engine's body masses and COM positions (body frame origin = COM).
    en::Vec3 mx = en::Vec3::Zero();
    double mt = 0.0;
    for (auto b : sim->body.bodies) {
      const double mb = sim->world->body_desc(b).mass;
      mx += mb * sim->world->pose(b).position;
      mt += mb;
    }
    EXPECT_NEAR(mt, sim->body.model.total_mass(), 1e-9);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(row[static_cast<std::size_t>(k)], mx[k] / mt, 1e-12) << k;
    if (n == 0) z0 = row[2];
  }
  EXPECT_GT(z0, 0.8);  // a standing adult's COM is about 1 m up
  EXPECT_LT(z0, 1.2);
}

TEST(ComRecorder, WithSoftLegsTheNodesCount) {
  auto sim = test::sim("paper-fcr-20kmh.yaml", {});  // soft leg muscles (Bullet)
  ASSERT_FALSE(sim->soft.ids.empty());
  auto rec = com_recorder(*sim);
  for (int n = 0; n < 2; ++n) {
    if (n > 0)
      for (int i = 0; i < 3; ++i) test::step(*sim);
    const auto row = sample(*rec, *sim);
    en::Vec3 mx = en::Vec3::Zero();
    double mt = 0.0;
    for (auto b : sim->body.bodies) {
      mx += sim->world->body_desc(b).mass * sim->world->pose(b).position;
      mt += sim->world->body_desc(b).mass;
    }
    double m_soft = 0.0;
    for (auto id : sim->soft.ids) {
      const auto x = sim->world->node_positions(id);
      const auto& nm = sim->world->soft_body_desc(id).node_mass;
      for (std::size_t i = 0; i < x.size(); ++i) mx += nm[i] * x[i], m_soft += nm[i];
    }
    EXPECT_NEAR(m_soft, sim->soft_mass_kg(), 1e-6 * m_soft);
    EXPECT_NEAR(mt + m_soft, sim->body_mass_kg(), 1e-6 * mt);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(row[static_cast<std::size_t>(k)], mx[k] / (mt + m_soft), 1e-12) << k;
    // Not the bones' COM alone: the legs' muscle mass lowers it.
    EXPECT_LT(row[2], bd::body_com(*sim->world, sim->body).z() - 1e-3);
  }
}

TEST(SnapshotRecorder, TakesTheSampleNearestEachTimeAsSegmentAxesSeparatedByNaN) {
  auto sim = test::sim("standing.yaml", kRigidOde);  // 1 kHz output: a sample every 10 steps
  ASSERT_EQ(sim->sample_every(), 10);
  // 0 and 1e-5 s are nearest the same sample (one snapshot), 1.2 ms is nearest the 1 ms sample, 9 ms is never reached.
  auto rec = snapshot_recorder(*sim, {0.0, 1e-5, 0.0012, 0.009});
  EXPECT_TRUE(rec->file().empty());
  EXPECT_TRUE(rec->columns().empty());
  std::map<double, std::vector<bd::Pose>> poses_at;
  for (int n = 0; n <= 30; ++n) {
    if (n > 0) test::step(*sim);
    if (n % 10 != 0) continue;
    EXPECT_TRUE(sample(*rec, *sim).empty());
    poses_at[sim->world->time()] = bd::segment_poses(*sim->world, sim->body);
  }
  RunResult r;
  rec->finish(*sim, r);
  ASSERT_EQ(r.traces.snapshots.size(), 2u);
  EXPECT_EQ(r.traces.snapshots[0].t_s, 0.0);
  EXPECT_NEAR(r.traces.snapshots[1].t_s, 0.001, 1e-12);
  const auto& m = sim->body.model;
  for (const auto& s : r.traces.snapshots) {
    const auto& poses = poses_at.at(s.t_s);
    ASSERT_EQ(s.x_m.size(), s.z_m.size());
    std::size_t i = 0, pieces = 0;
    for (std::size_t g = 0; g < m.segments.size(); ++g) {
      const auto& seg = m.segments[g];
      if ((seg.axis_to - seg.axis_from).norm() < 1e-6) continue;
      ASSERT_LE(i + 3, s.x_m.size());
      const en::Vec3 a = poses[g].apply(seg.axis_from), b = poses[g].apply(seg.axis_to);
      EXPECT_DOUBLE_EQ(s.x_m[i], a.y()) << seg.name;  // y-z plane without a vehicle
      EXPECT_DOUBLE_EQ(s.z_m[i], a.z()) << seg.name;
      EXPECT_DOUBLE_EQ(s.x_m[i + 1], b.y()) << seg.name;
      EXPECT_DOUBLE_EQ(s.z_m[i + 1], b.z()) << seg.name;
      EXPECT_TRUE(std::isnan(s.x_m[i + 2]) && std::isnan(s.z_m[i + 2])) << seg.name;
      i += 3;
      ++pieces;
    }
    EXPECT_EQ(i, s.x_m.size());
    EXPECT_GT(pieces, 10u);
  }
}

TEST(SnapshotRecorder, WithAVehicleThePiecesAreInItsXZPlane) {
  auto sim = test::sim("tb024/fcr-40kmh.yaml", kRigidOde);
  auto rec = snapshot_recorder(*sim, {0.0});
  sample(*rec, *sim);
  const auto poses = bd::segment_poses(*sim->world, sim->body);
  const en::Pose X_VW = sim->vehicle->vehicle->frame().inverse();
  test::step(*sim);
  sample(*rec, *sim);  // 0.1 ms: half an output period (10 kHz) from 0 is 0.05 ms, not taken
  RunResult r;
  rec->finish(*sim, r);
  ASSERT_EQ(r.traces.snapshots.size(), 1u);
  const auto& s = r.traces.snapshots[0];
  EXPECT_EQ(s.t_s, 0.0);
  const auto& m = sim->body.model;
  std::size_t i = 0;
  for (std::size_t g = 0; g < m.segments.size(); ++g) {
    const auto& seg = m.segments[g];
    if ((seg.axis_to - seg.axis_from).norm() < 1e-6) continue;
    const en::Vec3 a = X_VW.transform(poses[g].apply(seg.axis_from));
    EXPECT_NEAR(s.x_m[i], a.x(), 1e-12) << seg.name;
    EXPECT_NEAR(s.z_m[i], a.z(), 1e-12) << seg.name;
    EXPECT_TRUE(std::isnan(s.x_m[i + 2]));
    i += 3;
  }
  EXPECT_EQ(i, s.x_m.size());
}

// The struck patella's displacement on the femur and its ligament's strain, against the same quantities computed
// from the engine's body poses (body frames at the segment COMs: a constant offset from the segment frames, which
// cancels in the displacement) over a rigid gait swing, where the knee extends by 50 deg.
TEST(PatellaRecorder, DisplacementOnTheFemurAndLigamentStrainOverTheSteps) {
  auto sim = test::sim("gait-swing.yaml", {"simulation.backend=ode", "body.soft_muscles=false"});
  const auto& m = sim->body.model;
  const int patella = m.segment_index("patella_r");
  ASSERT_GE(patella, 0);
  int femur = -1;
  for (const auto& j : m.joints)
    if (j.child == patella) femur = j.parent;
  ASSERT_GE(femur, 0);
  const auto body = [&](int seg) { return sim->body.bodies[static_cast<std::size_t>(seg)]; };
  const auto on_femur = [&] {
    return sim->world->pose(body(femur)).inverse().transform(sim->world->pose(body(patella)).position);
  };
  const ped::bodies::LinkSpring* lig = nullptr;
  for (const auto& l : m.links)
    if (l.name == "patellar_ligament_r") lig = &l;
  ASSERT_NE(lig, nullptr);
  auto rec = patella_recorder(*sim);
  const en::Vec3 p0 = on_femur();
  double disp = 0.0, strain = -1.0;
  for (int i = 0; i < 600; ++i) {
    test::step(*sim);
    rec->on_step(*sim);
    disp = std::max(disp, (on_femur() - p0).norm());
    const auto poses = ped::bodies::segment_poses(*sim->world, sim->body);
    const double len = (poses[static_cast<std::size_t>(lig->a)].apply(lig->on_a) -
                        poses[static_cast<std::size_t>(lig->b)].apply(lig->on_b)).norm();
    strain = std::max(strain, (len - lig->rest_length) / lig->rest_length);
  }
  RunResult r;
  rec->finish(*sim, r);
  ASSERT_TRUE(r.bones.patella_displacement_max_m.has_value());
  ASSERT_TRUE(r.bones.patellar_ligament_strain_max.has_value());
  EXPECT_NEAR(*r.bones.patella_displacement_max_m, disp, 1e-9);
  EXPECT_GT(disp, 0.005) << "the patella turns about the condyle axis as the knee extends";
  EXPECT_NEAR(*r.bones.patellar_ligament_strain_max, strain, 1e-12);
  EXPECT_TRUE(rec->file().empty()) << "no columns: traces of the result only";
}
