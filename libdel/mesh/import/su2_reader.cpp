// SU2 native mesh reader (ASCII), after the SU2 documentation "Mesh File" (su2code.github.io,
// docs_v7/Mesh-File): keyword lines NDIME=, NELEM=, NPOIN=, NMARK=, MARKER_TAG=, MARKER_ELEMS=;
// element lines "VTK-type node... [index]" with 0-based nodes (VTK types: 3 line, 5 triangle,
// 9 quadrilateral, 10 tetrahedron, 12 hexahedron, 13 prism, 14 pyramid); point lines
// "x y z [index]"; '%' starts a comment.
#include <charconv>
#include <map>
#include <sstream>

#include "libdel/mesh/import/scanner.hpp"
#include "libdel/mesh/import/sha256.hpp"
#include "libdel/mesh/import/volume_mesh.hpp"

namespace del::meshimport {
namespace {

/// Line-oriented view of the file: blank lines and '%' comments are skipped.
class Lines {
 public:
  explicit Lines(Scanner& sc) : sc_(sc) {}
  /// Next significant line; "" at the end of the file.
  std::string_view next() {
    while (sc_.offset() < sc_.bytes().size()) {
      ++line_no_;
      std::string_view l = sc_.rest_of_line();
      const auto pct = l.find('%');
      if (pct != std::string_view::npos) l = l.substr(0, pct);
      while (!l.empty() && (l.back() == ' ' || l.back() == '\t')) l.remove_suffix(1);
      while (!l.empty() && (l.front() == ' ' || l.front() == '\t')) l.remove_prefix(1);
      if (!l.empty()) return l;
    }
    return {};
  }
  std::string_view need(const char* what) {
    const auto l = next();
    DEL_REQUIRE(!l.empty(), sc_.path() << ": file ends where " << what << " was expected (truncated?)");
    return l;
  }
  [[nodiscard]] std::string where() const { return sc_.path() + " line " + std::to_string(line_no_); }

