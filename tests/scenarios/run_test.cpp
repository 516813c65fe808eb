// The scenario run loop end to end (validation tier): quiet standing on both engines, the FCR 40 km/h passive
// impact against the TB024 plausibility ranges, Bullet vs ODE agreement, and crash-safe error termination.
#include "scenarios/run.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

#include "engine/core/csv.h"
#include "engine/core/error.h"

using ::testing::HasSubstr;
namespace fs = std::filesystem;
using namespace ped::scenarios;

namespace {

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

struct Ran {
  fs::path dir;
  bool ok = false;
  nlohmann::json summary;
};

Ran run(const std::string& file, const std::vector<std::string>& set, const std::string& tag,
        std::function<bool(double)> on_sample = {}) {
  Ran r;
  r.dir = fs::temp_directory_path() / fmt::format("ped_run_{}_{}", tag, ::getpid());
  fs::remove_all(r.dir);
  const Scenario s = load_scenario(std::string(PED_SOURCE_DIR) + "/scenarios/" + file, set);
  r.ok = ped::output::run_in_directory(r.dir.string(), "run", [&](ped::output::RunDirectory& out) {
           RunOptions opt;
           opt.report = false;
           opt.on_sample = std::move(on_sample);
           return run_scenario(s, &out, opt).reason;
         }).empty();
  r.summary = read_json(r.dir / "summary.json");
  return r;
}

}  // namespace

// Issue "engine and body": `pedimpact run scenarios/standing.yaml` terminates normally on both backends with the
// rigid body and writes trajectories.csv, joints.csv, timeseries.csv and summary.json; the body stays upright
// (posture holding, the scenario's stand-in for muscle tone): head COG height change < 10 mm over 0.5 s.
class StandingRun : public ::testing::TestWithParam<std::string> {};

TEST_P(StandingRun, TerminatesNormallyAndWritesTheFiles) {
  const auto r = run("standing.yaml", {"simulation.backend=" + GetParam(), "simulation.duration_s=0.5", "body.soft_muscles=false"},
                     "stand_" + GetParam());
  ASSERT_TRUE(r.ok) << r.summary.dump(2);
  EXPECT_EQ(r.summary["status"], "normal termination");
  EXPECT_EQ(r.summary["backend"], GetParam());
  EXPECT_EQ(r.summary["steps"], 5000);
  EXPECT_EQ(r.summary["soft_muscles"], false);
  EXPECT_NEAR(r.summary["body_mass_kg"].get<double>(), 77.0, 0.77);
  for (const char* f : {"trajectories.csv", "joints.csv", "timeseries.csv", "run.log"}) EXPECT_TRUE(fs::exists(r.dir / f)) << f;
  const auto traj = ped::csv::read((r.dir / "trajectories.csv").string());
  EXPECT_EQ(traj.rows(), 501u);  // 1 kHz over 0.5 s, both ends
  const auto& hz = traj.column("HC_z_m");
  EXPECT_GT(hz.front(), 1.5);
  EXPECT_LT(std::abs(hz.back() - hz.front()), 0.010) << "head COG dropped: the body did not stay upright";
  const auto joints = ped::csv::read((r.dir / "joints.csv").string());
  EXPECT_TRUE(joints.has("knee_r_included_deg"));
  const auto ts = ped::csv::read((r.dir / "timeseries.csv").string());
  EXPECT_TRUE(ts.has("femur_mid_r_My_Nm"));
  EXPECT_TRUE(ts.has("energy_error_J"));
  EXPECT_TRUE(ts.has("com_z_m"));
  fs::remove_all(r.dir);
}
INSTANTIATE_TEST_SUITE_P(Backends, StandingRun, ::testing::Values("bullet", "ode"));

