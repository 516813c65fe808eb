// Validation (issue 12): "Moment arms of knee and ankle muscles against the Rajagopal model's over the joint range,
// with a tolerance you justify."
//
// What is compared. The 1D muscles of bodies/lines/muscle_lines.h (plan_muscle_lines: the Rajagopal 2016 paths
// mapped onto the AM50 frames, bodies/paths/muscle_path.h) against the same muscles in the Rajagopal 2016 OpenSim
// model (data/bodies/am50/muscles/Rajagopal2016.osim, posed by paths::body_poses). The plan is made once at the
// upright posture (as a run makes it at t = 0) and its segment points and cylinders are posed with
// bodies::solve_posture at each angle, the patella's hinge set to the knee flexion (patella, ligament and tibia turn
// together about the knee axis: the patellar ligament at its rest length, as the stiff ligament holds it). Rajagopal is posed with knee_angle_r, knee_angle_r_beta = knee_angle_r (its
// CoordinateCouplerConstraint patellofemoral_knee_angle_r_con, LinearFunction 1 0) and ankle_angle_r, every other
// coordinate at its default. Both lengths are computed with the algorithm of bodies/lines/line_path.h path_geometry
// (each cylinder wraps the first straight piece it affects, the arc counted with its exact geodesic length: a
// discretised arc would make the finite differences jump whenever the number of arc chords changes). None of these
// ten Rajagopal paths has a conditional or moving path point, so the default-pose point selection of osim.h is
// exact here.
//
// Moment arm r(θ) = -dL/dθ by central differences with h = 1e-4 rad: the truncation error h²/6 L''' is ~1e-10 m
// (measured: h = 1e-3 and 1e-4 differ by 1e-8 m for the rectus femoris at 29 deg), the rounding error
// ~1e-16 m / 2h ~ 1e-12 m; both far below the mm tolerances. At knee 0 deg, the lower end of Rajagopal's
// knee_angle_r range, whose walker-knee splines extrapolate linearly below 0 (L'' jumps there: the central
// difference was off by 1e-3 mm), the second-order forward difference is used for both models. The wrapped length
// is C1 where a wrap engages (the path leaves the straight line tangentially), so a contact change inside ±h is
// harmless; the test also checks |r(h) - r(2h)| < 1e-3 mm at every sample (found: <= 4e-6 mm), which would catch
// a non-smooth point (e.g. a quadrant-forced wrap switching sides). Rajagopal's moment arm is multiplied by the
// muscle's length_scale (hill.length_scale, the AM50 / OpenSim path length ratio): a uniform scale of the geometry
// scales lengths and moment arms alike.
//
// Sign conventions (checked by SignConventions below): ours knee_r_flexion > 0 = flexion and ankle_r_dorsiflexion
// > 0 = dorsiflexion (data/bodies/am50/joints.yaml); Rajagopal knee_angle_r range [0, 2.0944] rad, > 0 = flexion
// (the ankle centre swings posteriorly in the femur frame), ankle_angle_r range [-0.698, 0.524] rad, > 0 =
// dorsiflexion (the MTP centre rises in the tibia frame). So both coordinates are used as they are: r > 0 is a
// flexor (knee) / dorsiflexor (ankle) moment arm.
//
// Ranges: knee muscles over knee flexion 0..100 deg every 10 deg (ankle 0), ankle muscles over dorsiflexion
// -30..+20 deg every 5 deg (knee 0); right side. Printed: both moment arms [mm] per angle; RecordProperty:
// max |r_ours - r_Rajagopal| [mm] per muscle and joint.
//
// Tolerances, on |r_ours - r_Rajagopal| at every sample (measured maxima in brackets):
//  * Knee flexors, the hamstrings and the gastrocnemii: 8 mm [semitendinosus 4.3, biceps femoris long head 6.9,
//    gastrocnemius medialis 3.1, lateralis 5.1]. Reasons: (1) the Rajagopal walker knee couples to the flexion an
//    axial tibial rotation (rotation3: 0.06 rad at 10 deg, 0.23 rad at 60 deg, i.e. ~0.34 rad per rad early in
//    flexion), an ab/adduction of up to 0.034 rad and ~6 mm of translation by 90 deg (walker_knee_r splines), so
//    its instantaneous axis moves; the AM50 knee is a fixed hinge through KJC (varus, axial rotation and
//    translations 0 in a posture). With the insertions some 25 mm medial (semitendinosus) or lateral (biceps) of
//    the axis that is up to ~0.34 x 25 mm ≈ 8 mm of moment arm, of opposite sign for the two, plus a few mm from
//    the translation; the errors of the two hamstrings are indeed of opposite sign early in flexion. (2) One
//    length_scale per muscle: a biarticular path spans bones scaled differently (femur 1.018, tibia and foot
//    1.093, pelvis by the hip width), while r is scaled by the path ratio (gastrocnemii 1.085, hamstrings 1.03):
//    the gastrocnemii's knee moment arm is set by the femoral condyles (Gastroc_at_condyles_r on the femur, scale
//    1.018), so s·r_Rajagopal overstates it by ~6 % (1.5-2.2 mm over 30-100 deg), most of the 2-3 mm by which ours
//    is smaller there. The semitendinosus wraps ST_at_condyles_r (tibia) and the gastrocnemii
//    Gastroc_at_condyles_r (femur) and Gas*_at_shank_r (tibia, quadrant -y) in both models, the cylinders mapped
//    with their bodies, so the wraps add no difference of their own beyond (1) and (2).
//  * Ankle muscles (tibialis anterior, soleus, gastrocnemius medialis and lateralis): 4 mm [1.5, 1.9, 3.0, 1.4].
//    Reason: Rajagopal's talocrural axis is oblique (ankle_r frame rotated 0.176, -0.105, 0.019 rad: ~12 deg from
//    medio-lateral), ours is the pure medio-lateral dorsiflexion axis through AJC. The off-axis part of the
//    oblique axis (sin 12 deg ≈ 0.2) acting on a line of action 10-15 mm off the sagittal plane through the ankle
//    changes r by ~2-3 mm, and its flexion part changes it by 1 - cos 12 deg ≈ 2 % (1 mm). The tibia -> calcaneus
//    paths (tibialis anterior, soleus) have exactly the tibia's scale (the calcaneus is scaled with the tibia), so
//    no scaling term.
//  * Quadriceps (rectus femoris, vasti medialis, lateralis, intermedius): a KNOWN MODEL DIFFERENCE, to be
//    revisited. The AM50 patella is a rigid hinge on the femur at the knee joint centre (joints.yaml
//    patellofemoral) that here turns with the knee, so the quadriceps tendon keeps its full distance from KJC as
//    lever; Rajagopal's patella rotates ~0.85 x the knee angle and slides down and back along the femoral groove
//    (patellofemoral_r splines), which shortens the lever. Ours is larger in magnitude at every sample: by 15-26 mm
//    already at 0 deg (where the lengths agree exactly: the mapping is exact there, only the patella kinematics
//    differ) and by up to 27.1 mm (rectus femoris at 40 deg); the length difference grows to 30-37 mm at 90-100
//    deg. (The per-muscle scales 1.024-1.036 against the femur's 1.018 account for < 1 mm of it.) Our vastus
//    lateralis engages KnExt_at_fem_r at ~91 deg, where its |r| stops falling steeply (30.6 mm at 90, 29.1 at 100).
//    In a run the patella is not held at the knee angle: its hinge is free and the patellar ligament (a link
//    spring) ties it to the tibia, so these figures are those of the ligament held at its rest length.
//    What is asserted is what is true: (a) the same sign, extensor (r < 0), at every sample in both models; (b)
//    the same trend: |r| decreases monotonically from 30 to 100 deg in both, to the same fraction of its 30 deg
//    value (ours 0.40-0.44, Rajagopal 0.42-0.46; asserted within 0.1); (c) |r_ours - r_Rajagopal| <= 30 mm (the
//    measured 27.1 mm plus a 3 mm margin), so that a change making it worse is caught.
//
// The property moment = -F·dL/dθ of the line forces is not needed here: tests/bodies_lines/line_path_test.cpp
// checks it by finite differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "bodies/assemble.h"
#include "bodies/lines/muscle_lines.h"
#include "bodies/load.h"
#include "bodies/paths/osim.h"
#include "bodies/paths/wrap.h"
#include "bodies/posture.h"

