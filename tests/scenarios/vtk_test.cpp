// VTK time series (scenarios/vtk.h): the base64 encoder against RFC 4648 vectors, Mesh validation messages,
// the tessellated collision shapes (closed, outward, volume against the analytic value), and a 3-frame Series
// read back independently by tests/scenarios/check_vtk.py (xml.etree + meshio, Debian python3-meshio).
#include "scenarios/vtk.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>

#include "engine/core/error.h"

using ::testing::HasSubstr;
namespace fs = std::filesystem;
using ped::engine::Pose;
using ped::engine::Quat;
using ped::engine::Shape;
using ped::engine::Vec3;
using namespace ped::scenarios::vtk;

namespace {

std::string b64(std::string_view s) {
  return base64_encode({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()});
}

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ped::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("ped_vtk_") + info->test_suite_name() + "_" + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// A valid mesh: 5 points, two tetrahedra sharing the face (0, 1, 2).
Mesh two_tets() {
  Mesh m;
  m.add_tets({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}}, {{0, 1, 2, 3}, {0, 2, 1, 4}});
  return m;
}

// ---- surface checks -----------------------------------------------------------------------------------

struct SurfaceStats {
  int triangles = 0;
  int non_triangles = 0;
  int bad_edges = 0;     ///< undirected edges not shared by exactly two triangles
  int flipped = 0;       ///< directed edges used twice (inconsistent orientation)
  double volume = 0.0;   ///< signed enclosed volume [m^3] (> 0: outward)
};

SurfaceStats surface(const Mesh& m) {
  SurfaceStats s;
  std::map<std::pair<int, int>, int> undirected, directed;
  int begin = 0;
  for (int c = 0; c < m.cell_count(); ++c) {
    const int end = m.offsets[c];
    if (m.types[c] != kTriangle || end - begin != 3) {
      ++s.non_triangles;
      begin = end;
      continue;
    }
    ++s.triangles;
    const int v[3] = {m.connectivity[begin], m.connectivity[begin + 1], m.connectivity[begin + 2]};
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3];
      ++undirected[{std::min(a, b), std::max(a, b)}];
      ++directed[{a, b}];
    }
    s.volume += m.points[v[0]].dot(m.points[v[1]].cross(m.points[v[2]])) / 6.0;
    begin = end;
  }
  for (const auto& [e, n] : undirected) s.bad_edges += n != 2;
  for (const auto& [e, n] : directed) s.flipped += n != 1;
  return s;
}

/// An arbitrary body pose and shape pose, so the volume check also covers the transform.
const Pose kX_WB = Pose::from(Vec3(1.5, -0.4, 0.9), Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, -0.5).normalized())));
const Pose kX_BS = Pose::from(Vec3(0.02, 0.03, -0.1), Quat(Eigen::AngleAxisd(-1.1, Vec3(0.3, -1, 0.2).normalized())));

void expect_closed_outward(const Mesh& m, const std::string& what) {
  m.validate(what);
  const SurfaceStats s = surface(m);
  EXPECT_EQ(s.non_triangles, 0) << what;
  EXPECT_GT(s.triangles, 0) << what;
  EXPECT_EQ(s.bad_edges, 0) << what << ": every edge must be shared by exactly two triangles";
  EXPECT_EQ(s.flipped, 0) << what << ": neighbouring triangles must be oriented consistently";
  EXPECT_GT(s.volume, 0) << what << ": outward normals";
}

}  // namespace

// ---- base64 -----------------------------------------------------------------------------------------------

