// The scenario run's behaviour (unit tier): the VTK series read back by meshio, soft muscles refused on ode, an
// interrupted run that keeps its files and says why, a vehicle that misses the pedestrian.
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
#include "tests/scenarios/run_fixture.h"
#include "tests/test_tmpdir.h"

using ::testing::HasSubstr;
namespace fs = std::filesystem;
using namespace ped::scenarios;

using test::read_json;
using test::run;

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


// A run stopped from outside (a signal in the CLI) ends in error termination with the reason, and keeps the CSV
// rows written so far.
TEST(ImpactRun, InterruptedRunKeepsItsFilesAndSaysWhy) {
  const auto r = run("standing.yaml", {"simulation.duration_s=0.2"}, "interrupt", [](double t) { return t < 0.05; });
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.summary["status"], "error termination");
  EXPECT_THAT(r.summary["reason"].get<std::string>(), HasSubstr("interrupted by a signal at t = 0.05"));
  const auto traj = ped::csv::read((r.dir / "trajectories.csv").string());
  EXPECT_EQ(traj.rows(), 51u);
}


// Bad input found while building (a vehicle that cannot reach the pedestrian) is an InputError before any step.
TEST(ImpactRun, VehicleThatMissesThePedestrianIsAnInputError) {
  const Scenario s = load_scenario(std::string(PED_SOURCE_DIR) + "/scenarios/paper-fcr-20kmh.yaml",
                                   {"vehicle.lateral_offset_m=1.9"});
  const ped::test::TempDir tmp;
  const std::string dir = tmp / "run";
  try {
    ped::output::run_in_directory(dir, "run", [&](ped::output::RunDirectory& out) { return run_scenario(s, &out).reason; });
    FAIL() << "expected InputError";
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("vehicle 'fcr': it does not reach the pedestrian at vehicle.lateral_offset_m = 1.9 m"));
  }
  // Nothing was simulated; the run directory says why.
  EXPECT_EQ(read_json(dir + "/summary.json")["reason"],
            "bad input: vehicle 'fcr': it does not reach the pedestrian at vehicle.lateral_offset_m = 1.9 m (no zone "
            "touches the body even 0.5 m past the pelvis)");
  EXPECT_FALSE(fs::exists(dir + "/trajectories.csv"));
}