namespace paths = ped::bodies::paths;
using ped::bodies::BodyModel;
using ped::bodies::lines::LineMuscleModel;
using ped::bodies::lines::LinePlan;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kH = 1e-4;  // finite-difference step [rad] (see the file comment)

const ped::bodies::soft::MuscleLibrary& lib() {
  static const ped::bodies::soft::MuscleLibrary l = ped::bodies::soft::load_muscle_library();
  return l;
}
const BodyModel& model() {
  static const BodyModel m = ped::bodies::load_body_model(PED_DATA_DIR "/bodies/am50");
  return m;
}
std::vector<ped::bodies::Pose> am50_poses(double knee, double ankle) {
  ped::bodies::Posture p;
  p.name = "moment_arm";
  p.coords["knee_r_flexion"] = knee;
  p.coords["patellofemoral_r_flexion"] = knee;  // the ligament at rest length (see the file comment)
  p.coords["ankle_r_dorsiflexion"] = ankle;
  return ped::bodies::solve_posture(model(), p);
}
const LinePlan& plan() {
  static const LinePlan p = ped::bodies::lines::plan_muscle_lines(lib(), model(), am50_poses(0.0, 0.0), "r");
  return p;
}
const LineMuscleModel& line_muscle(const std::string& base) {
  for (const auto& m : plan().muscles)
    if (m.base == base) return m;
  throw std::runtime_error("no planned muscle " + base);
}