TEST(Base64, Rfc4648Vectors) {
  EXPECT_EQ(b64(""), "");
  EXPECT_EQ(b64("f"), "Zg==");
  EXPECT_EQ(b64("fo"), "Zm8=");
  EXPECT_EQ(b64("foo"), "Zm9v");
  EXPECT_EQ(b64("foob"), "Zm9vYg==");
  EXPECT_EQ(b64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(b64("foobar"), "Zm9vYmFy");
}

TEST(Base64, AllByteValuesAndAppend) {
  const std::uint8_t hi[] = {0xff, 0xfe, 0x00, 0x3e, 0x3f};
  EXPECT_EQ(base64_encode(hi), "//4APj8=");  // uses '+' / '/' positions 62, 63 and a zero byte
  std::string out = "<x>";
  base64_append(out, {reinterpret_cast<const std::uint8_t*>("foo"), 3});
  EXPECT_EQ(out, "<x>Zm9v");
}

// ---- Mesh ---------------------------------------------------------------------------------------------------

TEST(VtkMesh, BuildersFillVtkLayout) {
  Mesh m = two_tets();
  EXPECT_EQ(m.point_count(), 5);
  EXPECT_EQ(m.cell_count(), 2);
  EXPECT_EQ(m.offsets, (std::vector<int>{4, 8}));
  EXPECT_EQ(m.types, (std::vector<std::uint8_t>{kTetra, kTetra}));
  m.add_triangles({{0, 0, 2}, {1, 0, 2}, {0, 1, 2}}, {{0, 1, 2}});
  m.add_lines({{5, 5, 5}, {6, 5, 5}}, {{0, 1}});
  EXPECT_EQ(m.connectivity, (std::vector<int>{0, 1, 2, 3, 0, 2, 1, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(m.offsets, (std::vector<int>{4, 8, 11, 13}));
  EXPECT_EQ(m.types, (std::vector<std::uint8_t>{kTetra, kTetra, kTriangle, kLine}));
  EXPECT_NO_THROW(m.validate());
}

TEST(VtkMesh, AppendOffsetsIndicesAndFillsMissingArraysWithNaN) {
  Mesh a = two_tets();
  a.cell_scalars["zone"] = {1, 2};
  a.point_vectors["v_mps"] = std::vector<Vec3>(5, Vec3(1, 2, 3));
  Mesh b;
  b.add_triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 2, 1}});
  b.point_scalars["p_Pa"] = {7, 8, 9};
  b.cell_scalars["zone"] = {5};
  a.append(b);
  EXPECT_NO_THROW(a.validate());
  EXPECT_EQ(a.point_count(), 8);
  EXPECT_EQ(a.cell_count(), 3);
  EXPECT_EQ(std::vector<int>(a.connectivity.begin() + 8, a.connectivity.end()), (std::vector<int>{5, 7, 6}));
  EXPECT_EQ(a.offsets, (std::vector<int>{4, 8, 11}));
  EXPECT_EQ(a.cell_scalars["zone"], (std::vector<double>{1, 2, 5}));
  ASSERT_EQ(a.point_scalars["p_Pa"].size(), 8u);
  EXPECT_TRUE(std::isnan(a.point_scalars["p_Pa"][0]));
  EXPECT_EQ(a.point_scalars["p_Pa"][7], 9);
  ASSERT_EQ(a.point_vectors["v_mps"].size(), 8u);
  EXPECT_EQ(a.point_vectors["v_mps"][4], Vec3(1, 2, 3));
  EXPECT_TRUE(std::isnan(a.point_vectors["v_mps"][5].x()));

  Mesh twice = two_tets();
  twice.append(twice);
  EXPECT_EQ(twice.point_count(), 10);
  EXPECT_EQ(twice.connectivity.back(), 9);
  EXPECT_NO_THROW(twice.validate());
}

TEST(VtkMesh, ValidateNamesTheArrayAndTheSizes) {
  {
    Mesh m = two_tets();
    m.types.pop_back();
    EXPECT_EQ(error_of([&] { m.validate(); }), "vtk mesh: offsets has 2 entries but types has 1 (one per cell each)");
  }
  {
    Mesh m = two_tets();
    m.connectivity.pop_back();
    EXPECT_EQ(error_of([&] { m.validate("vtk part 'soft'"); }),
              "vtk part 'soft': the last offset is 8 but connectivity has 7 entries");
  }
  {
    Mesh m = two_tets();
    m.connectivity[6] = 5;
    EXPECT_EQ(error_of([&] { m.validate(); }),
              "vtk mesh: connectivity[6] = 5 is out of range: the mesh has 5 points (indices 0 to 4)");
    m.connectivity[6] = -1;
    EXPECT_THAT(error_of([&] { m.validate(); }), HasSubstr("connectivity[6] = -1 is out of range"));
  }
  {
    Mesh m = two_tets();
    m.point_scalars["speed_mps"] = {1, 2, 3, 4};
    EXPECT_EQ(error_of([&] { m.validate(); }),
              "vtk mesh: point scalar 'speed_mps' has 4 values but the mesh has 5 points");
  }
  {
    Mesh m = two_tets();
    m.cell_scalars["zone"] = {1, 2, 3};
    EXPECT_EQ(error_of([&] { m.validate(); }), "vtk mesh: cell scalar 'zone' has 3 values but the mesh has 2 cells");
  }
  {
    Mesh m = two_tets();
    m.point_vectors["v_mps"] = std::vector<Vec3>(6, Vec3::Zero());
    EXPECT_EQ(error_of([&] { m.validate(); }),
              "vtk mesh: point vector 'v_mps' has 6 values but the mesh has 5 points");
    m.point_vectors.clear();
    m.point_vectors[""] = std::vector<Vec3>(5, Vec3::Zero());
    EXPECT_EQ(error_of([&] { m.validate(); }), "vtk mesh: a point vector has an empty name");
  }
  {
    Mesh m = two_tets();
    m.types[1] = kTriangle;
    EXPECT_EQ(error_of([&] { m.validate(); }), "vtk mesh: cell 1 of VTK type 5 has 4 nodes, expected 3");
    m.types[1] = 7;
    EXPECT_EQ(error_of([&] { m.validate(); }),
              "vtk mesh: cell 1 has the unknown VTK cell type 7 (known: 1, 3, 5, 9, 10, 12)");
  }
  {
    Mesh m = two_tets();
    m.offsets = {9, 8};  // the last offset matches connectivity, the first is beyond it
    EXPECT_EQ(error_of([&] { m.validate(); }), "vtk mesh: offsets decrease at cell 1 (8 after 9)");
  }
  {
    Mesh bad = two_tets();
    bad.cell_scalars["zone"] = {1};
    Mesh m = two_tets();
    EXPECT_EQ(error_of([&] { m.append(bad); }),
              "vtk mesh (appended): cell scalar 'zone' has 1 values but the mesh has 2 cells");
  }
}

// ---- tessellation -------------------------------------------------------------------------------------------

TEST(VtkTessellate, SphereClosedOutwardOnTheSurfaceAndVolume) {
  const double r = 0.1;
  const Vec3 c_W = (kX_WB * kX_BS).position;
  for (int segments : {16, 64}) {
    const Mesh m = tessellate(Shape::sphere(r, kX_BS), kX_WB, segments);
    expect_closed_outward(m, "sphere");
    for (const Vec3& p : m.points) EXPECT_NEAR((p - c_W).norm(), r, 1e-12);
    const double v = surface(m).volume, v_exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    // inscribed: below the analytic volume; 16 segments (8 bands): -6.3 %; 64 segments (32 bands): -0.40 %
    EXPECT_LT(v, v_exact);
    EXPECT_NEAR(v / v_exact, 1.0, segments == 16 ? 0.065 : 0.0045) << segments << " segments";
    // and exactly the volume of that polyhedron: a stack of frusta between regular n-gons (planar trapezoid sides)
    const int bands = segments / 2;
    auto ring_area = [&](double rho) { return 0.5 * segments * rho * rho * std::sin(2 * std::numbers::pi / segments); };
    double v_poly = 0;
    for (int i = 0; i < bands; ++i) {
      const double t1 = std::numbers::pi * i / bands, t2 = std::numbers::pi * (i + 1) / bands;
      const double a1 = ring_area(r * std::sin(t1)), a2 = ring_area(r * std::sin(t2));
      v_poly += r * (std::cos(t1) - std::cos(t2)) / 3 * (a1 + a2 + std::sqrt(a1 * a2));
    }
    EXPECT_NEAR(v / v_poly, 1.0, 1e-12) << segments << " segments";
    EXPECT_EQ(m.point_count(), 2 + segments * (segments / 2 - 1));
  }
}

TEST(VtkTessellate, CapsuleClosedOutwardAndVolume) {
  const double r = 0.05, len = 0.3;
  for (double l : {len, 0.0}) {
    const Mesh m = tessellate(Shape::capsule(r, l, kX_BS), kX_WB, 32);
    expect_closed_outward(m, "capsule");
    const double v = surface(m).volume;
    const double v_exact = std::numbers::pi * r * r * l + 4.0 / 3.0 * std::numbers::pi * r * r * r;
    EXPECT_LT(v, v_exact);
    EXPECT_NEAR(v / v_exact, 1.0, l > 0 ? 0.009 : 0.017) << "length " << l;  // 32 segments: -0.81 %, -1.6 % (a sphere)
  }
  // the axis is z of the shape frame: the extreme points along it are the hemisphere poles
  const Mesh m = tessellate(Shape::capsule(r, len), Pose{}, 16);
  double zmax = -1, rmax = 0;
  for (const Vec3& p : m.points) {
    zmax = std::max(zmax, p.z());
    rmax = std::max(rmax, p.head<2>().norm());
  }
  EXPECT_NEAR(zmax, 0.5 * len + r, 1e-15);
  EXPECT_NEAR(rmax, r, 1e-15);
}

TEST(VtkTessellate, BoxExact) {
  const Vec3 e(0.2, 0.05, 0.11);
  const Mesh m = tessellate(Shape::box(e, kX_BS), kX_WB);
  expect_closed_outward(m, "box");
  EXPECT_EQ(m.point_count(), 8);
  EXPECT_EQ(m.cell_count(), 12);
  EXPECT_NEAR(surface(m).volume, 8 * e.prod(), 1e-15);
}

TEST(VtkTessellate, EllipsoidIsTheEngineHull) {
  const Vec3 a(0.1, 0.06, 0.04);
  const Mesh m = tessellate(Shape::ellipsoid(a, kX_BS), kX_WB);
  expect_closed_outward(m, "ellipsoid");
  EXPECT_EQ(m.point_count(), 162);  // geom::ellipsoid_points, levels 2
  const double v = surface(m).volume, v_exact = 4.0 / 3.0 * std::numbers::pi * a.prod();
  EXPECT_LT(v, v_exact);
  EXPECT_NEAR(v / v_exact, 1.0, 0.04);  // the documented 3.4 % deficit of the 162-vertex icosphere
}

TEST(VtkTessellate, ConvexHullOfCubePointsIsExact) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back((i & 1) ? 0.03 : -0.01, (i & 2) ? 0.02 : -0.02, (i & 4) ? 0.05 : 0.0);
  pts.emplace_back(0.01, 0.0, 0.025);  // interior point: not a hull vertex
  const Mesh m = tessellate(Shape::convex_hull(pts, kX_BS), kX_WB);
  expect_closed_outward(m, "convex hull");
  EXPECT_EQ(m.point_count(), 8);
  EXPECT_NEAR(surface(m).volume, 0.04 * 0.04 * 0.05, 1e-15);
}