 private:
  Scanner& sc_;
  long line_no_ = 0;
};

/// Splits "KEY= value" (also "KEY=value"); key "" when the line is not a keyword line.
std::pair<std::string_view, std::string_view> keyword(std::string_view l) {
  const auto eq = l.find('=');
  if (eq == std::string_view::npos) return {{}, l};
  std::string_view k = l.substr(0, eq), v = l.substr(eq + 1);
  while (!k.empty() && k.back() == ' ') k.remove_suffix(1);
  while (!v.empty() && v.front() == ' ') v.remove_prefix(1);
  return {k, v};
}

/// Whitespace-separated numbers of one line.
template <class T>
int parse_row(std::string_view l, T* out, int max) {
  int n = 0;
  const char* p = l.data();
  const char* end = l.data() + l.size();
  while (p < end && n < max) {
    while (p < end && (*p == ' ' || *p == '\t')) ++p;
    if (p == end) break;
    const auto [q, ec] = std::from_chars(p, end, out[n]);
    if (ec != std::errc() || (q < end && *q != ' ' && *q != '\t')) return -1;
    ++n;
    p = q;
  }
  return n;
}

long long count_of(const Lines& ln, std::string_view v, std::string_view key) {
  long long n = -1;
  const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  DEL_REQUIRE(ec == std::errc() && n >= 0, ln.where() << ": " << key << "= '" << v << "' is not a count");
  (void)p;
  return n;
}

std::string vtk_name(long type) {
  switch (type) {
    case 9:
      return "quadrilaterals";
    case 12:
      return "hexahedra";
    case 13:
      return "prisms";
    case 14:
      return "pyramids";
    default:
      return "elements of VTK type " + std::to_string(type);
  }
}

int vtk_nodes(long type) {
  switch (type) {
    case 3:
      return 2;
    case 5:
      return 3;
    case 9:
      return 4;
    case 10:
      return 4;
    case 12:
      return 8;
    case 13:
      return 6;
    case 14:
      return 5;
    default:
      return -1;
  }
}

}  // namespace

VolumeMesh read_su2(const std::string& path) {
  Scanner sc(path);
  Lines ln(sc);
  VolumeMesh m;
  m.source = path;
  m.format = "su2";
  m.sha256 = sha256_hex(sc.bytes());
  std::map<long, long> refused;
  bool have_dim = false, have_elem = false, have_points = false;
  long long n_markers = -1, markers_read = 0;
  for (std::string_view l = ln.next(); !l.empty(); l = ln.next()) {
    const auto [key, value] = keyword(l);
    DEL_REQUIRE(!key.empty(), ln.where() << ": '" << l.substr(0, 60) << "' where a KEYWORD= line was expected");
    if (key == "NDIME") {
      DEL_REQUIRE(count_of(ln, value, key) == 3, ln.where()
                                                     << ": NDIME= " << value << "; a 3-D mesh (NDIME= 3) is needed");
      have_dim = true;
    } else if (key == "NELEM") {
      const long long n = count_of(ln, value, key);
      m.tets.reserve(static_cast<std::size_t>(n));
      long long row[10];
      for (long long e = 0; e < n; ++e) {
        const auto r = ln.need("an element line (NELEM)");
        const int k = parse_row(r, row, 10);
        const int nn = k > 0 ? vtk_nodes(static_cast<long>(row[0])) : -1;
        DEL_REQUIRE(nn > 0 && (k == nn + 1 || k == nn + 2), ln.where() << ": element " << e << " '" << r.substr(0, 60)
                                                                       << "' is not 'VTK-type nodes... [index]'");
        if (row[0] == 10) {
          std::array<int, 4> t{};
          for (int j = 0; j < 4; ++j) {
            DEL_REQUIRE(row[1 + j] >= 0 && row[1 + j] < (1LL << 31),
                        ln.where() << ": element " << e << " names node " << row[1 + j]);
            t[j] = static_cast<int>(row[1 + j]);
          }
          m.tets.push_back(t);
        } else {
          ++refused[static_cast<long>(row[0])];
        }
      }
      have_elem = true;
    } else if (key == "NPOIN") {
      long long c[2] = {-1, -1};
      DEL_REQUIRE(parse_row(value, c, 2) >= 1 && c[0] > 0, ln.where() << ": NPOIN= '" << value << "' is not a count");
      m.nodes.resize(static_cast<std::size_t>(c[0]));
      m.node_ids.resize(static_cast<std::size_t>(c[0]));
      double row[5];
      for (long long i = 0; i < c[0]; ++i) {
        const auto r = ln.need("a point line (NPOIN)");
        const int k = parse_row(r, row, 5);
        DEL_REQUIRE(k == 3 || k == 4, ln.where()
                                          << ": point " << i << " '" << r.substr(0, 60) << "' is not 'x y z [index]'");
        m.nodes[i] = Vec3(row[0], row[1], row[2]);
        m.node_ids[i] = i;
      }
      have_points = true;
    } else if (key == "NMARK") {
      n_markers = count_of(ln, value, key);
    } else if (key == "MARKER_TAG") {
      DEL_REQUIRE(n_markers >= 0, ln.where() << ": MARKER_TAG before NMARK=");
      const std::string name(value);
      const auto [k2, v2] = keyword(ln.need("MARKER_ELEMS="));
      DEL_REQUIRE(k2 == "MARKER_ELEMS", ln.where() << ": MARKER_ELEMS= expected after MARKER_TAG= " << name);
      const long long n = count_of(ln, v2, k2);
      const int group = static_cast<int>(++markers_read);
      m.group_names[group] = name;
      long long row[6];
      for (long long e = 0; e < n; ++e) {
        const auto r = ln.need("a marker element line");
        const int k = parse_row(r, row, 6);
        const int nn = k > 0 ? vtk_nodes(static_cast<long>(row[0])) : -1;
        DEL_REQUIRE(nn > 0 && k == nn + 1, ln.where() << ": marker " << name << " element " << e << " '"
                                                      << r.substr(0, 60) << "' is not 'VTK-type nodes...'");
        if (row[0] == 5) {
          m.tris.push_back({static_cast<int>(row[1]), static_cast<int>(row[2]), static_cast<int>(row[3])});
          m.tri_group.push_back(group);
        } else if (row[0] != 3) {
          ++refused[static_cast<long>(row[0])];
        }
      }
    } else {
      DEL_FAIL(bad_input, ln.where() << ": unknown SU2 keyword '" << key
                                     << "' (NDIME, NELEM, NPOIN, NMARK, MARKER_TAG, MARKER_ELEMS are read)");
    }
  }
  DEL_REQUIRE(have_dim && have_elem && have_points, path << ": NDIME=, NELEM= and NPOIN= are all needed (truncated?)");
  DEL_REQUIRE(n_markers == markers_read,
              path << ": NMARK= " << n_markers << " but " << markers_read << " markers follow (truncated?)");
  if (!refused.empty()) {
    std::ostringstream os;
    bool first = true;
    for (const auto& [type, n] : refused) {
      os << (first ? "" : ", ") << n << " " << vtk_name(type);
      first = false;
    }
    DEL_FAIL(bad_input, path << ": the mesh has " << os.str() << " besides " << m.tets.size()
                             << " tetrahedra; only tetrahedra (and triangles on the markers) are imported");
  }
  DEL_REQUIRE(!m.tets.empty(), path << ": no tetrahedra");
  const long long nn = static_cast<long long>(m.nodes.size());
  for (std::size_t e = 0; e < m.tets.size(); ++e)
    for (int k : m.tets[e])
      DEL_REQUIRE(k < nn, path << ": element " << e << " names point " << k << " but NPOIN= " << nn);
  for (std::size_t e = 0; e < m.tris.size(); ++e)
    for (int k : m.tris[e])
      DEL_REQUIRE(k >= 0 && k < nn, path << ": marker triangle " << e << " names point " << k << " but NPOIN= " << nn);
  return m;
}

VolumeMesh read_volume_mesh(const std::string& path) {
  const auto ends = [&](const std::string& e) {
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".msh")) return read_gmsh(path);
  if (ends(".su2")) return read_su2(path);
  DEL_FAIL(bad_input,
           "mesh file '" << path << "': unknown extension; Gmsh .msh (2.2 or 4.1) and SU2 .su2 are imported");
}

}  // namespace del::meshimport