// Issue "soft 3D muscle volumes": the full body with the soft leg muscles (the default on bullet) stands quietly
// for 1 s: it terminates normally, stays upright (whole-body COM, soft nodes included, moves < 10 mm), no
// tetrahedron inverts (smallest volume ratio J > 0.5) and the anchors hold (largest anchor error < 0.5 mm, the
// issue's bound for the single-muscle check); the body mass stays 77 kg +- 1 % with the soft mass out of the bones.
TEST(StandingRunSoft, FullBodyWithSoftLegMusclesStandsOneSecond) {
  const auto r = run("standing.yaml", {"simulation.duration_s=1.0", "output.sample_rate_hz=1000"}, "stand_soft");
  ASSERT_TRUE(r.ok) << r.summary.dump(2);
  const auto& s = r.summary;
  EXPECT_EQ(s["soft_muscles"], true);
  EXPECT_EQ(s["soft_bodies"], 20);
  EXPECT_GT(s["soft_nodes"].get<int>(), 1000);
  EXPECT_GT(s["soft_tets"].get<int>(), 3000);
  EXPECT_NEAR(s["body_mass_kg"].get<double>(), 77.0, 0.77);
  EXPECT_GT(s["soft_mass_kg"].get<double>(), 5.0);
  EXPECT_GT(s["soft_min_volume_ratio"].get<double>(), 0.5);
  EXPECT_LT(s["soft_anchor_error_max_m"].get<double>(), 0.5e-3);
  const auto ts = ped::csv::read((r.dir / "timeseries.csv").string());
  double drift = 0.0;
  const auto &cx = ts.column("com_x_m"), &cy = ts.column("com_y_m"), &cz = ts.column("com_z_m");
  for (std::size_t i = 0; i < ts.rows(); ++i)
    drift = std::max(drift, std::sqrt(std::pow(cx[i] - cx[0], 2) + std::pow(cy[i] - cy[0], 2) + std::pow(cz[i] - cz[0], 2)));
  EXPECT_LT(drift, 0.010) << "COM drift " << drift << " m";
  EXPECT_GT(cz.front(), 0.9);
  RecordProperty("com_drift_max_m", std::to_string(drift));
  RecordProperty("soft_min_volume_ratio", std::to_string(s["soft_min_volume_ratio"].get<double>()));
  RecordProperty("soft_anchor_error_max_m", std::to_string(s["soft_anchor_error_max_m"].get<double>()));
  std::cout << "soft standing 1 s: COM drift " << drift * 1e3 << " mm, min J " << s["soft_min_volume_ratio"]
            << ", anchor error max " << s["soft_anchor_error_max_m"] << " m, wall " << s["wall_time_s"] << " s\n";
  fs::remove_all(r.dir);
}

// `output.vtk: true` writes the ParaView series of a run: vtk/series.pvd listing bones and muscles per frame; the
// files read back with meshio (Debian python3-meshio): the soft volumes with every node and tetrahedron, and the
// volume ratio J of each tetrahedron.
TEST(StandingRunSoft, VtkSeriesOpensWithMeshio) {
  const auto r = run("standing.yaml", {"simulation.duration_s=0.003", "output.vtk=true", "output.vtk_sample_rate_hz=1000"},
                     "stand_vtk");
  ASSERT_TRUE(r.ok) << r.summary.dump(2);
  EXPECT_EQ(r.summary["vtk"]["frames"], 4);
  std::ifstream pvd(r.dir / "vtk" / "series.pvd");
  const std::string text((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("<VTKFile type=\"Collection\""));
  EXPECT_THAT(text, HasSubstr("file=\"muscles_000003.vtu\""));
  EXPECT_THAT(text, HasSubstr("file=\"bones_000003.vtu\""));
  const int nodes = r.summary["soft_nodes"], tets = r.summary["soft_tets"];
  const std::string script = fmt::format(
      "import meshio, sys\nm = meshio.read('{}')\nc = dict((b.type, len(b.data)) for b in m.cells)\n"
      "j = m.cell_data['volume_ratio_J'][0]\n"
      "ok = len(m.points) == {} and c.get('tetra') == {} and 0.9 < j.min() <= j.max() < 1.1\n"
      "print('meshio:', len(m.points), 'points', c, 'J', j.min(), j.max())\nsys.exit(0 if ok else 1)\n",
      (r.dir / "vtk" / "muscles_000003.vtu").string(), nodes, tets);
  const fs::path py = r.dir / "check.py";
  std::ofstream(py) << script;
  int rc = -1;
  for (const char* interp : {"python3", "/usr/bin/python3"}) {
    if (std::system(fmt::format("{} -c 'import meshio' >/dev/null 2>&1", interp).c_str()) != 0) continue;
    rc = std::system(fmt::format("{} {}", interp, py.string()).c_str());
    break;
  }
  if (rc == -1) GTEST_SKIP() << "python3 with meshio (Debian python3-meshio, installed by apps/quickstart.sh) is missing";
  EXPECT_EQ(rc, 0) << "meshio did not read back the muscles frame as written";
  fs::remove_all(r.dir);
}

// The same scenario with soft muscles on the ode backend is refused before anything runs (the CLI: exit 2).
TEST(StandingRunSoft, SoftMusclesOnOdeIsAnInputError) {
  try {
    run("standing.yaml", {"simulation.backend=ode", "body.soft_muscles=true"}, "stand_soft_ode");
    FAIL() << "expected an InputError";
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("body.soft_muscles: true needs simulation.backend: bullet"));
  }
}