/// Length of a wrapped path [m]: line_path.h path_geometry's algorithm with the exact arc length.
double wrapped_length(const std::vector<paths::Vec3>& pts, const std::vector<paths::WrapCylinderPosed>& cylinders) {
  struct V {
    paths::Vec3 p;
    double arc = -1.0;  // >= 0: the piece to the next vertex is an arc of this length
  };
  std::vector<V> v;
  for (const auto& p : pts) v.push_back({p, -1.0});
  for (const auto& c : cylinders) {
    for (std::size_t i = 0; i + 1 < v.size(); ++i) {
      if (v[i].arc >= 0.0) continue;
      const paths::WrapGeodesic g = paths::wrap_geodesic(v[i].p, v[i + 1].p, c);
      if (!g.wrapped) continue;
      v.insert(v.begin() + static_cast<std::ptrdiff_t>(i + 1), {V{g.t1, g.arc_length}, V{g.t2, -1.0}});
      break;
    }
  }
  double L = 0.0;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) L += v[i].arc >= 0.0 ? v[i].arc : (v[i + 1].p - v[i].p).norm();
  return L;
}

/// Our l_MTC [m] at knee flexion / ankle dorsiflexion [rad].
double ours_length(const LineMuscleModel& m, double knee, double ankle) {
  const auto poses = am50_poses(knee, ankle);
  std::vector<paths::Vec3> p;
  for (const auto& sp : m.points) p.push_back(poses[static_cast<std::size_t>(sp.segment)].apply(sp.local));
  std::vector<paths::WrapCylinderPosed> cyl;
  for (const auto& c : m.wraps) {
    paths::WrapCylinderPosed w;
    w.name = c.name;
    w.radius = c.radius;
    w.quadrant = c.quadrant;
    w.X_WC = ped::bodies::to_engine_pose(poses[static_cast<std::size_t>(c.segment)] * c.X_SC);
    cyl.push_back(w);
  }
  return wrapped_length(p, cyl);
}

std::map<std::string, paths::Pose> raj_poses(double knee, double ankle) {
  return paths::body_poses(lib().model,
                           {{"knee_angle_r", knee}, {"knee_angle_r_beta", knee}, {"ankle_angle_r", ankle}});
}

