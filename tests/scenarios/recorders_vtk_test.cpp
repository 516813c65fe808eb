// The VTK recorder (scenarios/recorders_vtk.cpp) on a real Sim in a temporary directory: frame 0 when it is built,
// then one frame every vtk_every() steps; series.pvd lists exactly those frames with their times; the bones' frame
// has the points of the tessellated collision shapes; the result counts the frames.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/recorders.h"
#include "scenarios/vtk.h"
#include "tests/scenarios/sim_fixture.h"
#include "tests/test_tmpdir.h"

using namespace ped::scenarios;
using test::kRigidOde;
using test::sample;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// (timestep, part, file) of every DataSet in series.pvd.
struct DataSet {
  double t;
  int part;
  std::string file;
};
std::vector<DataSet> datasets(const std::string& pvd) {
  std::vector<DataSet> out;
  const std::regex re("<DataSet timestep=\"([^\"]+)\" group=\"\" part=\"([0-9]+)\" file=\"([^\"]+)\"/>");
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back({std::stod((*it)[1]), std::stoi((*it)[2]), (*it)[3]});
  return out;
}

}  // namespace

TEST(VtkRecorder, FrameZeroWhenBuiltThenEveryVtkEverySteps) {
  const ped::test::TempDir tmp;
  auto sim = test::sim("standing.yaml", {"body.soft_muscles=false", "simulation.backend=ode", "output.vtk=true",
                                         "output.vtk_sample_rate_hz=2000"});
  ASSERT_EQ(sim->vtk_every(), 5);  // 2 kHz at dt = 1e-4 s
  auto rec = vtk_recorder(*sim, tmp.str(), test::quiet_log());
  EXPECT_TRUE(rec->file().empty());
  EXPECT_TRUE(rec->columns().empty());
  const fs::path dir = tmp.path() / "vtk";
  ASSERT_TRUE(fs::exists(dir / "series.pvd"));
  auto ds = datasets(read_text(dir / "series.pvd"));
  ASSERT_EQ(ds.size(), 2u);  // frame 0 of both parts, at construction
  EXPECT_EQ(ds[0].t, 0.0);
  EXPECT_EQ(ds[0].file, "bones_000000.vtu");
  EXPECT_EQ(ds[1].file, "muscles_000000.vtu");

  // The bones' frame 0: every collision shape of every segment, tessellated at its pose.
  int points = 0;
  for (auto b : sim->body.bodies)
    for (const auto& shape : sim->world->body_desc(b).shapes)
      points += vtk::tessellate(shape, sim->world->pose(b)).point_count();
  EXPECT_NE(read_text(dir / "bones_000000.vtu").find("NumberOfPoints=\"" + std::to_string(points) + "\""),
            std::string::npos);

  std::vector<double> frame_times{0.0};
  for (int n = 1; n <= 12; ++n) {
    test::step(*sim);
    rec->on_step(*sim);
    if (n % 5 == 0) frame_times.push_back(sim->world->time());
    std::vector<double> row;
    SampleFrame f(*sim, sim->world->time());
    rec->on_sample(*sim, f, row);
    EXPECT_TRUE(row.empty());
  }
  ASSERT_EQ(frame_times.size(), 3u);  // steps 0, 5, 10
  ds = datasets(read_text(dir / "series.pvd"));
  ASSERT_EQ(ds.size(), 6u);
  for (std::size_t f = 0; f < 3; ++f)
    for (int part = 0; part < 2; ++part) {
      const auto& d = ds[2 * f + static_cast<std::size_t>(part)];
      EXPECT_NEAR(d.t, frame_times[f], 1e-12) << f;
      EXPECT_EQ(d.part, part);
      char name[64];
      std::snprintf(name, sizeof name, "%s_%06zu.vtu", part == 0 ? "bones" : "muscles", f);
      EXPECT_EQ(d.file, name);
      EXPECT_TRUE(fs::exists(dir / name)) << name;
    }
  EXPECT_FALSE(fs::exists(dir / "bones_000003.vtu"));

  RunResult r;
  rec->finish(*sim, r);
  ASSERT_TRUE(r.run.vtk_frames.has_value());
  EXPECT_EQ(*r.run.vtk_frames, 3);
}
