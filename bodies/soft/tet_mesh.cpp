#include "bodies/soft/tet_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "engine/core/error.h"

namespace ped::bodies::soft {

using Vec3 = Eigen::Vector3d;

double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

namespace {
double tri_area(const Vec3& a, const Vec3& b, const Vec3& c) { return 0.5 * (b - a).cross(c - a).norm(); }
}  // namespace

double tet_min_altitude(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double V = std::abs(tet_volume(a, b, c, d));
  const double A[4] = {tri_area(b, c, d), tri_area(a, c, d), tri_area(a, b, d), tri_area(a, b, c)};
  const double Amax = *std::max_element(A, A + 4);
  return Amax > 0.0 ? 3.0 * V / Amax : 0.0;
}

double tet_aspect_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double V = std::abs(tet_volume(a, b, c, d));
  const double S = tri_area(b, c, d) + tri_area(a, c, d) + tri_area(a, b, d) + tri_area(a, b, c);
  const double L = std::max({(a - b).norm(), (a - c).norm(), (a - d).norm(), (b - c).norm(), (b - d).norm(),
                             (c - d).norm()});
  if (V <= 0.0 || S <= 0.0) return std::numeric_limits<double>::infinity();
  const double r_in = 3.0 * V / S;
  return L / (2.0 * std::sqrt(6.0) * r_in);
}

double tet_volume(const TetMesh& m, int t) {
  const auto& T = m.tets[static_cast<std::size_t>(t)];
  return tet_volume(m.nodes[T[0]], m.nodes[T[1]], m.nodes[T[2]], m.nodes[T[3]]);
}
double tet_min_altitude(const TetMesh& m, int t) {
  const auto& T = m.tets[static_cast<std::size_t>(t)];
  return tet_min_altitude(m.nodes[T[0]], m.nodes[T[1]], m.nodes[T[2]], m.nodes[T[3]]);
}
double tet_aspect_ratio(const TetMesh& m, int t) {
  const auto& T = m.tets[static_cast<std::size_t>(t)];
  return tet_aspect_ratio(m.nodes[T[0]], m.nodes[T[1]], m.nodes[T[2]], m.nodes[T[3]]);
}
Vec3 tet_centroid(const TetMesh& m, int t) {
  const auto& T = m.tets[static_cast<std::size_t>(t)];
  return 0.25 * (m.nodes[T[0]] + m.nodes[T[1]] + m.nodes[T[2]] + m.nodes[T[3]]);
}

std::vector<Vec2> unit_disc_grid(int c) {
  require(c >= 1, "cross-section grid", "cross_section_cells", ">= 1", c);
  std::vector<Vec2> g;
  g.reserve(static_cast<std::size_t>((c + 1) * (c + 1)));
  for (int j = 0; j <= c; ++j)
    for (int i = 0; i <= c; ++i) {
      const double u = -1.0 + 2.0 * i / c;
      const double v = -1.0 + 2.0 * j / c;
      g.emplace_back(u * std::sqrt(1.0 - 0.5 * v * v), v * std::sqrt(1.0 - 0.5 * u * u));
    }
  return g;
}

namespace {
double quad_area(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  // Shoelace formula of the quadrilateral a-b-c-d (counter-clockwise positive).
  return 0.5 * ((a.x() * b.y() - b.x() * a.y()) + (b.x() * c.y() - c.x() * b.y()) + (c.x() * d.y() - d.x() * c.y()) +
                (d.x() * a.y() - a.x() * d.y()));
}
}  // namespace

double unit_disc_grid_area(int c) {
  const auto g = unit_disc_grid(c);
  const auto at = [&](int i, int j) { return g[static_cast<std::size_t>(j * (c + 1) + i)]; };
  double A = 0.0;
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < c; ++i) A += quad_area(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  return A;
}

std::vector<double> unit_disc_grid_weights(int c) {
  const auto g = unit_disc_grid(c);
  const auto idx = [&](int i, int j) { return static_cast<std::size_t>(j * (c + 1) + i); };
  std::vector<double> w(g.size(), 0.0);
  double total = 0.0;
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < c; ++i) {
      const double A = quad_area(g[idx(i, j)], g[idx(i + 1, j)], g[idx(i + 1, j + 1)], g[idx(i, j + 1)]);
      w[idx(i, j)] += A / 4;
      w[idx(i + 1, j)] += A / 4;
      w[idx(i + 1, j + 1)] += A / 4;
      w[idx(i, j + 1)] += A / 4;
      total += A;
    }
  for (double& x : w) x /= total;
  return w;
}

