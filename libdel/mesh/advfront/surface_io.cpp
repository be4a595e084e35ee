#include <algorithm>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/mesh/advfront/surface.hpp"

namespace del::advfront {
namespace {

/// Reads whitespace-separated tokens, skipping '#' comments, tracking the line for messages.
class Tokens {
 public:
  explicit Tokens(const std::string& path) : path_(path), in_(path) {
    DEL_REQUIRE(in_, "cannot open surface file '" << path << "'");
  }
  bool next(std::string& tok) {
    for (;;) {
      if (ls_ >> tok) {
        if (tok[0] == '#') {
          ls_.setstate(std::ios::failbit);
          continue;
        }
        return true;
      }
      std::string line;
      if (!std::getline(in_, line)) return false;
      ++line_no_;
      ls_.clear();
      ls_.str(line);
    }
  }
  std::string need(const char* what) {
    std::string t;
    DEL_REQUIRE(next(t), path_ << ": file ends where " << what << " was expected (line " << line_no_ << ")");
    return t;
  }
  double number(const char* what) {
    const std::string t = need(what);
    try {
      std::size_t used = 0;
      const double v = std::stod(t, &used);
      if (used == t.size()) return v;
    } catch (const std::exception&) {
    }
    DEL_FAIL(bad_input, path_ << " line " << line_no_ << ": '" << t << "' is not a number (" << what << ")");
  }
  long integer(const char* what) {
    const double v = number(what);
    DEL_REQUIRE(v == static_cast<double>(static_cast<long>(v)),
                path_ << " line " << line_no_ << ": " << what << " must be an integer, found " << v);
    return static_cast<long>(v);
  }
  [[nodiscard]] int line() const { return line_no_; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ifstream in_;
  std::istringstream ls_;
  int line_no_ = 0;
};

void check_indices(const Surface& s) {
  const long n = s.nodes.rows();
  for (Index t = 0; t < s.tris.rows(); ++t) {
    for (int k = 0; k < 3; ++k)
      DEL_REQUIRE(s.tris(t, k) >= 0 && s.tris(t, k) < n, s.source << ": triangle " << t + 1 << " names vertex "
                                                                  << s.tris(t, k) + 1 << " but the file has " << n
                                                                  << " vertices");
    DEL_REQUIRE(s.tags[t] > 0, s.source << ": triangle " << t + 1 << " has tag " << s.tags[t]
                                        << "; face tags must be positive (docs/wings.md: 1 wing ... 7 ceiling)");
  }
  DEL_REQUIRE(s.tris.rows() > 0, s.source << ": no triangles found");
}

}  // namespace

Surface read_medit(const std::string& path) {
  Tokens tk(path);
  Surface s;
  s.source = path;
  std::vector<double> xyz;
  std::vector<Index> tri;
  std::string t;
  bool have_vertices = false;
  while (tk.next(t)) {
    std::string key = t;
    std::transform(key.begin(), key.end(), key.begin(), ::tolower);
    if (key == "meshversionformatted") {
      tk.need("version");
    } else if (key == "dimension") {
      const long d = tk.integer("dimension");
      DEL_REQUIRE(d == 3, path << ": Dimension " << d << "; a 3-D surface (Dimension 3) is needed");
    } else if (key == "vertices") {
      const long n = tk.integer("vertex count");
      DEL_REQUIRE(n > 0, path << ": Vertices count " << n);
      xyz.resize(3 * n);
      for (long i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) xyz[3 * i + k] = tk.number("vertex coordinate");
        tk.integer("vertex reference");
      }
      have_vertices = true;
    } else if (key == "triangles") {
      const long n = tk.integer("triangle count");
      for (long i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) tri.push_back(static_cast<Index>(tk.integer("triangle vertex") - 1));
        s.tags.push_back(static_cast<int>(tk.integer("triangle reference")));
      }
    } else if (key == "end") {
      break;
    } else {
      // Another section: its count, then records of a size we know for the common ones.
      static const std::pair<const char*, int> sizes[] = {
          {"edges", 3},  {"tetrahedra", 5},       {"quadrilaterals", 5}, {"hexahedra", 9},        {"corners", 1},
          {"ridges", 1}, {"requiredvertices", 1}, {"requirededges", 1},  {"requiredtriangles", 1}};
      int per = -1;
      for (const auto& [name, k] : sizes)
        if (key == name) per = k;
      DEL_REQUIRE(per > 0, path << " line " << tk.line() << ": unknown MEDIT section '" << t << "'");
      const long n = tk.integer("record count");
      for (long i = 0; i < n * per; ++i) tk.need("record");
    }
  }
  DEL_REQUIRE(have_vertices, path << ": no Vertices section");
  s.nodes = Eigen::Map<const Points3>(xyz.data(), static_cast<Eigen::Index>(xyz.size() / 3), 3);
  s.tris = Eigen::Map<const Tris>(tri.data(), static_cast<Eigen::Index>(tri.size() / 3), 3);
  check_indices(s);
  return s;
}

