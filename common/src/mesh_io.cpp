#include "gw/mesh_io.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "gw/errors.h"

namespace gw {

namespace {

double bbox_diag(const Mesh& m) {
  if (m.vertices.empty()) return 0.0;
  Eigen::Vector3d lo = m.vertices[0], hi = m.vertices[0];
  for (auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return (hi - lo).norm();
}

std::string lower_ext(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadFile(path.string(), "cannot open mesh file (expected a readable .gdf or .stl file)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Distinct corners of a face in cyclic order (a triangle stored as a b c c -> a b c).
int distinct_cycle(const std::array<int, 4>& f, int out[4]) {
  int n = 0;
  for (int k = 0; k < 4; ++k) {
    int v = f[k];
    if (n > 0 && out[n - 1] == v) continue;
    out[n++] = v;
  }
  while (n > 1 && out[n - 1] == out[0]) --n;
  // a b a b style collapses: remove any remaining duplicate
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (out[i] == out[j]) return std::min(n, 2);
  return n;
}

}  // namespace

int corner_count(const std::array<int, 4>& f) {
  int c[4];
  return distinct_cycle(f, c);
}

Eigen::Vector3d face_normal_area(const Mesh& m, int f) {
  const auto& q = m.faces[f];
  // Half the cross product of the diagonals: exact area vector for planar quads and for
  // triangles stored with a repeated corner.
  Eigen::Vector3d d1 = m.vertices[q[2]] - m.vertices[q[0]];
  Eigen::Vector3d d2 = m.vertices[q[3]] - m.vertices[q[1]];
  return 0.5 * d1.cross(d2);
}

Mesh weld(const Mesh& m, double tol) {
  if (tol < 0) tol = 1e-6 * bbox_diag(m);
  if (tol <= 0) tol = 1e-12;
  Mesh out;
  out.source = m.source;
  out.half_y = m.half_y;
  std::vector<int> remap(m.vertices.size());
  // Spatial hash with cell size tol; a vertex merges with the first earlier vertex within tol
  // in its own or a neighbouring cell (deterministic: vertices are visited in file order).
  struct Key {
    int64_t x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct KeyHash {
    // Unsigned: a mesh far from the origin has cell indices whose products overflow.
    size_t operator()(const Key& k) const {
      return static_cast<size_t>(uint64_t(k.x) * 73856093ULL ^ uint64_t(k.y) * 19349663ULL ^
                                 uint64_t(k.z) * 83492791ULL);
    }
  };
  std::unordered_map<Key, std::vector<int>, KeyHash> grid;
  // Clamped so that the integer conversion is defined for any finite coordinate; clamped cells
  // only share a bucket, the distance test below still decides.
  auto index = [&](double c) { return static_cast<int64_t>(std::clamp(std::floor(c / tol), -4e18, 4e18)); };
  auto cell = [&](const Eigen::Vector3d& v) { return Key{index(v.x()), index(v.y()), index(v.z())}; };
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const auto& v = m.vertices[i];
    Key c = cell(v);
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find(Key{c.x + dx, c.y + dy, c.z + dz});
          if (it == grid.end()) continue;
          for (int j : it->second)
            if ((out.vertices[j] - v).norm() <= tol) {
              found = j;
              break;
            }
        }
    if (found < 0) {
      found = static_cast<int>(out.vertices.size());
      out.vertices.push_back(v);
      grid[c].push_back(found);
    }
    remap[i] = found;
  }
  for (const auto& f : m.faces) {
    std::array<int, 4> g{remap[f[0]], remap[f[1]], remap[f[2]], remap[f[3]]};
    int c[4];
    int n = distinct_cycle(g, c);
    if (n < 3) continue;
    if (n == 3) out.faces.push_back({c[0], c[1], c[2], c[2]});
    else out.faces.push_back({c[0], c[1], c[2], c[3]});
  }
  // Drop vertices no panel uses (e.g. corners of collapsed panels), keeping their order.
  std::vector<int> used(out.vertices.size(), -1);
  std::vector<Eigen::Vector3d> kept;
  for (auto& f : out.faces)
    for (int& v : f) {
      if (used[v] < 0) {
        used[v] = 0;
      }
    }
  for (size_t i = 0; i < used.size(); ++i)
    if (used[i] == 0) {
      used[i] = static_cast<int>(kept.size());
      kept.push_back(out.vertices[i]);
    }
  for (auto& f : out.faces)
    for (int& v : f) v = used[v];
  out.vertices = std::move(kept);
  return out;
}

Mesh mirror_y(const Mesh& m) {
  Mesh full;
  full.source = m.source;
  full.half_y = false;
  const int n = static_cast<int>(m.vertices.size());
  full.vertices = m.vertices;
  // Points within the weld tolerance of y = 0 lie on the symmetry plane: put them on it, so
  // that they weld with their mirror images and the half mesh stays what was checked.
  const double tol = 1e-6 * bbox_diag(m);
  for (auto& v : full.vertices)
    if (std::abs(v.y()) <= tol) v.y() = 0.0;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d v = full.vertices[i];
    v.y() = -v.y();
    full.vertices.push_back(v);
  }
  full.faces = m.faces;
  // Reversed order starting at the same corner keeps the 0-2 diagonal, so a non-planar quad is
  // split the same way in both halves and the full mesh has exactly twice the half's integrals.
  for (const auto& f : m.faces) full.faces.push_back({f[0] + n, f[3] + n, f[2] + n, f[1] + n});
  return weld(full);
}

// ---------------------------------------------------------------------------------- GDF

Mesh read_gdf(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::string text = read_all(path);
  std::istringstream in(text);
  std::string line;
  auto need_line = [&](const char* what) {
    if (!std::getline(in, line)) throw BadFile(file, fmt::format("truncated GDF: missing {} line", what));
  };
  need_line("header (line 1)");
  need_line("ULEN GRAV (line 2)");
  double ulen = 0, grav = 0;
  {
    std::istringstream l(line);
    if (!(l >> ulen >> grav) || !(ulen > 0))
      throw BadFile(file, "line 2: expected 'ULEN GRAV' with ULEN > 0, got '" + line + "'");
  }
  need_line("ISX ISY (line 3)");
  int isx = 0, isy = 0;
  {
    std::istringstream l(line);
    if (!(l >> isx >> isy) || (isx != 0 && isx != 1) || (isy != 0 && isy != 1))
      throw BadFile(file, "line 3: expected 'ISX ISY' flags, each 0 or 1, got '" + line + "'");
  }
  need_line("NPAN (line 4)");
  long npan = 0;
  {
    std::istringstream l(line);
    if (!(l >> npan) || npan <= 0 || npan > 50'000'000)
      throw BadFile(file, "line 4: expected the panel count NPAN (a positive integer), got '" + line + "'");
  }
  Mesh m;
  m.source = file;
  m.half_y = isy == 1;
  // A vertex takes at least 6 characters ("0 0 0\n"): a short file cannot claim a huge NPAN
  // into a huge allocation (the truncation is reported below).
  m.vertices.reserve(std::min<size_t>(4 * size_t(npan), text.size() / 6));
  // Coordinates as tokens through strtod, which (unlike operator>>) reads nan and inf: a
  // non-finite coordinate is named as such, not as a truncated file.
  auto coordinate = [&](long p, int k, double& v) {
    std::string tok;
    if (!(in >> tok))
      throw BadFile(file, fmt::format("truncated GDF: panel {} of {} (NPAN) has only {} of 4 vertices", p + 1, npan, k));
    char* end = nullptr;
    v = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0')
      throw BadFile(file, fmt::format("panel {} of {} (NPAN), vertex {}: '{}' is not a number; expected x y z", p + 1,
                                      npan, k + 1, tok));
    if (!std::isfinite(v))
      throw BadFile(file, fmt::format("panel {}, vertex {}: non-finite coordinate '{}'; expected finite numbers", p + 1,
                                      k + 1, tok));
  };
  for (long p = 0; p < npan; ++p) {
    for (int k = 0; k < 4; ++k) {
      double x, y, z;
      coordinate(p, k, x);
      coordinate(p, k, y);
      coordinate(p, k, z);
      const Eigen::Vector3d v(x * ulen, y * ulen, z * ulen);
      if (!v.allFinite())
        throw BadFile(file, fmt::format("panel {}: coordinate times ULEN {} overflows; expected a mesh in metres after "
                                        "scaling", p + 1, ulen));
      m.vertices.push_back(v);
    }
    int b = static_cast<int>(4 * p);
    m.faces.push_back({b, b + 1, b + 2, b + 3});
  }
  if (isx == 1) {
    // Expand x-symmetry explicitly: mirror about x = 0, reversing the order to stay outward.
    const int n = static_cast<int>(m.vertices.size());
    for (int i = 0; i < n; ++i) {
      Eigen::Vector3d v = m.vertices[i];
      v.x() = -v.x();
      m.vertices.push_back(v);
    }
    const size_t nf = m.faces.size();
    for (size_t f = 0; f < nf; ++f) {
      auto q = m.faces[f];
      m.faces.push_back({q[0] + n, q[3] + n, q[2] + n, q[1] + n});
    }
  }
  return weld(m);
}

void write_gdf(const Mesh& m, const std::filesystem::path& path, double ulen, double grav) {
  std::ofstream out(path);
  if (!out) throw IoError(path.string(), "cannot write GDF file");
  out << "greenwater mesh from " << (m.source.empty() ? std::string("unknown") : m.source) << "\n";
  out << fmt::format("{:.6f} {:.6f}   ULEN GRAV\n", ulen, grav);
  out << fmt::format("0 {}   ISX ISY\n", m.half_y ? 1 : 0);
  out << m.faces.size() << "\n";
  for (const auto& f : m.faces)
    for (int k = 0; k < 4; ++k) {
      const auto& v = m.vertices[f[k]];
      out << fmt::format("{:.17g} {:.17g} {:.17g}\n", v.x() / ulen, v.y() / ulen, v.z() / ulen);
    }
  if (!out) throw IoError(path.string(), "write failed");
}

// ---------------------------------------------------------------------------------- STL

Mesh read_stl(const std::filesystem::path& path, double weld_tol) {
  const std::string file = path.string();
  std::string data = read_all(path);
  Mesh m;
  m.source = file;
  auto add_tri = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    int i = static_cast<int>(m.vertices.size());
    m.vertices.push_back(a);
    m.vertices.push_back(b);
    m.vertices.push_back(c);
    m.faces.push_back({i, i + 1, i + 2, i + 2});
  };
  // Binary STL: 80-byte header + uint32 count + 50 bytes per facet. An ASCII file starts with
  // "solid", but some binary writers also put "solid" in the header, so the size decides.
  bool binary = false;
  uint32_t count = 0;
  if (data.size() >= 84) {
    std::memcpy(&count, data.data() + 80, 4);
    if (data.size() == 84 + 50ull * count) binary = true;
  }
  const bool starts_solid = data.compare(0, 5, "solid") == 0;
  if (binary) {
    for (uint32_t t = 0; t < count; ++t) {
      const char* p = data.data() + 84 + 50ull * t + 12;  // skip the facet normal
      float f[9];
      std::memcpy(f, p, sizeof f);
      Eigen::Vector3d v[3];
      for (int k = 0; k < 3; ++k) {
        v[k] = Eigen::Vector3d(f[3 * k], f[3 * k + 1], f[3 * k + 2]);
        if (!v[k].allFinite()) throw BadFile(file, fmt::format("binary STL facet {}: non-finite coordinate", t + 1));
      }
      add_tri(v[0], v[1], v[2]);
    }
  } else if (starts_solid) {
    std::istringstream in(data);
    std::string tok;
    long facet = 0;
    bool ended = false;
    in >> tok;  // solid
    std::string rest;
    std::getline(in, rest);
    // A read that failed or stopped at the end of the data means the file was cut short.
    auto bad = [&](long f, const std::string& expected) -> BadFile {
      in.clear();
      const bool at_end = (in >> std::ws).eof();
      return BadFile(file, fmt::format("{}ASCII STL facet {}: expected {}", at_end ? "truncated " : "", f, expected));
    };
    // Numbers as tokens through strtod, which reads nan and inf (operator>> does not): a facet
    // normal of nan (some exporters write it for slivers) is read and ignored, a non-finite
    // vertex named as such.
    auto number = [&](double& v) {
      std::string t;
      if (!(in >> t)) return false;
      char* end = nullptr;
      v = std::strtod(t.c_str(), &end);
      return end != t.c_str() && *end == '\0';
    };
    while (in >> tok) {
      if (tok == "endsolid") {
        ended = true;
        break;
      }
      if (tok != "facet") throw bad(facet + 1, "'facet', got '" + tok + "'");
      ++facet;
      std::string w;
      double nx, ny, nz;
      if (!(in >> w) || w != "normal" || !number(nx) || !number(ny) || !number(nz))
        throw bad(facet, "'normal nx ny nz'");
      std::string o, l;
      if (!(in >> o >> l) || o != "outer" || l != "loop")
        throw bad(facet, "'outer loop'");
      Eigen::Vector3d v[3];
      for (int k = 0; k < 3; ++k) {
        double x, y, z;
        if (!(in >> w) || w != "vertex" || !number(x) || !number(y) || !number(z))
          throw bad(facet, fmt::format("3 'vertex x y z' lines, found {}", k));
        v[k] = Eigen::Vector3d(x, y, z);
        if (!v[k].allFinite())
          throw BadFile(file, fmt::format("ASCII STL facet {}, vertex {}: non-finite coordinate; expected finite numbers",
                                          facet, k + 1));
      }
      std::string el, ef;
      if (!(in >> el >> ef) || el != "endloop" || ef != "endfacet")
        throw bad(facet, "'endloop endfacet' (a facet has 3 vertices)");
      add_tri(v[0], v[1], v[2]);
    }
    // Some binary writers start the header with "solid": with no facet read and a binary-sized
    // file, say what the binary reading found too.
    if (!ended && facet == 0 && data.size() >= 84)
      throw BadFile(file, fmt::format("neither ASCII STL (starts with 'solid' but has no facet) nor binary STL (header "
                                      "says {} facets = {} bytes, file has {} bytes: truncated?)",
                                      count, 84 + 50ull * count, data.size()));
    if (!ended) throw BadFile(file, fmt::format("truncated ASCII STL: no 'endsolid' after {} facets", facet));
    if (facet == 0) throw BadFile(file, "ASCII STL holds no facets (expected at least one)");
  } else if (data.size() >= 84) {
    throw BadFile(file, fmt::format("not an STL file: binary header says {} facets = {} bytes, file has {} bytes "
                                    "(truncated?), and it does not start with 'solid'",
                                    count, 84 + 50ull * count, data.size()));
  } else {
    throw BadFile(file, "not an STL file: shorter than a binary header (84 bytes) and no 'solid' keyword");
  }
  if (m.faces.empty()) throw BadFile(file, "STL holds no facets (expected at least one)");
  return weld(m, weld_tol);
}

void write_stl(const Mesh& m0, const std::filesystem::path& path, bool binary) {
  Mesh m = m0.half_y ? mirror_y(m0) : m0;
  std::vector<std::array<int, 3>> tris;
  for (const auto& f : m.faces) {
    int c[4];
    int n = distinct_cycle(f, c);
    if (n < 3) continue;
    tris.push_back({c[0], c[1], c[2]});
    if (n == 4) tris.push_back({c[0], c[2], c[3]});
  }
  auto normal = [&](const std::array<int, 3>& t) {
    Eigen::Vector3d n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    double l = n.norm();
    return l > 0 ? Eigen::Vector3d(n / l) : Eigen::Vector3d::Zero();
  };
  if (binary) {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw IoError(path.string(), "cannot write STL file");
    char header[80] = {};
    std::snprintf(header, sizeof header, "greenwater binary STL");
    out.write(header, 80);
    uint32_t n = static_cast<uint32_t>(tris.size());
    out.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : tris) {
      float buf[12];
      Eigen::Vector3d nn = normal(t);
      for (int k = 0; k < 3; ++k) buf[k] = static_cast<float>(nn[k]);
      for (int v = 0; v < 3; ++v)
        for (int k = 0; k < 3; ++k) buf[3 + 3 * v + k] = static_cast<float>(m.vertices[t[v]][k]);
      out.write(reinterpret_cast<const char*>(buf), sizeof buf);
      uint16_t attr = 0;
      out.write(reinterpret_cast<const char*>(&attr), 2);
    }
    if (!out) throw IoError(path.string(), "write failed");
  } else {
    std::ofstream out(path);
    if (!out) throw IoError(path.string(), "cannot write STL file");
    out << "solid greenwater\n";
    for (const auto& t : tris) {
      Eigen::Vector3d nn = normal(t);
      out << fmt::format("facet normal {:.9g} {:.9g} {:.9g}\n outer loop\n", nn.x(), nn.y(), nn.z());
      for (int v = 0; v < 3; ++v) {
        const auto& p = m.vertices[t[v]];
        out << fmt::format("  vertex {:.17g} {:.17g} {:.17g}\n", p.x(), p.y(), p.z());
      }
      out << " endloop\nendfacet\n";
    }
    out << "endsolid greenwater\n";
    if (!out) throw IoError(path.string(), "write failed");
  }
}