SweptMesh sweep_mesh(const std::vector<SweepSection>& sections, int c) {
  require(sections.size() >= 2, "sweep", "number of sections", ">= 2", static_cast<double>(sections.size()));
  const auto grid = unit_disc_grid(c);
  SweptMesh out;
  out.cells = c;
  out.layers = static_cast<int>(sections.size()) - 1;
  auto& nodes = out.mesh.nodes;
  nodes.reserve(sections.size() * grid.size());
  for (const auto& s : sections)
    for (const auto& g : grid) nodes.push_back(s.centre + g.x() * s.semi_n * s.n + g.y() * s.semi_b * s.b);
  // Kuhn tetrahedra of the unit cube: paths 000 -> e_p0 -> e_p0 + e_p1 -> 111 for the six permutations p.
  // The cell's local axes are mirrored in the outer half of the grid (i >= (c+1)/2, j >= (c+1)/2), so the main
  // diagonal of every corner cell runs through the section's corner node: without it, two of the four corner
  // cells would be cut along their short diagonal into a flat sliver (the mapped corner angle is ~150 deg).
  // A mirror depends only on its own axis' index, so faces shared by two cells get the same diagonal
  // (conforming). Each mirror flips the orientation, corrected by swapping two vertices.
  static const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  static const bool even[6] = {true, true, true, false, false, false};
  const int half = (c + 1) / 2;
  auto& tets = out.mesh.tets;
  tets.reserve(static_cast<std::size_t>(6 * out.layers * c * c));
  for (int k = 0; k < out.layers; ++k)
    for (int j = 0; j < c; ++j)
      for (int i = 0; i < c; ++i) {
        const bool fi = i >= half, fj = j >= half;
        for (int p = 0; p < 6; ++p) {
          int off[3] = {0, 0, 0};
          const auto corner = [&]() {
            const int a = fi ? 1 - off[0] : off[0];
            const int b = fj ? 1 - off[1] : off[1];
            return out.node(i + a, j + b, k + off[2]);
          };
          std::array<int, 4> T{};
          T[0] = corner();
          for (int step = 0; step < 3; ++step) {
            off[perms[p][step]] = 1;
            T[static_cast<std::size_t>(step + 1)] = corner();
          }
          const bool positive = even[p] == (fi == fj);  // parity of permutation times the mirrors
          if (!positive) std::swap(T[2], T[3]);
          tets.push_back(T);
          out.tet_layer.push_back(k);
        }
      }
  for (std::size_t t = 0; t < tets.size(); ++t) {
    const double V = tet_volume(out.mesh, static_cast<int>(t));
    if (!(V > 0.0))
      throw NumericalError(fmt::format("sweep: tetrahedron {} (layer {}) has volume {:g} m^3 <= 0: the cross-sections "
                                       "fold over each other (centre line too curved for the section size)",
                                       t, out.tet_layer[t], V));
  }
  return out;
}

std::vector<std::array<int, 3>> boundary_triangles(const std::vector<std::array<int, 4>>& tets) {
  // Faces of a positively oriented tetrahedron (0, 1, 2, 3) with outward normals by the right-hand rule.
  static constexpr int kFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> faces;  // sorted nodes -> (count, oriented)
  for (const auto& t : tets)
    for (const auto& f : kFaces) {
      const std::array<int, 3> tri{t[static_cast<std::size_t>(f[0])], t[static_cast<std::size_t>(f[1])],
                                   t[static_cast<std::size_t>(f[2])]};
      auto key = tri;
      std::sort(key.begin(), key.end());
      auto& e = faces[key];
      ++e.first;
      e.second = tri;
    }
  std::vector<std::array<int, 3>> out;
  for (const auto& [key, e] : faces)
    if (e.first == 1) out.push_back(e.second);
  return out;
}

}  // namespace ped::bodies::soft