/// Rajagopal's l_MTC [m] (unscaled) at knee_angle_r / ankle_angle_r [rad].
double raj_length(const std::string& osim_muscle, double knee, double ankle) {
  const paths::OsimModel& om = lib().model;
  const auto X = raj_poses(knee, ankle);
  const paths::OsimMuscle& mus = om.muscle(osim_muscle);
  std::vector<paths::Vec3> p;
  for (const auto* pt : mus.active_points()) p.push_back(X.at(pt->body).transform(pt->location));
  std::vector<paths::WrapCylinderPosed> cyl;
  for (const auto& w : mus.wraps) {
    const paths::OsimWrapCylinder& c = om.wrap(w.wrap_object);
    if (!c.active) continue;
    paths::WrapCylinderPosed P;
    P.name = c.name;
    P.radius = c.radius;
    P.quadrant = c.quadrant;
    P.X_WC = X.at(c.body) * c.X_BW;
    cyl.push_back(P);
  }
  return wrapped_length(p, cyl);
}

enum class Joint { knee, ankle };

/// r = -dL/dθ of a length function L(θ) by central differences with step h; at the lower end of Rajagopal's knee
/// range (θ - h < 0: knee_angle_r's range starts at 0 and its walker-knee splines are extrapolated linearly below,
/// a jump of L'' that would give the central difference an O(h) error) by the second-order forward difference.
template <class Length>
double moment_arm(const Length& L, double q, double h, bool range_end) {
  if (range_end) return -(-3.0 * L(q) + 4.0 * L(q + h) - L(q + 2.0 * h)) / (2.0 * h);
  return -(L(q + h) - L(q - h)) / (2.0 * h);
}
bool at_knee_range_end(Joint j, double q, double h) { return j == Joint::knee && q - h < 0.0; }

/// Our r [m], θ the knee flexion or the ankle dorsiflexion (the other joint at 0).
double ours_arm(const LineMuscleModel& m, Joint j, double q, double h = kH) {
  auto L = [&](double x) { return j == Joint::knee ? ours_length(m, x, 0.0) : ours_length(m, 0.0, x); };
  return moment_arm(L, q, h, at_knee_range_end(j, q, h));
}
/// Rajagopal's r scaled by the muscle's length_scale [m].
double raj_arm(const LineMuscleModel& m, Joint j, double q, double h = kH) {
  const std::string& o = m.path.osim_muscle;
  auto L = [&](double x) { return j == Joint::knee ? raj_length(o, x, 0.0) : raj_length(o, 0.0, x); };
  return m.path.hill.length_scale * moment_arm(L, q, h, at_knee_range_end(j, q, h));
}

struct Curve {
  std::string muscle;
  std::vector<int> deg;
  std::vector<double> ours, raj;  // [mm]
  double max_diff = 0.0;          // [mm]
  double max_fd_defect = 0.0;     // max |r(h) - r(2h)| over both models [mm]
};

Curve measure(const std::string& base, Joint j, int from_deg, int to_deg, int step_deg) {
  const LineMuscleModel& m = line_muscle(base);
  Curve c;
  c.muscle = base;
  for (int d = from_deg; d <= to_deg; d += step_deg) {
    const double q = d * kDeg;
    const double ro = ours_arm(m, j, q), rr = raj_arm(m, j, q);
    c.deg.push_back(d);
    c.ours.push_back(ro * 1e3);
    c.raj.push_back(rr * 1e3);
    c.max_diff = std::max(c.max_diff, std::abs(ro - rr) * 1e3);
    c.max_fd_defect = std::max({c.max_fd_defect, std::abs(ro - ours_arm(m, j, q, 2.0 * kH)) * 1e3,
                                std::abs(rr - raj_arm(m, j, q, 2.0 * kH)) * 1e3});
  }
  return c;
}

void print_and_record(const std::vector<Curve>& curves, const char* joint, const char* coord) {
  std::printf("\nMoment arms r = -dL/d(%s) [mm] about the %s: ours (AM50 1D line) vs Rajagopal 2016 x length_scale\n",
              coord, joint);
  std::printf("%-26s", "angle [deg]");
  for (int d : curves.front().deg) std::printf(" %13d", d);
  std::printf("\n");
  for (const auto& c : curves) {
    std::printf("%-26s", (c.muscle + " ours").c_str());
    for (double v : c.ours) std::printf(" %13.2f", v);
    std::printf("\n%-26s", (c.muscle + " Raj").c_str());
    for (double v : c.raj) std::printf(" %13.2f", v);
    std::printf("\n%-26s", "  difference");
    for (std::size_t i = 0; i < c.ours.size(); ++i) std::printf(" %+13.2f", c.ours[i] - c.raj[i]);
    std::printf("   max |diff| %.2f mm (FD |r(h) - r(2h)| <= %.1e mm)\n", c.max_diff, c.max_fd_defect);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", c.max_diff);
    ::testing::Test::RecordProperty(std::string(joint) + "_" + c.muscle + "_max_abs_diff_mm", buf);
  }
}