Mesh read_mesh(const std::filesystem::path& path) {
  std::string e = lower_ext(path);
  if (e == ".gdf") return read_gdf(path);
  if (e == ".stl") return read_stl(path);
  throw BadFile(path.string(), "unknown mesh format '" + e + "' (expected .gdf or .stl)");
}

// ---------------------------------------------------------------------------------- checks

MeshReport inspect_mesh(const Mesh& m) {
  MeshReport r;
  r.faces = static_cast<int>(m.faces.size());
  const double diag = bbox_diag(m);
  const double tol = 1e-6 * diag;
  const double area_tol = 1e-10 * diag * diag;
  // edge (lo, hi) -> (count, sum of directions: +1 for lo->hi, -1 for hi->lo)
  std::map<std::pair<int, int>, std::pair<int, int>> edges;
  for (int f = 0; f < r.faces; ++f) {
    int c[4];
    int n = distinct_cycle(m.faces[f], c);
    bool bad = n < 3;
    if (n == 4) {
      // A simple quadrilateral splits along at least one diagonal into two triangles facing the
      // same way; a twisted one (a bow tie, its edges crossing) along neither.
      const auto& v0 = m.vertices[c[0]];
      const auto& v1 = m.vertices[c[1]];
      const auto& v2 = m.vertices[c[2]];
      const auto& v3 = m.vertices[c[3]];
      const bool split02 = (v1 - v0).cross(v2 - v0).dot((v2 - v0).cross(v3 - v0)) < 0;
      const bool split13 = (v2 - v1).cross(v3 - v1).dot((v3 - v1).cross(v0 - v1)) < 0;
      if (split02 && split13) {
        ++r.self_intersecting;
        if (r.first_self_intersecting_face < 0) r.first_self_intersecting_face = f;
        continue;
      }
    }
    if (!bad) {
      // Area of the polygon (fan from corner 0), and each triangle of a quad must be non-degenerate.
      Eigen::Vector3d a = Eigen::Vector3d::Zero();
      for (int k = 1; k + 1 < n; ++k)
        a += 0.5 * (m.vertices[c[k]] - m.vertices[c[0]]).cross(m.vertices[c[k + 1]] - m.vertices[c[0]]);
      if (a.norm() <= area_tol) bad = true;
      const Eigen::Vector3d nrm = face_normal_area(m, f);
      double zc = 0;
      for (int k = 0; k < n; ++k) zc += m.vertices[c[k]].z();
      r.signed_volume += nrm.z() * zc / n;  // sign check only: corner mean for quads
    }
    if (bad) {
      ++r.degenerate;
      if (r.first_degenerate_face < 0) r.first_degenerate_face = f;
      continue;
    }
    for (int k = 0; k < n; ++k) {
      int a = c[k], b = c[(k + 1) % n];
      auto key = a < b ? std::make_pair(a, b) : std::make_pair(b, a);
      auto& e = edges[key];
      e.first += 1;
      e.second += a < b ? 1 : -1;
    }
  }
  for (const auto& [key, e] : edges) {
    if (e.first == 1) {
      const auto& va = m.vertices[key.first];
      const auto& vb = m.vertices[key.second];
      if (m.half_y && std::abs(va.y()) <= tol && std::abs(vb.y()) <= tol) {
        ++r.open_edges_symmetry;
      } else if (std::abs(va.z()) <= tol && std::abs(vb.z()) <= tol) {
        ++r.open_edges_waterline;
      } else {
        ++r.open_edges;
        if (r.first_open_edge_vertex < 0) r.first_open_edge_vertex = key.first;
      }
    } else if (e.first == 2) {
      if (e.second != 0) ++r.misoriented_edges;
    } else {
      ++r.nonmanifold_edges;
    }
  }
  if (m.half_y) r.signed_volume *= 2.0;
  return r;
}