// Issue "vehicles and the impact scenario", plausibility of the shipped FCR 40 km/h passive run. Reference:
// tb024-and-pedestrian-data.md §2.5 (AM50 models on a family car: head impact time roughly 120-150 ms at 40 km/h;
// the Euro NCAP v7.0 HIT-WAD example spans 98-138 ms) and the range 110-150 ms; the head lands on the
// bonnet or the windscreen after the body wraps onto the bonnet (head contact behind the bonnet leading edge).
// Bullet vs ODE: head impact time within 5 % and the head trajectory (vehicle frame) within 50 mm up to impact.
TEST(ImpactRun, Fcr40PassiveIsPlausibleAndAgreesOnBothEngines) {
  const std::vector<std::string> common{"vehicle.speed_kmh=40", "output.sample_rate_hz=1000", "body.soft_muscles=false"};
  auto set_b = common, set_o = common;
  set_b.push_back("simulation.backend=bullet");
  set_o.push_back("simulation.backend=ode");
  const auto b = run("paper-fcr-20kmh.yaml", set_b, "fcr40_bullet");
  const auto o = run("paper-fcr-20kmh.yaml", set_o, "fcr40_ode");
  ASSERT_TRUE(b.ok) << b.summary.dump(2);
  ASSERT_TRUE(o.ok) << o.summary.dump(2);
  for (const auto* r : {&b, &o}) {
    const auto& s = r->summary;
    ASSERT_TRUE(s["head_impact_time_s"].is_number()) << s.dump(2);
    const double hit = s["head_impact_time_s"].get<double>();
    EXPECT_GE(hit, 0.110) << s["backend"];
    EXPECT_LE(hit, 0.150) << s["backend"];
    const std::string zone = s["head_impact_zone"];
    EXPECT_TRUE(zone == "bonnet" || zone == "windscreen") << zone;
    // Wrapped onto the bonnet: the head lands well beyond the bonnet leading edge (FCR BLE at 0.75 m height,
    // so its WAD is above 0.8 m).
    EXPECT_GT(s["wad_head_m"].get<double>(), 1.2);
    EXPECT_GT(s["hic15"].get<double>(), 0.0);
    EXPECT_GT(s["femur_moment_peak_Nm"].get<double>(), 0.0);
    EXPECT_EQ(s["first_contact_zone"], "bumper");
    // Energy balance within the 5 % (2.7 % bullet, 2.2 % ode measured; 14-17 % before the spring damping, the
    // rigid contacts and the joints' constraint work were counted).
    EXPECT_LT(s["energy_error_max"].get<double>(), 0.05) << s["backend"];
    EXPECT_NEAR(s["first_contact_time_s"].get<double>(), 0.005, 2e-4);
    EXPECT_FALSE(s.contains("hic15_warning")) << s["hic15_warning"];  // a head-impact pulse (window ~14 ms)
    EXPECT_GT(s["hic15_head_contact_share"].get<double>(), 0.5);
  }
  const double hb = b.summary["head_impact_time_s"], ho = o.summary["head_impact_time_s"];
  EXPECT_LT(std::abs(hb - ho) / hb, 0.05) << "HIT bullet " << hb << " s, ode " << ho << " s";
  const auto tb = ped::csv::read((b.dir / "trajectories.csv").string());
  const auto to = ped::csv::read((o.dir / "trajectories.csv").string());
  double max_dev = 0.0;
  for (std::size_t i = 0; i < tb.rows() && i < to.rows(); ++i) {
    if (tb.column("t_s")[i] > std::min(hb, ho)) break;
    max_dev = std::max(max_dev, std::hypot(tb.column("HC_veh_x_m")[i] - to.column("HC_veh_x_m")[i],
                                           tb.column("HC_veh_z_m")[i] - to.column("HC_veh_z_m")[i]));
  }
  EXPECT_LT(max_dev, 0.050) << "head trajectories differ by " << max_dev << " m before head impact";
  RecordProperty("hit_bullet_s", std::to_string(hb));
  RecordProperty("hit_ode_s", std::to_string(ho));
  RecordProperty("head_trajectory_max_dev_m", std::to_string(max_dev));
  fs::remove_all(b.dir);
  fs::remove_all(o.dir);
}