TEST(VtkTessellate, BadShapesAreInputErrors) {
  EXPECT_EQ(error_of([] { tessellate(Shape::sphere(0.0), Pose{}); }),
            "vtk tessellate: sphere: radius must be > 0 m, got 0 m");
  EXPECT_EQ(error_of([] { tessellate(Shape::capsule(0.1, -1), Pose{}); }),
            "vtk tessellate: capsule: length must be >= 0 m, got -1 m");
  EXPECT_EQ(error_of([] { tessellate(Shape::box(Vec3(1, 0, 1)), Pose{}); }),
            "vtk tessellate: box: half_extents must be > 0 m, got (1, 0, 1) m");
  EXPECT_EQ(error_of([] { tessellate(Shape::sphere(1.0), Pose{}, 3); }),
            "vtk tessellate: segments must be >= 4, got 3");
  EXPECT_THAT(error_of([] { tessellate(Shape::convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), Pose{}); }),
              HasSubstr("vtk tessellate: convex_hull: a convex hull needs at least 4 points, got 3"));
}

// ---- Series -------------------------------------------------------------------------------------------------

namespace {

/// The python3 that has meshio ("python3" on PATH first, then Debian's /usr/bin/python3, which is the one
/// python3-meshio installs for when PATH has another interpreter first, e.g. pyenv); empty if none.
std::string python_with_meshio(std::string& why_not) {
  bool any_python = false;
  for (const std::string py : {"python3", "/usr/bin/python3"}) {
    if (std::system((py + " -c 'import sys' >/dev/null 2>&1").c_str()) != 0) continue;
    any_python = true;
    if (std::system((py + " -c 'import meshio, numpy' >/dev/null 2>&1").c_str()) == 0) return py;
  }
  why_not = any_python ? "meshio is not installed for python3 (Debian package python3-meshio; apps/quickstart.sh "
                         "installs it)"
                       : "python3 is not installed";
  return {};
}

int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128; }

}  // namespace