double at(const Curve& c, const std::vector<double>& v, int deg) {
  for (std::size_t i = 0; i < c.deg.size(); ++i)
    if (c.deg[i] == deg) return v[i];
  throw std::runtime_error("no sample at " + std::to_string(deg));
}

}  // namespace

// Both models' coordinates mean flexion / dorsiflexion when positive.
TEST(MomentArmValidation, SignConventions) {
  const paths::OsimModel& om = lib().model;
  EXPECT_DOUBLE_EQ(om.coordinates.at("knee_angle_r").lo, 0.0);
  EXPECT_NEAR(om.coordinates.at("knee_angle_r").hi, 2.0944, 1e-4);
  EXPECT_NEAR(om.coordinates.at("ankle_angle_r").lo, -0.6981, 1e-4);
  EXPECT_NEAR(om.coordinates.at("ankle_angle_r").hi, 0.5236, 1e-4);
  // Rajagopal (body frames: X anterior, Y up): knee_angle_r > 0 swings the ankle centre back in the femur frame;
  // ankle_angle_r > 0 raises the MTP centre in the tibia frame.
  auto in_frame = [&](const std::map<std::string, paths::Pose>& X, const char* body, const char* joint) {
    return X.at(body).inverse().transform(paths::joint_centre(om, X, joint));
  };
  EXPECT_LT(in_frame(raj_poses(0.5, 0.0), "femur_r", "ankle_r").x(),
            in_frame(raj_poses(0.0, 0.0), "femur_r", "ankle_r").x() - 0.1);
  EXPECT_GT(in_frame(raj_poses(0.0, 0.3), "tibia_r", "mtp_r").y(),
            in_frame(raj_poses(0.0, 0.0), "tibia_r", "mtp_r").y() + 0.02);
  // Ours (world: x anterior, z up, heading 0): knee_r_flexion > 0 swings the ankle (landmark AR) back;
  // ankle_r_dorsiflexion > 0 raises a point 0.1 m anterior of the ankle on the foot.
  ASSERT_GE(model().landmark_index("AR"), 0);
  ASSERT_GE(model().segment_index("foot_r"), 0);
  const auto& ar = model().landmarks[static_cast<std::size_t>(model().landmark_index("AR"))];
  const auto p0 = am50_poses(0.0, 0.0), pk = am50_poses(0.5, 0.0), pa = am50_poses(0.0, 0.3);
  const auto seg = static_cast<std::size_t>(ar.segment);
  EXPECT_LT(pk[seg].apply(ar.point).x(), p0[seg].apply(ar.point).x() - 0.1);
  const auto foot = static_cast<std::size_t>(model().segment_index("foot_r"));
  const paths::Vec3 toe_local = p0[foot].inverse().apply(p0[seg].apply(ar.point) + paths::Vec3(0.1, 0.0, 0.0));
  EXPECT_GT(pa[foot].apply(toe_local).z(), p0[foot].apply(toe_local).z() + 0.02);
  // And the muscles agree: the semitendinosus is a knee flexor, the tibialis anterior a dorsiflexor in both.
  EXPECT_GT(ours_arm(line_muscle("semitendinosus"), Joint::knee, 0.5), 0.0);
  EXPECT_GT(raj_arm(line_muscle("semitendinosus"), Joint::knee, 0.5), 0.0);
  EXPECT_GT(ours_arm(line_muscle("tibialis_anterior"), Joint::ankle, 0.0), 0.0);
  EXPECT_GT(raj_arm(line_muscle("tibialis_anterior"), Joint::ankle, 0.0), 0.0);
}