// The paper's case (FCR 20 km/h) with the soft leg muscles (issue 6: "it must work ... with the soft leg-muscle
// volumes"): normal termination, no inverted element, anchors hold; node-based vehicle contact on the volumes;
// energy balance within the 5 % (1.9 % measured).
TEST(ImpactRun, PaperCaseWithSoftLegMusclesRunsToTheEnd) {
  const auto r = run("paper-fcr-20kmh.yaml", {"body.soft_muscles=true", "output.sample_rate_hz=1000"}, "paper_soft");
  ASSERT_TRUE(r.ok) << r.summary.dump(2);
  const auto& s = r.summary;
  EXPECT_EQ(s["soft_muscles"], true);
  EXPECT_GT(s["soft_min_volume_ratio"].get<double>(), 0.1);
  EXPECT_LT(s["soft_anchor_error_max_m"].get<double>(), 0.5e-3);
  // The vehicle meets the muscle volumes node by node and the femur/tibia pieces at bone radius + cover: the
  // first contact is a muscle's surface node at the planned 5 ms (the placement sees the nodes), and the nodes
  // carry a good part of the bumper load (measured: 2.5 kN of the bumper's 5.1 kN peak).
  const auto& sc = s["vehicle_soft_contact"];
  ASSERT_TRUE(sc.is_object()) << s.dump(2);
  EXPECT_EQ(sc["soft_bodies"], 20);
  EXPECT_EQ(sc["bone_radius_pieces"], 16);
  ASSERT_TRUE(sc["first_contact_body"].is_string());
  EXPECT_THAT(sc["first_contact_body"].get<std::string>(), ::testing::EndsWith("_r"));  // the struck leg
  EXPECT_NEAR(sc["first_contact_s"].get<double>(), 0.005, 2e-4);
  EXPECT_NEAR(s["first_contact_time_s"].get<double>(), 0.005, 2e-4);
  EXPECT_GT(sc["peak_normal_force_N"].get<double>(), 1000.0);
  // The soft legs change the leg loading but not the gross kinematics: the head lands on the bonnet, within 10 %
  // of the rigid body's head impact time (233.3 ms; measured with node contact: 216.3 ms, -7.3 %; with the
  // rigid flesh shapes against the vehicle it was 233.2 ms).
  ASSERT_TRUE(s["head_impact_time_s"].is_number()) << s.dump(2);
  EXPECT_NEAR(s["head_impact_time_s"].get<double>(), 0.2333, 0.10 * 0.2333);
  EXPECT_EQ(s["head_impact_zone"], "bonnet");
  EXPECT_LT(s["energy_error_max"].get<double>(), 0.05);
  RecordProperty("hic15", std::to_string(s["hic15"].get<double>()));
  RecordProperty("wall_time_s", std::to_string(s["wall_time_s"].get<double>()));
  fs::remove_all(r.dir);
}

// A HIC15 that is not a head-impact pulse is flagged: the SUV at 50 km/h (rigid body, bullet) throws the head
// sideways until the neck's lateral bending reaches its hard limit (22.5 deg per joint, joints.yaml) within one
// step, and the constraint impulse is a 0.5 ms, ~1000 g spike of the head acceleration that sets the HIC15 window
// (measured: HIC15 4502 over 70.6-71.1 ms while the head lies on the bonnet since 63.6 ms).
TEST(ImpactRun, AHic15FromAnImpulsiveSpikeIsFlaggedWithTheJointAtItsLimit) {
  const auto r = run("tb024/suv-50kmh.yaml", {"output.sample_rate_hz=10000"}, "suv50_spike");
  ASSERT_TRUE(r.ok) << r.summary.dump(2);
  const auto& s = r.summary;
  ASSERT_TRUE(s.contains("hic15_warning")) << s.dump(2);
  const std::string w = s["hic15_warning"];
  EXPECT_THAT(w, HasSubstr("is an impulsive spike of the head acceleration"));
  EXPECT_THAT(w, HasSubstr("at its peak the neck is at a hard joint limit: neck_lower_lateral (22.5 deg)"));
  EXPECT_LT(s["hic15_t2_s"].get<double>() - s["hic15_t1_s"].get<double>(), 1e-3);
  fs::remove_all(r.dir);
}

// A run stopped from outside (a signal in the CLI) ends in error termination with the reason, and keeps the CSV
// rows written so far.
TEST(ImpactRun, InterruptedRunKeepsItsFilesAndSaysWhy) {
  const auto r = run("standing.yaml", {"simulation.duration_s=0.2"}, "interrupt", [](double t) { return t < 0.05; });
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.summary["status"], "error termination");
  EXPECT_THAT(r.summary["reason"].get<std::string>(), HasSubstr("interrupted by a signal at t = 0.05"));
  const auto traj = ped::csv::read((r.dir / "trajectories.csv").string());
  EXPECT_EQ(traj.rows(), 51u);
  fs::remove_all(r.dir);
}

// Bad input found while building (a vehicle that cannot reach the pedestrian) is an InputError before any step.
TEST(ImpactRun, VehicleThatMissesThePedestrianIsAnInputError) {
  const Scenario s = load_scenario(std::string(PED_SOURCE_DIR) + "/scenarios/paper-fcr-20kmh.yaml",
                                   {"vehicle.lateral_offset_m=1.9"});
  const auto dir = fs::temp_directory_path() / fmt::format("ped_run_miss_{}", ::getpid());
  try {
    ped::output::RunDirectory out(dir.string(), "run");
    run_scenario(s, &out);
    FAIL() << "expected InputError";
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("vehicle 'fcr': it does not reach the pedestrian at vehicle.lateral_offset_m = 1.9 m"));
  }
  fs::remove_all(dir);
}