class VtkSeries : public TempDir {};

TEST_F(VtkSeries, ThreeFramesReadBackByMeshio) {
  const fs::path out = dir_ / "vtk";
  Series series(out, {"soft", "bones"});
  EXPECT_EQ(series.frames(), 0);
  EXPECT_THAT(read_text(series.pvd_path()), HasSubstr("<Collection>\n  </Collection>"));  // valid before frame 0

  nlohmann::json datasets = nlohmann::json::array();
  const double times[3] = {0.0, 0.005, 0.0125};
  for (int f = 0; f < 3; ++f) {
    Mesh soft = two_tets();
    for (Vec3& p : soft.points) p += Vec3(0.01 * f, -0.5, 1.0 / 3.0);  // non-trivial doubles
    soft.cell_scalars["zone"] = {1.0, 2.5 + f};
    soft.point_scalars["speed_mps"] = {0, 1, 2, 3, 4.25 * f};
    soft.point_vectors["v_mps"] = std::vector<Vec3>(5, Vec3(0.1 * f, -2, 3e-7));

    Mesh bones = tessellate(Shape::box(Vec3(0.1, 0.2, 0.3)), Pose::from(Vec3(0, 0, 0.1 * f)));
    bones.cell_scalars["body"] = std::vector<double>(static_cast<std::size_t>(bones.cell_count()), 0.0);
    Mesh head = tessellate(Shape::sphere(0.08), kX_WB, 12);
    head.cell_scalars["body"] = std::vector<double>(static_cast<std::size_t>(head.cell_count()), 7.0);
    bones.append(head);

    series.write(times[f], {soft, bones});
    EXPECT_EQ(series.frames(), f + 1);

    const Vec3 ps = soft.points[4], pb = bones.points[5];  // both move from frame to frame
    datasets.push_back({{"file", series.file_name(0, f)},
                        {"timestep", times[f]},
                        {"part", 0},
                        {"points", 5},
                        {"cells", {{"tetra", 2}}},
                        {"point", {{"index", 4}, {"xyz", {ps.x(), ps.y(), ps.z()}}}},
                        {"cell_data", {{"name", "zone"}, {"index", 1}, {"value", 2.5 + f}}},
                        {"point_data", {{"name", "speed_mps"}, {"index", 4}, {"value", 4.25 * f}}},
                        {"point_vector", {{"name", "v_mps"}, {"index", 2}, {"value", {0.1 * f, -2.0, 3e-7}}}}});
    datasets.push_back({{"file", series.file_name(1, f)},
                        {"timestep", times[f]},
                        {"part", 1},
                        {"points", bones.point_count()},
                        {"cells", {{"triangle", bones.cell_count()}}},
                        {"point", {{"index", 5}, {"xyz", {pb.x(), pb.y(), pb.z()}}}},
                        {"cell_data", {{"name", "body"}, {"index", bones.cell_count() - 1}, {"value", 7.0}}}});
  }
  EXPECT_EQ(series.file_name(1, 2), "bones_000002.vtu");
  for (const char* f : {"soft_000000.vtu", "bones_000000.vtu", "soft_000002.vtu", "bones_000002.vtu", "series.pvd"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_FALSE(fs::exists(out / "series.pvd.tmp"));
  const std::string pvd = read_text(series.pvd_path());
  EXPECT_THAT(pvd, HasSubstr("<DataSet timestep=\"0.0125\" group=\"\" part=\"1\" file=\"bones_000002.vtu\"/>"));
  const std::string vtu = read_text(out / "soft_000001.vtu");
  EXPECT_THAT(vtu, HasSubstr("version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\""));
  EXPECT_THAT(vtu, HasSubstr("<DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"binary\">"));
  EXPECT_THAT(vtu, HasSubstr("<DataArray type=\"Int64\" Name=\"connectivity\" format=\"binary\">"));
  EXPECT_THAT(vtu, ::testing::Not(HasSubstr("ascii")));

  std::ofstream(out / "expected.json") << nlohmann::json{{"datasets", datasets}}.dump(1);

  std::string why_not;
  const std::string py = python_with_meshio(why_not);
  if (py.empty()) GTEST_SKIP() << "the meshio read-back needs python3 with meshio: " << why_not;
  const std::string cmd = py + " " + PED_CHECK_VTK_PY + " " + out.string();
  std::cout << "running: " << cmd << std::endl;
  EXPECT_EQ(exit_code(std::system(cmd.c_str())), 0) << cmd;
}

TEST_F(VtkSeries, InputErrorsNameThePartOrThePath) {
  EXPECT_EQ(error_of([&] { Series(dir_, {"bones", "bones"}); }),
            fmt::format("vtk series '{}': part name 'bones' is given twice", dir_.string()));
  EXPECT_EQ(error_of([&] { Series(dir_, {"soft muscles"}); }),
            fmt::format("vtk series '{}': part name 'soft muscles' must be non-empty and use only letters, digits, "
                        "'_' and '-'", dir_.string()));
  std::ofstream(dir_ / "a_file") << "x";
  EXPECT_THAT(error_of([&] { Series(dir_ / "a_file", {"bones"}); }),
              HasSubstr(fmt::format("vtk: cannot create the directory '{}'", (dir_ / "a_file").string())));

  Series s(dir_ / "vtk", {"soft", "bones"});
  EXPECT_EQ(error_of([&] { s.write(0.0, {two_tets()}); }),
            fmt::format("vtk series '{}': write() got 1 meshes for 2 parts (soft, bones)", (dir_ / "vtk").string()));
  Mesh bad = two_tets();
  bad.cell_scalars["zone"] = {1};
  EXPECT_EQ(error_of([&] { s.write(0.0, {two_tets(), bad}); }),
            "vtk part 'bones': cell scalar 'zone' has 1 values but the mesh has 2 cells");
  EXPECT_THAT(error_of([&] { s.write(std::nan(""), {two_tets(), two_tets()}); }),
              HasSubstr("frame time must be finite, got nan s"));
  EXPECT_EQ(s.frames(), 0);

  s.write(0.0, {two_tets(), two_tets()});
  // frame 1 cannot be written: a directory is in the way of its file. The error names the path; the collection
  // still lists frame 0 only.
  fs::create_directories(dir_ / "vtk" / "bones_000001.vtu");
  EXPECT_THAT(error_of([&] { s.write(0.001, {two_tets(), two_tets()}); }),
              HasSubstr(fmt::format("vtk: cannot write '{}'", (dir_ / "vtk" / "bones_000001.vtu").string())));
  EXPECT_EQ(s.frames(), 1);
  const std::string pvd = read_text(s.pvd_path());
  EXPECT_THAT(pvd, HasSubstr("file=\"bones_000000.vtu\""));
  EXPECT_THAT(pvd, ::testing::Not(HasSubstr("000001")));
}

// Not a timed assertion: writes one frame of the size of the soft leg muscles (5000 points, 13000 tetrahedra,
// one cell scalar) and prints its size and the wall time; the size is checked against the format's arithmetic.
TEST_F(VtkSeries, FrameOf5000PointsAnd13000TetsSizeReport) {
  Mesh m;
  std::vector<Vec3> pts(5000);
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = Vec3(0.001 * i, std::sin(0.01 * i), std::cos(0.02 * i));
  std::vector<std::array<int, 4>> tets(13000);
  std::uint32_t lcg = 12345;
  for (auto& t : tets)
    for (int& k : t) k = static_cast<int>((lcg = lcg * 1664525u + 1013904223u) >> 8) % 5000;
  m.add_tets(pts, tets);
  m.cell_scalars["zone"] = std::vector<double>(tets.size(), 2.0);

  Series s(dir_, {"soft"});
  const auto t0 = std::chrono::steady_clock::now();
  s.write(0.0, {m});
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto bytes = fs::file_size(dir_ / "soft_000000.vtu");
  auto b64_size = [](std::size_t raw) { return (raw + 8 + 2) / 3 * 4; };
  const std::size_t payload = b64_size(8) + b64_size(5000 * 24) + b64_size(13000 * 32) + b64_size(13000 * 8) +
                              b64_size(13000) + b64_size(13000 * 8);
  EXPECT_GE(bytes, payload);
  EXPECT_LT(bytes, payload + 2000);  // the XML markup
  std::cout << "one frame of 5000 points / 13000 tets (+1 cell scalar): " << bytes << " bytes, written in " << ms
            << " ms (series.pvd " << fs::file_size(s.pvd_path()) << " bytes)" << std::endl;
}