void check_mesh(const Mesh& m, MeshKind kind) {
  const std::string file = m.source.empty() ? std::string("<mesh>") : m.source;
  if (m.faces.empty()) throw BadFile(file, "mesh has no panels (expected a hull surface)");
  for (size_t i = 0; i < m.vertices.size(); ++i)
    if (!m.vertices[i].allFinite())
      throw BadFile(file, fmt::format("vertex {} has a non-finite coordinate; expected finite numbers", i + 1));
  MeshReport r = inspect_mesh(m);
  if (r.self_intersecting > 0)
    throw BadFile(file, fmt::format("{} self-intersecting panel(s) (twisted quadrilaterals whose edges cross), first is "
                                    "panel {}; expected corners in order around each panel",
                                    r.self_intersecting, r.first_self_intersecting_face + 1));
  if (r.degenerate > 0) {
    throw BadFile(file, fmt::format("{} degenerate panel(s) (zero area or fewer than 3 distinct corners), first is "
                                    "panel {}; expected panels of positive area",
                                    r.degenerate, r.first_degenerate_face + 1));
  }
  if (r.nonmanifold_edges > 0)
    throw BadFile(file, fmt::format("{} edge(s) shared by more than two panels; expected a manifold surface",
                                    r.nonmanifold_edges));
  int open = r.open_edges + (kind == MeshKind::closed ? r.open_edges_waterline : 0);
  if (open > 0) {
    Eigen::Vector3d v = r.first_open_edge_vertex >= 0 ? m.vertices[r.first_open_edge_vertex] : Eigen::Vector3d::Zero();
    throw BadFile(file, fmt::format("{} open edge(s) (each used by one panel only; one at ({:.3f}, {:.3f}, {:.3f})); "
                                    "expected a {}",
                                    open, v.x(), v.y(), v.z(),
                                    kind == MeshKind::closed
                                        ? "closed hull (a wetted-surface mesh may be open only at z = 0)"
                                        : "wetted surface open only along the waterline z = 0"));
  }
  if (r.misoriented_edges > 0)
    throw BadFile(file, fmt::format("{} edge(s) where neighbouring panels have opposite normals; expected a "
                                    "consistent vertex order (normals out of the body)",
                                    r.misoriented_edges));
  if (kind == MeshKind::wetted) {
    double zmax = -1e300;
    for (auto& v : m.vertices) zmax = std::max(zmax, v.z());
    const double tol = 1e-6 * bbox_diag(m);
    if (zmax > tol)
      throw BadFile(file, fmt::format("wetted-surface mesh reaches z = {:.4g} m; expected all vertices at z <= 0", zmax));
  }
  if (!(r.signed_volume > 0))
    throw BadFile(file, fmt::format("normals point into the body (enclosed volume {:.6g} m^3 < 0); expected "
                                    "normals pointing out of the body into the water",
                                    r.signed_volume));
}

void check_hull_mesh(const Mesh& m) {
  check_mesh(m, inspect_mesh(m).open_edges_waterline > 0 ? MeshKind::wetted : MeshKind::closed);
}

}  // namespace gw
