// VTK time series for ParaView (`output.vtk: true`): one XML UnstructuredGrid file (.vtu) per frame and part, and
// one ParaView collection (series.pvd) that lists them with their times.
//
// File format (VTK XML, file format version 1.0): byte_order LittleEndian, header_type UInt64, every DataArray
// format="binary", i.e. the base64 encoding of [UInt64 byte count][raw little-endian values], uncompressed.
// Points are Float64, connectivity and offsets Int64, cell types UInt8, point/cell data Float64. Each .vtu
// carries the frame time in a FieldData array TimeValue (Float64, 1 value), as ParaView's own writers do.
//
// series.pvd is rewritten after every frame through a temporary file and a rename, so a run that is killed at any
// point leaves a valid collection that lists exactly the frames written completely. It is written once, empty,
// when the Series is created, so a stale collection of an earlier run in the same folder is never left behind
// (stale .vtu files of a longer earlier run stay, unlisted).
//
// Sizes: a frame of 5000 points and 13000 tetrahedra is 0.87 MB (+0.14 MB per Float64 cell scalar, +0.16 MB per
// point vector; base64 adds 1/3 to the raw bytes) and takes about 15 ms to write; the buffers are encoded directly
// (no per-value text formatting).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/api/world.h"

namespace ped::scenarios::vtk {

using engine::Vec3;

/// VTK cell types used here (vtkCellType.h).
inline constexpr std::uint8_t kVertex = 1;
inline constexpr std::uint8_t kLine = 3;
inline constexpr std::uint8_t kTriangle = 5;
inline constexpr std::uint8_t kQuad = 9;
inline constexpr std::uint8_t kTetra = 10;
inline constexpr std::uint8_t kHexahedron = 12;

/// Number of nodes of a cell of VTK type `type`, or -1 for a type this writer does not know.
int cell_size(std::uint8_t type);

/// Standard base64 (RFC 4648, alphabet A-Z a-z 0-9 + /, '=' padding, no line breaks) of `bytes`.
std::string base64_encode(std::span<const std::uint8_t> bytes);
/// Appends the base64 encoding of `bytes` to `out` (same encoding as base64_encode).
void base64_append(std::string& out, std::span<const std::uint8_t> bytes);

/// An unstructured mesh in VTK's layout: cell k has the nodes connectivity[offsets[k-1] .. offsets[k]) (offsets[-1]
/// = 0) and the type types[k]. Data arrays are keyed by name: one value (or vector) per point or per cell.
struct Mesh {
  std::vector<Vec3> points;          ///< node positions in W [m]
  std::vector<int> connectivity;     ///< node indices of all cells, cell after cell
  std::vector<int> offsets;          ///< end of each cell in connectivity (VTK offsets), non-decreasing
  std::vector<std::uint8_t> types;   ///< VTK cell type per cell: 3 line, 5 triangle, 10 tetra (see kLine ...)
  std::map<std::string, std::vector<double>> point_scalars;  ///< one value per point (unit in the name)
  std::map<std::string, std::vector<double>> cell_scalars;   ///< one value per cell (unit in the name)
  std::map<std::string, std::vector<Vec3>> point_vectors;    ///< one 3-vector per point (unit in the name)

  int point_count() const { return static_cast<int>(points.size()); }
  int cell_count() const { return static_cast<int>(types.size()); }

  /// Appends the points `pts` [m] and the triangles `tris` (indices into `pts`, counter-clockwise seen from
  /// outside for an outward normal). Data arrays are not extended: set them after adding the geometry.
  void add_triangles(const std::vector<Vec3>& pts, const std::vector<std::array<int, 3>>& tris);
  /// Appends the points `pts` [m] and the tetrahedra `tets` (indices into `pts`, positively oriented as in
  /// engine::SoftBodyDesc::tets).
  void add_tets(const std::vector<Vec3>& pts, const std::vector<std::array<int, 4>>& tets);
  /// Appends the points `pts` [m] and the line segments `lines` (indices into `pts`), e.g. 1D muscle paths.
  void add_lines(const std::vector<Vec3>& pts, const std::vector<std::array<int, 2>>& lines);
  /// Appends another mesh: its points, its cells with indices shifted by this mesh's point count, and its data
  /// arrays. An array that only one of the two meshes has is filled with NaN where the other has no values, so
  /// the result always validates. Both meshes are validated first (ped::InputError).
  void append(const Mesh& other);
  /// Throws ped::InputError naming `what`, the array and both sizes when the lengths of the arrays disagree
  /// (offsets / types, last offset / connectivity, a data array / the point or cell count), when offsets
  /// decrease, when a cell's node count does not match its type, or when an index is out of range.
  void validate(std::string_view what = "vtk mesh") const;
};

/// The surface of one collision shape in W (its pose X_WS = X_WB * s.pose), as outward-oriented (counter-clockwise
/// seen from outside), closed triangles with shared vertices:
///  * sphere: a latitude-longitude sphere with `segments` meridians and segments/2 bands;
///  * capsule (axis z of the shape frame, `length` [m] between the hemisphere centres): two such hemispheres
///    (segments/4 bands each) joined by the cylinder;
///  * box: 8 corners, 12 triangles (exact);
///  * ellipsoid, convex_hull: the convex hull of the points the engines collide with (geom::hull_points), so the
///    picture is the collision geometry; `segments` is not used.
/// Every vertex lies on the analytic surface, so the enclosed volume is below the analytic one (sphere -6.3 % at
/// 16 segments, -1.6 % at 32, -0.40 % at 64; capsule of length 6 radii -3.2 % at 16; ellipsoid -3.4 %). `X_WB` is the pose of the body in W; `segments` >= 4.
/// Throws ped::InputError for a shape with a non-positive size or fewer than 4 hull points.
Mesh tessellate(const engine::Shape& s, const engine::Pose& X_WB, int segments = 16);

/// A time series of one or more parts (e.g. "bones", "vehicle", "muscles"), one .vtu per part and frame.
class Series {
 public:
  /// Creates `dir` (and its parents) and an empty dir/series.pvd. `part_names` are used in file names
  /// (<part>_<frame 6 digits>.vtu): non-empty, distinct, letters, digits, '_' and '-' only. Throws
  /// ped::InputError naming the part or the path.
  Series(std::filesystem::path dir, std::vector<std::string> part_names);

  /// Writes frame frames() at time `t_s` [s] (finite): one mesh per part name, in the same order. Every mesh is
  /// validated first. Then series.pvd is replaced atomically. Throws ped::InputError naming the path when a file
  /// cannot be written (the frame is then not listed).
  void write(double t_s, const std::vector<Mesh>& parts);

  /// Number of frames written (and listed in series.pvd).
  int frames() const { return frames_; }
  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path pvd_path() const { return dir_ / "series.pvd"; }
  /// File name (in dir()) of part `part` at frame `frame`.
  std::string file_name(int part, int frame) const;

 private:
  void write_pvd() const;

  std::filesystem::path dir_;
  std::vector<std::string> parts_;
  int frames_ = 0;
  std::vector<double> times_;       ///< time of each frame written [s]
  std::string buffer_;              ///< the XML of one file, reused between files
  std::vector<std::uint8_t> bytes_; ///< raw little-endian bytes of one DataArray, reused
};

}  // namespace ped::scenarios::vtk