TEST(MomentArmValidation, KneeMusclesOverKneeFlexion) {
  const std::vector<std::string> flexors{"semitendinosus", "biceps_femoris_long_head", "gastrocnemius_medialis",
                                         "gastrocnemius_lateralis"};
  const std::vector<std::string> quadriceps{"rectus_femoris", "vastus_medialis", "vastus_lateralis",
                                            "vastus_intermedius"};
  std::vector<Curve> curves;
  for (const auto& b : flexors) curves.push_back(measure(b, Joint::knee, 0, 100, 10));
  for (const auto& b : quadriceps) curves.push_back(measure(b, Joint::knee, 0, 100, 10));
  print_and_record(curves, "knee", "knee flexion");

  constexpr double kFlexorTolMm = 8.0;      // walker-knee coupled motion + per-muscle scale (file comment)
  constexpr double kQuadBoundMm = 30.0;     // KNOWN patella-kinematics difference: measured 27.1 + 3 (file comment)
  constexpr double kTrendRatioTol = 0.1;    // |r(100)|/|r(30)|: ours 0.40-0.44, Rajagopal 0.42-0.46
  for (const auto& c : curves) {
    SCOPED_TRACE(c.muscle);
    EXPECT_LT(c.max_fd_defect, 1e-3) << "finite differences not converged (non-smooth length?)";
    const bool quad = std::find(quadriceps.begin(), quadriceps.end(), c.muscle) != quadriceps.end();
    if (!quad) {
      EXPECT_LE(c.max_diff, kFlexorTolMm);
      for (std::size_t i = 0; i < c.deg.size(); ++i) {
        EXPECT_GT(c.ours[i], 0.0) << c.deg[i] << " deg";
        EXPECT_GT(c.raj[i], 0.0) << c.deg[i] << " deg";
      }
      continue;
    }
    // Quadriceps: same sign, same trend, difference bounded (a known model difference, see the file comment).
    EXPECT_LE(c.max_diff, kQuadBoundMm);
    for (std::size_t i = 0; i < c.deg.size(); ++i) {
      EXPECT_LT(c.ours[i], 0.0) << c.deg[i] << " deg";
      EXPECT_LT(c.raj[i], 0.0) << c.deg[i] << " deg";
      if (c.deg[i] > 30) {
        EXPECT_GT(c.ours[i], c.ours[i - 1]) << "ours |r| not decreasing at " << c.deg[i] << " deg";
        EXPECT_GT(c.raj[i], c.raj[i - 1]) << "Rajagopal |r| not decreasing at " << c.deg[i] << " deg";
      }
    }
    const double ratio_ours = at(c, c.ours, 100) / at(c, c.ours, 30);
    const double ratio_raj = at(c, c.raj, 100) / at(c, c.raj, 30);
    std::printf("%-26s |r(100)|/|r(30)|: ours %.3f, Rajagopal %.3f\n", c.muscle.c_str(), ratio_ours, ratio_raj);
    EXPECT_NEAR(ratio_ours, ratio_raj, kTrendRatioTol);
  }
}

TEST(MomentArmValidation, AnkleMusclesOverAnkleDorsiflexion) {
  std::vector<Curve> curves;
  for (const auto& b : {"tibialis_anterior", "soleus", "gastrocnemius_medialis", "gastrocnemius_lateralis"})
    curves.push_back(measure(b, Joint::ankle, -30, 20, 5));
  print_and_record(curves, "ankle", "ankle dorsiflexion");

  constexpr double kAnkleTolMm = 4.0;  // oblique talocrural axis vs pure medio-lateral axis (file comment)
  for (const auto& c : curves) {
    SCOPED_TRACE(c.muscle);
    EXPECT_LT(c.max_fd_defect, 1e-3) << "finite differences not converged (non-smooth length?)";
    EXPECT_LE(c.max_diff, kAnkleTolMm);
    const bool dorsiflexor = c.muscle == "tibialis_anterior";
    for (std::size_t i = 0; i < c.deg.size(); ++i) {
      EXPECT_EQ(c.ours[i] > 0.0, dorsiflexor) << c.deg[i] << " deg";
      EXPECT_EQ(c.raj[i] > 0.0, dorsiflexor) << c.deg[i] << " deg";
    }
  }
}
