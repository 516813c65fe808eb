// VTK time series (see vtk.h): meshes, shape tessellation, the base64 encoder and the .vtu / .pvd writers.
#include "scenarios/vtk.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <set>
#include <system_error>
#include <type_traits>

#include "engine/api/geometry.h"
#include "engine/core/error.h"

namespace ped::scenarios::vtk {

namespace fs = std::filesystem;

int cell_size(std::uint8_t type) {
  switch (type) {
    case kVertex: return 1;
    case kLine: return 2;
    case kTriangle: return 3;
    case kQuad: return 4;
    case kTetra: return 4;
    case kHexahedron: return 8;
    default: return -1;
  }
}

// ---------------------------------------------------------------------------------------------------
// base64 (RFC 4648 section 4)

namespace {
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
}  // namespace

void base64_append(std::string& out, std::span<const std::uint8_t> bytes) {
  const std::size_t n = bytes.size();
  const std::size_t start = out.size();
  out.resize(start + (n + 2) / 3 * 4);
  char* o = out.data() + start;
  const std::uint8_t* p = bytes.data();
  std::size_t i = 0;
  for (; i + 3 <= n; i += 3, o += 4) {
    const std::uint32_t v = (std::uint32_t{p[i]} << 16) | (std::uint32_t{p[i + 1]} << 8) | p[i + 2];
    o[0] = kAlphabet[(v >> 18) & 63];
    o[1] = kAlphabet[(v >> 12) & 63];
    o[2] = kAlphabet[(v >> 6) & 63];
    o[3] = kAlphabet[v & 63];
  }
  if (const std::size_t rest = n - i; rest > 0) {
    std::uint32_t v = std::uint32_t{p[i]} << 16;
    if (rest == 2) v |= std::uint32_t{p[i + 1]} << 8;
    o[0] = kAlphabet[(v >> 18) & 63];
    o[1] = kAlphabet[(v >> 12) & 63];
    o[2] = rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    o[3] = '=';
  }
}

std::string base64_encode(std::span<const std::uint8_t> bytes) {
  std::string s;
  base64_append(s, bytes);
  return s;
}

// ---------------------------------------------------------------------------------------------------
// Mesh

namespace {

void add_cells(Mesh& m, const std::vector<Vec3>& pts, const int* idx, std::size_t cells, int nodes,
               std::uint8_t type) {
  const int base = m.point_count();
  m.points.insert(m.points.end(), pts.begin(), pts.end());
  m.connectivity.reserve(m.connectivity.size() + cells * nodes);
  m.offsets.reserve(m.offsets.size() + cells);
  m.types.reserve(m.types.size() + cells);
  for (std::size_t c = 0; c < cells; ++c) {
    for (int k = 0; k < nodes; ++k) m.connectivity.push_back(base + idx[c * nodes + k]);
    m.offsets.push_back(static_cast<int>(m.connectivity.size()));
    m.types.push_back(type);
  }
}

template <typename T>
void merge_arrays(std::map<std::string, std::vector<T>>& mine, const std::map<std::string, std::vector<T>>& theirs,
                  std::size_t n_mine, std::size_t n_theirs, const T& missing) {
  for (auto& [name, values] : mine) {
    const auto it = theirs.find(name);
    if (it != theirs.end())
      values.insert(values.end(), it->second.begin(), it->second.end());
    else
      values.resize(n_mine + n_theirs, missing);
  }
  for (const auto& [name, values] : theirs) {
    if (mine.count(name)) continue;
    std::vector<T> v(n_mine, missing);
    v.insert(v.end(), values.begin(), values.end());
    mine.emplace(name, std::move(v));
  }
}

template <typename T>
void check_arrays(std::string_view what, const std::map<std::string, std::vector<T>>& arrays, std::string_view kind,
                  std::size_t count, std::string_view per) {
  for (const auto& [name, values] : arrays) {
    check(!name.empty(), "{}: a {} has an empty name", what, kind);
    check(values.size() == count, "{}: {} '{}' has {} values but the mesh has {} {}", what, kind, name,
          values.size(), count, per);
  }
}

}  // namespace

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
static_assert(sizeof(std::array<int, 3>) == 3 * sizeof(int) && sizeof(std::array<int, 4>) == 4 * sizeof(int));

void Mesh::add_triangles(const std::vector<Vec3>& pts, const std::vector<std::array<int, 3>>& tris) {
  add_cells(*this, pts, tris.empty() ? nullptr : tris.front().data(), tris.size(), 3, kTriangle);
}

void Mesh::add_tets(const std::vector<Vec3>& pts, const std::vector<std::array<int, 4>>& tets) {
  add_cells(*this, pts, tets.empty() ? nullptr : tets.front().data(), tets.size(), 4, kTetra);
}

void Mesh::add_lines(const std::vector<Vec3>& pts, const std::vector<std::array<int, 2>>& lines) {
  add_cells(*this, pts, lines.empty() ? nullptr : lines.front().data(), lines.size(), 2, kLine);
}

void Mesh::append(const Mesh& other) {
  if (&other == this) {  // a range inserted from the vector itself is undefined: append a copy
    const Mesh copy = other;
    append(copy);
    return;
  }
  validate("vtk mesh (append target)");
  other.validate("vtk mesh (appended)");
  const std::size_t n0 = points.size(), n1 = other.points.size();
  const std::size_t c0 = types.size(), c1 = other.types.size();
  const int base = static_cast<int>(n0);
  const int conn_base = static_cast<int>(connectivity.size());
  points.insert(points.end(), other.points.begin(), other.points.end());
  connectivity.reserve(connectivity.size() + other.connectivity.size());
  for (int i : other.connectivity) connectivity.push_back(base + i);
  offsets.reserve(offsets.size() + other.offsets.size());
  for (int o : other.offsets) offsets.push_back(conn_base + o);
  types.insert(types.end(), other.types.begin(), other.types.end());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  merge_arrays(point_scalars, other.point_scalars, n0, n1, nan);
  merge_arrays(cell_scalars, other.cell_scalars, c0, c1, nan);
  merge_arrays(point_vectors, other.point_vectors, n0, n1, Vec3(nan, nan, nan));
}

void Mesh::validate(std::string_view what) const {
  check(offsets.size() == types.size(), "{}: offsets has {} entries but types has {} (one per cell each)", what,
        offsets.size(), types.size());
  const std::size_t last = offsets.empty() ? 0 : static_cast<std::size_t>(std::max(offsets.back(), 0));
  check(last == connectivity.size() && (offsets.empty() || offsets.back() >= 0),
        "{}: the last offset is {} but connectivity has {} entries", what, offsets.empty() ? 0 : offsets.back(),
        connectivity.size());
  for (std::size_t c = 0; c < offsets.size(); ++c)
    check(offsets[c] >= (c == 0 ? 0 : offsets[c - 1]), "{}: offsets decrease at cell {} ({} after {})", what, c,
          offsets[c], c == 0 ? 0 : offsets[c - 1]);
  int begin = 0;
  for (std::size_t c = 0; c < types.size(); ++c) {
    const int end = offsets[c];
    const int expected = cell_size(types[c]);
    check(expected > 0, "{}: cell {} has the unknown VTK cell type {} (known: 1, 3, 5, 9, 10, 12)", what, c,
          static_cast<int>(types[c]));
    check(end - begin == expected, "{}: cell {} of VTK type {} has {} nodes, expected {}", what, c,
          static_cast<int>(types[c]), end - begin, expected);
    begin = end;
  }
  const int n = point_count();
  for (std::size_t i = 0; i < connectivity.size(); ++i)
    check(connectivity[i] >= 0 && connectivity[i] < n,
          "{}: connectivity[{}] = {} is out of range: the mesh has {} points (indices 0 to {})", what, i,
          connectivity[i], n, n - 1);
  check_arrays(what, point_scalars, "point scalar", points.size(), "points");
  check_arrays(what, cell_scalars, "cell scalar", types.size(), "cells");
  check_arrays(what, point_vectors, "point vector", points.size(), "points");
}

// ---------------------------------------------------------------------------------------------------
// Tessellation

namespace {

/// A closed surface of revolution about z: a pole at z_top, rings (r, z) from top to bottom, a pole at z_bottom.
/// Ring j starts at angle 0 (x axis) and turns counter-clockwise about +z.
void revolve(Mesh& m, const engine::Pose& X_WS, double z_top, const std::vector<std::pair<double, double>>& rings,
             double z_bottom, int segments) {
  std::vector<Vec3> pts;
  pts.reserve(rings.size() * segments + 2);
  pts.push_back(X_WS.transform(Vec3(0, 0, z_top)));
  for (const auto& [r, z] : rings)
    for (int j = 0; j < segments; ++j) {
      const double a = 2.0 * std::numbers::pi * j / segments;
      pts.push_back(X_WS.transform(Vec3(r * std::cos(a), r * std::sin(a), z)));
    }
  const int bottom = static_cast<int>(pts.size());
  pts.push_back(X_WS.transform(Vec3(0, 0, z_bottom)));

  const int nr = static_cast<int>(rings.size());
  auto at = [segments](int ring, int j) { return 1 + ring * segments + (j % segments); };
  std::vector<std::array<int, 3>> tris;
  tris.reserve(2 * segments * nr);
  for (int j = 0; j < segments; ++j) tris.push_back({0, at(0, j), at(0, j + 1)});
  for (int i = 0; i + 1 < nr; ++i)
    for (int j = 0; j < segments; ++j) {
      const int a = at(i, j), b = at(i, j + 1), c = at(i + 1, j), d = at(i + 1, j + 1);
      tris.push_back({a, c, b});
      tris.push_back({b, c, d});
    }
  for (int j = 0; j < segments; ++j) tris.push_back({bottom, at(nr - 1, j + 1), at(nr - 1, j)});
  m.add_triangles(pts, tris);
}

}  // namespace

Mesh tessellate(const engine::Shape& s, const engine::Pose& X_WB, int segments) {
  using engine::ShapeType;
  check(segments >= 4, "vtk tessellate: segments must be >= 4, got {}", segments);
  const engine::Pose X_WS = X_WB * s.pose;
  Mesh m;
  const double pi = std::numbers::pi;
  switch (s.type) {
    case ShapeType::sphere: {
      require(s.radius > 0 && std::isfinite(s.radius), "vtk tessellate: sphere", "radius", "> 0 m", s.radius, "m");
      const int bands = std::max(2, segments / 2);
      std::vector<std::pair<double, double>> rings;
      for (int i = 1; i < bands; ++i) {
        const double th = pi * i / bands;
        rings.emplace_back(s.radius * std::sin(th), s.radius * std::cos(th));
      }
      revolve(m, X_WS, s.radius, rings, -s.radius, segments);
      break;
    }
    case ShapeType::capsule: {
      require(s.radius > 0 && std::isfinite(s.radius), "vtk tessellate: capsule", "radius", "> 0 m", s.radius, "m");
      require(s.length >= 0 && std::isfinite(s.length), "vtk tessellate: capsule", "length", ">= 0 m", s.length,
              "m");
      const int bands = std::max(1, segments / 4);  // per hemisphere
      const double h = 0.5 * s.length;
      std::vector<std::pair<double, double>> rings;
      for (int i = 1; i <= bands; ++i) {  // top hemisphere down to its equator (z = h)
        const double th = 0.5 * pi * i / bands;
        rings.emplace_back(s.radius * std::sin(th), h + s.radius * std::cos(th));
      }
      for (int i = (s.length > 0 ? 0 : 1); i < bands; ++i) {  // bottom hemisphere from its equator (z = -h)
        const double th = 0.5 * pi + 0.5 * pi * i / bands;
        rings.emplace_back(s.radius * std::sin(th), -h + s.radius * std::cos(th));
      }
      revolve(m, X_WS, h + s.radius, rings, -h - s.radius, segments);
      break;
    }
    case ShapeType::box: {
      const Vec3& e = s.half_extents;
      check(e.minCoeff() > 0 && e.allFinite(), "vtk tessellate: box: half_extents must be > 0 m, got ({}, {}, {}) m",
            e.x(), e.y(), e.z());
      std::vector<Vec3> pts;
      for (int i = 0; i < 8; ++i)
        pts.push_back(X_WS.transform(Vec3((i & 1) ? e.x() : -e.x(), (i & 2) ? e.y() : -e.y(), (i & 4) ? e.z() : -e.z())));
      std::vector<std::array<int, 3>> tris;
      for (int a = 0; a < 3; ++a)
        for (int sign : {-1, 1}) {
          const int u = (a + 1) % 3, v = (a + 2) % 3;
          // corners in the order (-,-), (+,-), (+,+), (-,+) in (u, v): counter-clockwise about e_u x e_v = e_a
          std::array<int, 4> q{};
          const int su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
          for (int k = 0; k < 4; ++k) {
            int c[3];
            c[a] = sign;
            c[u] = su[k];
            c[v] = sv[k];
            q[k] = (c[0] > 0 ? 1 : 0) | (c[1] > 0 ? 2 : 0) | (c[2] > 0 ? 4 : 0);
          }
          if (sign < 0) std::swap(q[1], q[3]);  // the -e_a face is seen from the other side
          tris.push_back({q[0], q[1], q[2]});
          tris.push_back({q[0], q[2], q[3]});
        }
      m.add_triangles(pts, tris);
      break;
    }
    case ShapeType::ellipsoid:
    case ShapeType::convex_hull: {
      if (s.type == ShapeType::ellipsoid) {
        const Vec3& e = s.half_extents;
        check(e.minCoeff() > 0 && e.allFinite(),
              "vtk tessellate: ellipsoid: semi-axes must be > 0 m, got ({}, {}, {}) m", e.x(), e.y(), e.z());
      }
      const auto hull = engine::geom::convex_hull(
          engine::geom::hull_points(s),
          s.type == ShapeType::ellipsoid ? "vtk tessellate: ellipsoid" : "vtk tessellate: convex_hull");
      std::vector<Vec3> pts;
      pts.reserve(hull.vertices.size());
      for (const Vec3& p : hull.vertices) pts.push_back(X_WS.transform(p));
      m.add_triangles(pts, hull.triangles);
      break;
    }
  }
  return m;
}

// ---------------------------------------------------------------------------------------------------
// Writers

namespace {

template <typename T>
inline void store_le(std::uint8_t* p, T v) {
  static_assert(std::is_trivially_copyable_v<T>);
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(p, &v, sizeof(T));
  } else {
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    for (std::size_t k = 0; k < sizeof(T); ++k) p[k] = b[sizeof(T) - 1 - k];
  }
}

/// bytes = [UInt64 byte count][values as Out, little-endian]; `get(i)` gives value i (n values).
template <typename Out, typename Get>
void pack(std::vector<std::uint8_t>& bytes, std::size_t n, Get get) {
  const std::uint64_t nbytes = static_cast<std::uint64_t>(n) * sizeof(Out);
  bytes.resize(sizeof(std::uint64_t) + nbytes);
  store_le(bytes.data(), nbytes);
  std::uint8_t* p = bytes.data() + sizeof(std::uint64_t);
  for (std::size_t i = 0; i < n; ++i, p += sizeof(Out)) store_le(p, static_cast<Out>(get(i)));
}

std::string xml_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

/// One <DataArray> element, format="binary", with the payload already packed in `bytes`.
void data_array(std::string& out, const std::vector<std::uint8_t>& bytes, std::string_view indent,
                std::string_view type, std::string_view name, int components, std::string_view extra = {}) {
  out += indent;
  out += fmt::format("<DataArray type=\"{}\" Name=\"{}\"", type, xml_escape(name));
  if (components > 1) out += fmt::format(" NumberOfComponents=\"{}\"", components);
  out += extra;
  out += " format=\"binary\">";
  base64_append(out, bytes);
  out += "</DataArray>\n";
}

void write_file(const fs::path& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  check(f != nullptr, "vtk: cannot write '{}': {}", path.string(), std::strerror(errno));
  const std::size_t written = std::fwrite(text.data(), 1, text.size(), f);
  const int err = written == text.size() ? 0 : errno;
  const bool closed = std::fclose(f) == 0;
  check(written == text.size() && closed, "vtk: cannot write '{}': {}", path.string(),
        std::strerror(err != 0 ? err : errno));
}

bool valid_part_name(std::string_view n) {
  if (n.empty()) return false;
  return std::all_of(n.begin(), n.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

}  // namespace

Series::Series(fs::path dir, std::vector<std::string> part_names) : dir_(std::move(dir)), parts_(std::move(part_names)) {
  check(!parts_.empty(), "vtk series '{}': at least one part name is needed", dir_.string());
  std::set<std::string> seen;
  for (const auto& n : parts_) {
    check(valid_part_name(n), "vtk series '{}': part name '{}' must be non-empty and use only letters, digits, "
          "'_' and '-'", dir_.string(), n);
    check(seen.insert(n).second, "vtk series '{}': part name '{}' is given twice", dir_.string(), n);
  }
  std::error_code ec;
  fs::create_directories(dir_, ec);
  check(!ec && fs::is_directory(dir_), "vtk: cannot create the directory '{}': {}", dir_.string(),
        ec ? ec.message() : std::string("a file of that name exists"));
  write_pvd();
}

std::string Series::file_name(int part, int frame) const {
  return fmt::format("{}_{:06d}.vtu", parts_.at(static_cast<std::size_t>(part)), frame);
}

void Series::write(double t_s, const std::vector<Mesh>& parts) {
  check(parts.size() == parts_.size(), "vtk series '{}': write() got {} meshes for {} parts ({})", dir_.string(),
        parts.size(), parts_.size(), fmt::join(parts_, ", "));
  check(std::isfinite(t_s), "vtk series '{}': frame time must be finite, got {} s", dir_.string(), t_s);
  for (std::size_t k = 0; k < parts.size(); ++k) parts[k].validate(fmt::format("vtk part '{}'", parts_[k]));

  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Mesh& m = parts[k];
    std::string& o = buffer_;
    o.clear();
    // ~4/3 of the raw payload plus the markup
    const std::size_t raw = 8 * (3 * m.points.size() + m.connectivity.size() + m.offsets.size()) + m.types.size() +
                            8 * m.points.size() * (m.point_scalars.size() + 3 * m.point_vectors.size()) +
                            8 * m.types.size() * m.cell_scalars.size();
    o.reserve(raw / 3 * 4 + 4096);
    o += "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
         "  <UnstructuredGrid>\n"
         "    <FieldData>\n";
    pack<double>(bytes_, 1, [&](std::size_t) { return t_s; });
    data_array(o, bytes_, "      ", "Float64", "TimeValue", 1, " NumberOfTuples=\"1\"");
    o += "    </FieldData>\n";
    o += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", m.points.size(), m.types.size());
    if (!m.point_scalars.empty() || !m.point_vectors.empty()) {
      o += "      <PointData>\n";
      for (const auto& [name, v] : m.point_scalars) {
        pack<double>(bytes_, v.size(), [&](std::size_t i) { return v[i]; });
        data_array(o, bytes_, "        ", "Float64", name, 1);
      }
      for (const auto& [name, v] : m.point_vectors) {
        pack<double>(bytes_, 3 * v.size(), [&](std::size_t i) { return v[i / 3][static_cast<int>(i % 3)]; });
        data_array(o, bytes_, "        ", "Float64", name, 3);
      }
      o += "      </PointData>\n";
    }
    if (!m.cell_scalars.empty()) {
      o += "      <CellData>\n";
      for (const auto& [name, v] : m.cell_scalars) {
        pack<double>(bytes_, v.size(), [&](std::size_t i) { return v[i]; });
        data_array(o, bytes_, "        ", "Float64", name, 1);
      }
      o += "      </CellData>\n";
    }
    o += "      <Points>\n";
    {
      const double* xyz = m.points.empty() ? nullptr : m.points.front().data();
      pack<double>(bytes_, 3 * m.points.size(), [&](std::size_t i) { return xyz[i]; });
      data_array(o, bytes_, "        ", "Float64", "Points", 3);
    }
    o += "      </Points>\n"
         "      <Cells>\n";
    pack<std::int64_t>(bytes_, m.connectivity.size(), [&](std::size_t i) { return m.connectivity[i]; });
    data_array(o, bytes_, "        ", "Int64", "connectivity", 1);
    pack<std::int64_t>(bytes_, m.offsets.size(), [&](std::size_t i) { return m.offsets[i]; });
    data_array(o, bytes_, "        ", "Int64", "offsets", 1);
    pack<std::uint8_t>(bytes_, m.types.size(), [&](std::size_t i) { return m.types[i]; });
    data_array(o, bytes_, "        ", "UInt8", "types", 1);
    o += "      </Cells>\n"
         "    </Piece>\n"
         "  </UnstructuredGrid>\n"
         "</VTKFile>\n";
    write_file(dir_ / file_name(static_cast<int>(k), frames_), o);
  }
  times_.push_back(t_s);
  ++frames_;
  try {
    write_pvd();
  } catch (...) {
    times_.pop_back();
    --frames_;
    throw;
  }
}

void Series::write_pvd() const {
  std::string o =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      "  <Collection>\n";
  for (int f = 0; f < frames_; ++f)
    for (std::size_t k = 0; k < parts_.size(); ++k)
      o += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"{}\" file=\"{}\"/>\n", times_[f], k,
                       file_name(static_cast<int>(k), f));
  o += "  </Collection>\n"
       "</VTKFile>\n";
  const fs::path path = pvd_path();
  fs::path tmp = path;
  tmp += ".tmp";
  write_file(tmp, o);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  check(!ec, "vtk: cannot write '{}' (rename from '{}'): {}", path.string(), tmp.string(), ec.message());
}

}  // namespace ped::scenarios::vtk
