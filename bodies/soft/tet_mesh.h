// Structured tetrahedral meshes swept along a centre line, and tetrahedron quality measures.
//
// Cross-section grid: the (c+1) x (c+1) nodes of a square grid on [-1, 1]^2 mapped onto the unit disc with
// the elliptical grid mapping x = u sqrt(1 - v^2/2), y = v sqrt(1 - u^2/2) (Fong 2015, "Analytical methods
// for squaring the disc", arXiv:1509.06344), then scaled to an ellipse with semi-axes (a, b) along the section
// frame's normal n and binormal b. Consecutive sections are joined by hexahedral cells, each split into the
// 6 Kuhn (Freudenthal) tetrahedra along a main diagonal; the cell axes are mirrored in the outer half of the
// grid so that corner cells are cut through the section corner (no slivers). A mirror depends only on its own
// axis index, so face diagonals of neighbouring cells match (conforming mesh); every hexahedron edge is a mesh
// edge.
// Node (i, j, k): grid column i, row j, section k; index = k (c+1)^2 + j (c+1) + i.
//
// Quality measure (stated bound in docs/soft-muscles.md): aspect ratio gamma = L_max / (2 sqrt(6) r_in)
// with L_max the longest edge and r_in the inradius (3 V / sum of face areas); gamma = 1 for the regular
// tetrahedron, 1.71 for a Kuhn tetrahedron of a cube, growing without bound as a tetrahedron flattens.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace ped::bodies::soft {

using Vec2 = Eigen::Vector2d;

struct TetMesh {
  std::vector<Eigen::Vector3d> nodes;        ///< [m]
  std::vector<std::array<int, 4>> tets;      ///< positively oriented
};

/// Signed volume (b-a).((c-a)x(d-a))/6 [m^3]; > 0 for a positively oriented tetrahedron.
double tet_volume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& d);
/// Smallest of the four altitudes h_i = 3 V / A_i (A_i the face opposite vertex i) [m].
double tet_min_altitude(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                        const Eigen::Vector3d& d);
/// Aspect ratio gamma = L_max / (2 sqrt(6) r_in) [-] (1 = regular). Infinite for a degenerate tetrahedron.
double tet_aspect_ratio(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                        const Eigen::Vector3d& d);

/// Per-tetrahedron helpers on a mesh.
double tet_volume(const TetMesh& m, int t);
double tet_min_altitude(const TetMesh& m, int t);
double tet_aspect_ratio(const TetMesh& m, int t);
Eigen::Vector3d tet_centroid(const TetMesh& m, int t);

/// The boundary of a tetrahedral mesh: every face that belongs to exactly one tetrahedron, as node triples
/// ordered so that (b - a) x (c - a) points out of the mesh (tetrahedra positively oriented). Sorted by node
/// indices (deterministic).
std::vector<std::array<int, 3>> boundary_triangles(const std::vector<std::array<int, 4>>& tets);

/// The (c+1)^2 grid points of the unit disc (elliptical grid mapping), index j (c+1) + i. Requires c >= 1.
std::vector<Vec2> unit_disc_grid(int cells);
/// Area of the polygon through the boundary grid points of unit_disc_grid(cells) [-] (< pi).
double unit_disc_grid_area(int cells);
/// Share of the section area of each grid point (the quarter areas of the grid cells around it); sums to 1.
std::vector<double> unit_disc_grid_weights(int cells);

/// One cross-section of a sweep: centre, unit normal n and binormal b (t = n x b is the sweep direction)
/// and the semi-axes along n and b [m].
struct SweepSection {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d n = Eigen::Vector3d::UnitX();
  Eigen::Vector3d b = Eigen::Vector3d::UnitY();
  double semi_n = 0.0;
  double semi_b = 0.0;
};

struct SweptMesh {
  TetMesh mesh;
  int cells = 0;                ///< c: cells per cross-section side
  int layers = 0;               ///< hexahedral layers (= sections - 1)
  std::vector<int> tet_layer;   ///< layer of each tetrahedron
  int node(int i, int j, int k) const { return (k * (cells + 1) + j) * (cells + 1) + i; }
  int nodes_per_section() const { return (cells + 1) * (cells + 1); }
};

/// Sweeps the sections (at least 2) into a tetrahedral mesh of 6 (sections-1) c^2 tetrahedra. Throws
/// NumericalError if a tetrahedron comes out with non-positive volume (sections folding over each other).
SweptMesh sweep_mesh(const std::vector<SweepSection>& sections, int cells);

}  // namespace ped::bodies::soft
