// Unit tests of the swept tetrahedral mesh and the tetrahedron measures (bodies/soft/tet_mesh.h).
#include "bodies/soft/tet_mesh.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "engine/core/error.h"

using Vec3 = Eigen::Vector3d;
using namespace ped::bodies::soft;

TEST(TetMeasures, RegularKuhnAndDegenerateTetrahedra) {
  // Regular tetrahedron: aspect ratio 1, altitude sqrt(2/3) L.
  const Vec3 a(1, 1, 1), b(1, -1, -1), c(-1, 1, -1), d(-1, -1, 1);
  const double L = std::sqrt(8.0);
  EXPECT_NEAR(tet_aspect_ratio(a, b, c, d), 1.0, 1e-12);
  EXPECT_NEAR(tet_min_altitude(a, b, c, d), std::sqrt(2.0 / 3.0) * L, 1e-12);
  EXPECT_NEAR(std::abs(tet_volume(a, b, c, d)), L * L * L / (6 * std::sqrt(2.0)), 1e-12);
  // Kuhn tetrahedron of the unit cube: V = 1/6, smallest altitude 1/sqrt(2), aspect ratio
  // sqrt(3) / (2 sqrt(6) r_in) with r_in = 3V / (1/2 + 1/2 + 2 sqrt(2)/2) = 1 / (2 + 2 sqrt(2)).
  const Vec3 k0(0, 0, 0), k1(1, 0, 0), k2(1, 1, 0), k3(1, 1, 1);
  EXPECT_NEAR(tet_volume(k0, k1, k2, k3), 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(tet_min_altitude(k0, k1, k2, k3), 1.0 / std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(tet_aspect_ratio(k0, k1, k2, k3), std::sqrt(3.0) * (2 + 2 * std::sqrt(2.0)) / (2 * std::sqrt(6.0)), 1e-12);
  EXPECT_LT(tet_volume(k0, k2, k1, k3), 0.0);  // swapped vertices: negative orientation
  EXPECT_TRUE(std::isinf(tet_aspect_ratio(k0, k1, k2, Vec3(0.5, 0.5, 0))));
}

TEST(DiscGrid, PointsAreInsideTheUnitDiscWithTheBoundaryOnIt) {
  for (int c : {1, 2, 3, 5}) {
    const auto g = unit_disc_grid(c);
    ASSERT_EQ(g.size(), static_cast<std::size_t>((c + 1) * (c + 1)));
    for (int j = 0; j <= c; ++j)
      for (int i = 0; i <= c; ++i) {
        const double r = g[static_cast<std::size_t>(j * (c + 1) + i)].norm();
        const bool boundary = i == 0 || j == 0 || i == c || j == c;
        if (boundary)
          EXPECT_NEAR(r, 1.0, 1e-12);
        else
          EXPECT_LT(r, 1.0);
      }
    const auto w = unit_disc_grid_weights(c);
    double sum = 0.0;
    for (double x : w) sum += x;
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_LT(unit_disc_grid_area(c), std::numbers::pi);
  }
  // Inscribed polygon with 4c boundary vertices: area -> pi from below as c grows.
  EXPECT_NEAR(unit_disc_grid_area(1), 2.0, 1e-12);  // the inscribed square
  EXPECT_LT(std::numbers::pi - unit_disc_grid_area(8), 0.05);
  EXPECT_THROW(unit_disc_grid(0), ped::InputError);
}

namespace {

std::vector<SweepSection> straight_sections(int n, double length, double a, double b) {
  std::vector<SweepSection> s(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    s[static_cast<std::size_t>(k)].centre = Vec3(0, 0, length * k / (n - 1));
    s[static_cast<std::size_t>(k)].semi_n = a;
    s[static_cast<std::size_t>(k)].semi_b = b;
  }
  return s;
}

}  // namespace

TEST(SweepMesh, PositiveConformingTetrahedraWithTheSectionVolume) {
  for (int c : {1, 2, 3, 4}) {
    const auto sm = sweep_mesh(straight_sections(5, 0.2, 0.03, 0.02), c);
    const auto& m = sm.mesh;
    EXPECT_EQ(m.nodes.size(), static_cast<std::size_t>(5 * (c + 1) * (c + 1)));
    EXPECT_EQ(m.tets.size(), static_cast<std::size_t>(6 * 4 * c * c));
    double V = 0.0;
    for (int t = 0; t < static_cast<int>(m.tets.size()); ++t) {
      EXPECT_GT(tet_volume(m, t), 0.0);
      V += tet_volume(m, t);
    }
    // Straight prism: volume = polygon area * length exactly.
    EXPECT_NEAR(V, unit_disc_grid_area(c) * 0.03 * 0.02 * 0.2, 1e-15);
    // Conformity: every triangular face is shared by at most two tetrahedra, and interior faces by exactly two
    // (faces used once lie on the boundary: the lateral surface or the two end sections).
    std::map<std::array<int, 3>, int> faces;
    for (const auto& T : m.tets)
      for (int skip = 0; skip < 4; ++skip) {
        std::array<int, 3> f{};
        int n = 0;
        for (int v = 0; v < 4; ++v)
          if (v != skip) f[static_cast<std::size_t>(n++)] = T[static_cast<std::size_t>(v)];
        std::sort(f.begin(), f.end());
        ++faces[f];
      }
    int boundary = 0;
    for (const auto& [f, count] : faces) {
      EXPECT_LE(count, 2);
      boundary += count == 1;
    }
    // Boundary triangles: 2 per quad on the lateral surface (4c quads x 4 layers) and on the two ends (c^2 each).
    EXPECT_EQ(boundary, 2 * (4 * c * 4) + 2 * 2 * c * c) << c;
  }
}

TEST(SweepMesh, EveryHexahedronEdgeIsAMeshEdge) {
  const auto sm = sweep_mesh(straight_sections(3, 0.1, 0.02, 0.02), 3);
  std::set<std::pair<int, int>> edges;
  for (const auto& T : sm.mesh.tets)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) edges.insert(std::minmax(T[static_cast<std::size_t>(a)], T[static_cast<std::size_t>(b)]));
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j <= 3; ++j)
      for (int i = 0; i <= 3; ++i) {
        if (k < 2) {
          EXPECT_TRUE(edges.count(std::minmax(sm.node(i, j, k), sm.node(i, j, k + 1))));
        }
        if (i < 3) {
          EXPECT_TRUE(edges.count(std::minmax(sm.node(i, j, k), sm.node(i + 1, j, k))));
        }
        if (j < 3) {
          EXPECT_TRUE(edges.count(std::minmax(sm.node(i, j, k), sm.node(i, j + 1, k))));
        }
      }
}