Surface read_gmsh22(const std::string& path) {
  Tokens tk(path);
  Surface s;
  s.source = path;
  std::vector<double> xyz;
  std::vector<long> node_ids;
  std::vector<long> tri_ids;  // gmsh node ids, remapped below
  std::string t;
  while (tk.next(t)) {
    if (t == "$MeshFormat") {
      const double version = tk.number("format version");
      const long filetype = tk.integer("file type");
      tk.need("data size");
      DEL_REQUIRE(version >= 2.0 && version < 3.0 && filetype == 0,
                  path << ": Gmsh format " << version << (filetype ? " binary" : "")
                       << "; only version 2.2 ASCII is read (gmsh -format msh22)");
      DEL_REQUIRE(tk.need("$EndMeshFormat") == "$EndMeshFormat", path << ": malformed $MeshFormat");
    } else if (t == "$Nodes") {
      const long n = tk.integer("node count");
      for (long i = 0; i < n; ++i) {
        node_ids.push_back(tk.integer("node id"));
        for (int k = 0; k < 3; ++k) xyz.push_back(tk.number("node coordinate"));
      }
    } else if (t == "$Elements") {
      const long n = tk.integer("element count");
      for (long i = 0; i < n; ++i) {
        tk.integer("element id");
        const long type = tk.integer("element type");
        const long ntags = tk.integer("tag count");
        long tag = 0;
        for (long k = 0; k < ntags; ++k) {
          const long v = tk.integer("element tag");
          if (k == 0) tag = v;
        }
        static const int nodes_of_type[] = {0, 2, 3, 4, 4, 8, 6, 5, 3, 6, 9, 10, 27, 18, 14, 1};
        DEL_REQUIRE(type >= 1 && type <= 15,
                    path << " line " << tk.line() << ": element type " << type << " is not one this reader knows");
        for (int k = 0; k < nodes_of_type[type]; ++k) {
          const long v = tk.integer("element node");
          if (type == 2) tri_ids.push_back(v);
        }
        if (type == 2) s.tags.push_back(static_cast<int>(tag));
      }
    } else if (t.rfind("$End", 0) == 0) {
      // the end marker of a section read above
    } else if (!t.empty() && t[0] == '$') {
      // Another section ($PhysicalNames, $NodeData, ...): skip to its end marker.
      const std::string end = "$End" + t.substr(1);
      std::string u;
      while (tk.next(u) && u != end) {
      }
    }
  }
  DEL_REQUIRE(!xyz.empty(), path << ": no $Nodes section");
  // Gmsh ids may be sparse: map them to 0..n-1 in file order.
  std::vector<std::pair<long, Index>> order;
  for (std::size_t i = 0; i < node_ids.size(); ++i) order.emplace_back(node_ids[i], static_cast<Index>(i));
  std::sort(order.begin(), order.end());
  std::vector<Index> tri;
  for (long id : tri_ids) {
    auto it = std::lower_bound(order.begin(), order.end(), std::make_pair(id, Index(-1)));
    DEL_REQUIRE(it != order.end() && it->first == id,
                path << ": a triangle names node " << id << ", which is not in $Nodes");
    tri.push_back(it->second);
  }
  s.nodes = Eigen::Map<const Points3>(xyz.data(), static_cast<Eigen::Index>(xyz.size() / 3), 3);
  s.tris = Eigen::Map<const Tris>(tri.data(), static_cast<Eigen::Index>(tri.size() / 3), 3);
  check_indices(s);
  return s;
}

Surface read_surface(const std::string& path) {
  const auto ends = [&](const std::string& e) {
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".mesh")) return read_medit(path);
  if (ends(".msh")) return read_gmsh22(path);
  DEL_FAIL(bad_input, "surface file '" << path << "': unknown extension; use MEDIT .mesh or Gmsh 2.2 .msh");
}

void write_medit(const Surface& s, const std::string& path) {
  std::ofstream out(path);
  DEL_REQUIRE(out, "cannot write '" << path << "'");
  out << "MeshVersionFormatted 2\nDimension 3\nVertices\n" << s.nodes.rows() << "\n" << std::setprecision(17);
  for (Index i = 0; i < s.nodes.rows(); ++i)
    out << s.nodes(i, 0) << " " << s.nodes(i, 1) << " " << s.nodes(i, 2) << " 0\n";
  out << "Triangles\n" << s.tris.rows() << "\n";
  for (Index t = 0; t < s.tris.rows(); ++t)
    out << s.tris(t, 0) + 1 << " " << s.tris(t, 1) + 1 << " " << s.tris(t, 2) + 1 << " " << s.tags[t] << "\n";
  out << "End\n";
  DEL_REQUIRE(out.good(), "writing '" << path << "' failed");
}

void remap_tags(Surface& s, const std::vector<std::pair<int, int>>& map) {
  for (int& t : s.tags)
    for (const auto& [from, to] : map)
      if (t == from) {
        t = to;
        break;
      }
}

}  // namespace del::advfront