TEST(SweepMesh, CornerCellsHaveNoSlivers) {
  // With the mirrored split, the smallest altitude of a 3x3 round section is set by the cell size, not by
  // a flat corner triangle (without the mirrors it is 0.146 R: the corner triangle's height).
  const double R = 0.03;
  const auto sm = sweep_mesh(straight_sections(2, 0.02, R, R), 3);
  double hmin = 1.0;
  for (int t = 0; t < static_cast<int>(sm.mesh.tets.size()); ++t) hmin = std::min(hmin, tet_min_altitude(sm.mesh, t));
  EXPECT_GT(hmin, 0.2 * R);
}

TEST(SweepMesh, FoldedSectionsAreANumericalError) {
  auto s = straight_sections(3, 0.1, 0.02, 0.02);
  s[1].centre.z() = 0.08;  // behind section 2
  s[2].centre.z() = 0.03;
  EXPECT_THROW(sweep_mesh(s, 2), ped::NumericalError);
  EXPECT_THROW(sweep_mesh({s[0]}, 2), ped::InputError);
}

TEST(BoundaryTriangles, ClosedOutwardSurfaceOfASweptMesh) {
  // A straight elliptic bar: the boundary is closed (every edge in exactly two triangles, once each way), its
  // outward area vectors sum to zero, and the divergence theorem gives the mesh volume: V = sum (c . A) / 3 over
  // the triangles (c the centroid, A the outward area vector).
  const auto sm = sweep_mesh(straight_sections(5, 0.2, 0.03, 0.02), 3);
  const auto& m = sm.mesh;
  const auto tris = boundary_triangles(m.tets);
  ASSERT_FALSE(tris.empty());
  // 2 end caps of 2 c^2 triangles plus the side of 4 c x 4 layers quads, 2 triangles each.
  EXPECT_EQ(tris.size(), 2u * 2 * 9 + 2u * 4 * 3 * 4);
  std::map<std::pair<int, int>, int> directed;
  Eigen::Vector3d area_sum = Eigen::Vector3d::Zero();
  double vol = 0.0;
  for (const auto& t : tris) {
    for (int e = 0; e < 3; ++e) ++directed[{t[static_cast<std::size_t>(e)], t[static_cast<std::size_t>((e + 1) % 3)]}];
    const auto &a = m.nodes[static_cast<std::size_t>(t[0])], &b = m.nodes[static_cast<std::size_t>(t[1])],
               &c = m.nodes[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d A = 0.5 * (b - a).cross(c - a);
    area_sum += A;
    vol += ((a + b + c) / 3.0).dot(A) / 3.0;
  }
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1) << e.first << "-" << e.second;
    EXPECT_EQ(directed.count({e.second, e.first}), 1u) << e.first << "-" << e.second;
  }
  EXPECT_LT(area_sum.norm(), 1e-15);
  double v_mesh = 0.0;
  for (int t = 0; t < static_cast<int>(m.tets.size()); ++t) v_mesh += tet_volume(m, t);
  EXPECT_NEAR(vol, v_mesh, 1e-12 * v_mesh);
  EXPECT_GT(vol, 0.0);  // outward, not inward
}
