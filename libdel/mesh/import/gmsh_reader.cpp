// Gmsh .msh reader, versions 2.2 and 4.1, ASCII and binary. The layouts follow the Gmsh
// reference manual, section "MSH file format" (Gmsh 4.8): version 2.2 (legacy) stores each
// node as (id, x, y, z) and each element as (id, type, tags..., nodes...), binary elements in
// blocks headed by (type, count, number of tags); version 4.1 groups nodes and elements in
// entity blocks, uses size_t for counts and tags in binary, and gives physical groups through
// the $Entities section.
#include <array>
#include <map>
#include <sstream>

#include "libdel/mesh/import/node_ids.hpp"
#include "libdel/mesh/import/scanner.hpp"
#include "libdel/mesh/import/sha256.hpp"
#include "libdel/mesh/import/volume_mesh.hpp"

namespace del::meshimport {
namespace {

constexpr int kTri = 2, kTet = 4;

/// Nodes per element of Gmsh types 1..19 (manual, "MSH file format version 4.1"); -1 unknown.
int nodes_of_type(long type) {
  static constexpr int n[] = {-1, 2, 3, 4, 4, 8, 6, 5, 3, 6, 9, 10, 27, 18, 14, 1, 8, 20, 15, 13};
  return type >= 1 && type <= 19 ? n[type] : -1;
}

std::string type_name(long type) {
  switch (type) {
    case 3:
      return "quadrangles";
    case 5:
      return "hexahedra";
    case 6:
      return "prisms";
    case 7:
      return "pyramids";
    case 9:
      return "second-order triangles";
    case 10:
      return "second-order quadrangles";
    case 11:
      return "second-order tetrahedra";
    case 12:
    case 17:
      return "second-order hexahedra";
    case 13:
    case 18:
      return "second-order prisms";
    case 14:
    case 19:
      return "second-order pyramids";
    case 16:
      return "second-order quadrangles";
    default:
      return "elements of Gmsh type " + std::to_string(type);
  }
}

/// Lines (1, 8) and points (15) are skipped: they are the geometry's edges and corners.
bool ignored_type(long type) { return type == 1 || type == 8 || type == 15; }

struct Collected {
  std::vector<long long> node_ids;
  std::vector<Vec3> nodes;
  std::vector<long long> tet_nodes, tri_nodes;  // file node ids, 4 resp. 3 per element
  std::vector<int> tri_group;
  std::map<long, long> refused;      // element type -> count
  std::map<int, std::string> names;  // dim-2 physical group -> name
};

void add_element(Collected& c, long type, const long long* nodes, int group) {
  if (type == kTet) {
    c.tet_nodes.insert(c.tet_nodes.end(), nodes, nodes + 4);
  } else if (type == kTri) {
    c.tri_nodes.insert(c.tri_nodes.end(), nodes, nodes + 3);
    c.tri_group.push_back(group);
  } else if (!ignored_type(type)) {
    ++c.refused[type];
  }
}

void expect(Scanner& sc, std::string_view marker, bool binary = false) {
  const auto t = sc.token();
  DEL_REQUIRE(!t.empty(), sc.path() << ": file ends where " << marker << " was expected (truncated?)");
  DEL_REQUIRE(t == marker, sc.where(binary)
                               << ": found '" << t.substr(0, 40) << "' where " << marker
                               << " was expected (a count in the section is wrong, or the file is damaged)");
}

void read_physical_names(Scanner& sc, Collected& c) {
  const long long n = sc.integer("number of physical names");
  sc.rest_of_line();
  for (long long i = 0; i < n; ++i) {
    const std::string line(sc.rest_of_line());
    std::istringstream is(line);
    int dim = 0, tag = 0;
    is >> dim >> tag;
    const auto q0 = line.find('"'), q1 = line.rfind('"');
    DEL_REQUIRE(is && q0 != std::string::npos && q1 > q0,
                sc.path() << ": $PhysicalNames line '" << line << "' is not: dim tag \"name\"");
    if (dim == 2) c.names[tag] = line.substr(q0 + 1, q1 - q0 - 1);
  }
  expect(sc, "$EndPhysicalNames");
}

// ---------------------------------------------------------------- version 2.2

void read_nodes22(Scanner& sc, Collected& c, bool binary) {
  const long long n = sc.integer("node count");
  DEL_REQUIRE(n > 0 && n < (1LL << 31), sc.where() << ": node count " << n);
  c.node_ids.resize(static_cast<std::size_t>(n));
  c.nodes.resize(static_cast<std::size_t>(n));
  if (binary) sc.skip_newline();
  for (long long i = 0; i < n; ++i) {
    if (binary) {
      c.node_ids[i] = sc.binary<std::int32_t>("a node id");
      for (int k = 0; k < 3; ++k) c.nodes[i][k] = sc.binary<double>("a node coordinate");
    } else {
      c.node_ids[i] = sc.integer("node id");
      for (int k = 0; k < 3; ++k) c.nodes[i][k] = sc.number("node coordinate");
    }
  }
  expect(sc, "$EndNodes", binary);
}

void read_elements22(Scanner& sc, Collected& c, bool binary) {
  const long long n = sc.integer("element count");
  DEL_REQUIRE(n >= 0, sc.where() << ": element count " << n);
  long long nodes[32];
  if (binary) {
    sc.skip_newline();
    long long done = 0;
    while (done < n) {
      const long type = sc.binary<std::int32_t>("an element block header");
      const long count = sc.binary<std::int32_t>("an element block header");
      const long ntags = sc.binary<std::int32_t>("an element block header");
      const int nn = nodes_of_type(type);
      DEL_REQUIRE(nn > 0 && count > 0 && ntags >= 0 && done + count <= n,
                  sc.where(true) << ": element block of " << count << " elements of type " << type << " with " << ntags
                                 << " tags is not a valid Gmsh 2.2 binary block");
      for (long e = 0; e < count; ++e) {
        sc.binary<std::int32_t>("an element id");
        int group = 0;
        for (long k = 0; k < ntags; ++k) {
          const int v = sc.binary<std::int32_t>("an element tag");
          if (k == 0 || (k == 1 && group == 0)) group = v;  // physical group, else the entity
        }
        for (int k = 0; k < nn; ++k) nodes[k] = sc.binary<std::int32_t>("an element node");
        add_element(c, type, nodes, group);
      }
      done += count;
    }
  } else {
    for (long long e = 0; e < n; ++e) {
      sc.integer("element id");
      const long type = static_cast<long>(sc.integer("element type"));
      const long long ntags = sc.integer("number of element tags");
      int group = 0;
      for (long long k = 0; k < ntags; ++k) {
        const long long v = sc.integer("element tag");
        if (k == 0 || (k == 1 && group == 0)) group = static_cast<int>(v);  // physical group, else the entity
      }
      const int nn = nodes_of_type(type);
      DEL_REQUIRE(nn > 0, sc.where() << ": element type " << type << " is not one Gmsh 2.2 defines");
      for (int k = 0; k < nn; ++k) nodes[k] = sc.integer("element node");
      add_element(c, type, nodes, group);
    }
  }
  expect(sc, "$EndElements", binary);
}

// ---------------------------------------------------------------- version 4.1

/// Reads a 4.1 count/tag field: size_t in binary, a decimal integer in ASCII.
struct Reader41 {
  Scanner& sc;
  bool binary;
  long long size(const char* what) {
    return binary ? static_cast<long long>(sc.binary<std::uint64_t>(what)) : sc.integer(what);
  }
  long long i32(const char* what) { return binary ? sc.binary<std::int32_t>(what) : sc.integer(what); }
  double f64(const char* what) { return binary ? sc.binary<double>(what) : sc.number(what); }
};

std::map<int, int> read_entities41(Reader41& r) {
  // Physical tag of each surface entity (0 when it has none).
  std::map<int, int> surface_physical;
  long long count[4];
  for (auto& n : count) n = r.size("an entity count");
  for (int dim = 0; dim < 4; ++dim)
    for (long long e = 0; e < count[dim]; ++e) {
      const int tag = static_cast<int>(r.i32("an entity tag"));
      for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) r.f64("an entity coordinate");
      const long long np = r.size("a physical tag count");
      int first = 0;
      for (long long k = 0; k < np; ++k) {
        const int v = static_cast<int>(r.i32("a physical tag"));
        if (k == 0) first = v;
      }
      if (dim == 2) surface_physical[tag] = first;
      if (dim > 0) {
        const long long nb = r.size("a bounding entity count");
        for (long long k = 0; k < nb; ++k) r.i32("a bounding entity tag");
      }
    }
  return surface_physical;
}

void read_nodes41(Reader41& r, Collected& c) {
  const long long blocks = r.size("node block count"), n = r.size("node count");
  r.size("smallest node tag");
  r.size("largest node tag");
  DEL_REQUIRE(n > 0 && n < (1LL << 31) && blocks > 0, r.sc.where(r.binary)
                                                          << ": " << n << " nodes in " << blocks << " blocks");
  c.node_ids.reserve(static_cast<std::size_t>(n));
  c.nodes.reserve(static_cast<std::size_t>(n));
  for (long long b = 0; b < blocks; ++b) {
    const long long dim = r.i32("a node block's entity dimension");
    r.i32("a node block's entity tag");
    const long long parametric = r.i32("a node block's parametric flag");
    const long long m = r.size("a node block's node count");
    DEL_REQUIRE(m >= 0 && static_cast<long long>(c.nodes.size()) + m <= n,
                r.sc.where(r.binary) << ": node block " << b + 1 << " holds " << m << " nodes, more than the " << n
                                     << " announced");
    for (long long i = 0; i < m; ++i) c.node_ids.push_back(r.size("a node tag"));
    for (long long i = 0; i < m; ++i) {
      Vec3 x;
      for (int k = 0; k < 3; ++k) x[k] = r.f64("a node coordinate");
      for (long long k = 0; k < (parametric ? dim : 0); ++k) r.f64("a node parameter");
      c.nodes.push_back(x);
    }
  }
  DEL_REQUIRE(static_cast<long long>(c.nodes.size()) == n,
              r.sc.path() << ": $Nodes announces " << n << " nodes but its blocks hold " << c.nodes.size());
  expect(r.sc, "$EndNodes", r.binary);
}

void read_elements41(Reader41& r, Collected& c, const std::map<int, int>& surface_physical) {
  const long long blocks = r.size("element block count"), n = r.size("element count");
  r.size("smallest element tag");
  r.size("largest element tag");
  DEL_REQUIRE(n >= 0 && blocks >= 0, r.sc.where(r.binary) << ": " << n << " elements in " << blocks << " blocks");
  long long done = 0, nodes[32];
  for (long long b = 0; b < blocks; ++b) {
    const long long dim = r.i32("an element block's entity dimension");
    const int entity = static_cast<int>(r.i32("an element block's entity tag"));
    const long type = static_cast<long>(r.i32("an element block's element type"));
    const long long m = r.size("an element block's element count");
    const int nn = nodes_of_type(type);
    DEL_REQUIRE(nn > 0, r.sc.where(r.binary)
                            << ": element block " << b + 1 << " has element type " << type
                            << ", which this reader does not know; only tetrahedra (type 4) are imported");
    DEL_REQUIRE(m >= 0 && done + m <= n, r.sc.where(r.binary) << ": element block " << b + 1 << " holds " << m
                                                              << " elements, more than the " << n << " announced");
    int group = entity;
    if (dim == 2) {
      const auto it = surface_physical.find(entity);
      if (it != surface_physical.end() && it->second != 0) group = it->second;
    }
    for (long long e = 0; e < m; ++e) {
      r.size("an element tag");
      for (int k = 0; k < nn; ++k) nodes[k] = r.size("an element node");
      add_element(c, type, nodes, group);
    }
    done += m;
  }
  DEL_REQUIRE(done == n, r.sc.path() << ": $Elements announces " << n << " elements but its blocks hold " << done);
  expect(r.sc, "$EndElements", r.binary);
}

}  // namespace

VolumeMesh read_gmsh(const std::string& path) {
  Scanner sc(path);
  expect(sc, "$MeshFormat");
  const auto version = std::string(sc.need("the format version"));
  const long long file_type = sc.integer("the file type");
  const long long data_size = sc.integer("the data size");
  const bool binary = file_type == 1;
  DEL_REQUIRE(file_type == 0 || file_type == 1,
              path << ": file type " << file_type << " (0 ASCII or 1 binary expected)");
  DEL_REQUIRE(version == "2.2" || version == "4.1",
              path << ": Gmsh format " << version << "; versions 2.2 and 4.1 are read (gmsh -format msh41 or msh22)");
  DEL_REQUIRE(data_size == 8, path << ": data size " << data_size << "; only 8 (64-bit size_t and double) is read");
  if (binary) {
    sc.skip_newline();
    const std::int32_t one = sc.binary<std::int32_t>("the binary byte-order word");
    DEL_REQUIRE(one == 1, path << ": the byte-order word reads " << one
                               << ", not 1: the file was written on a machine of the other endianness");
  }
  expect(sc, "$EndMeshFormat");
  const bool v41 = version == "4.1";
  Collected c;
  std::map<int, int> surface_physical;
  Reader41 r{sc, binary};
  bool have_nodes = false, have_elements = false;
  for (;;) {
    const auto t = std::string(sc.token());
    if (t.empty()) break;
    DEL_REQUIRE(t[0] == '$', sc.where() << ": '" << t.substr(0, 40) << "' where a $Section was expected");
    if (t == "$PhysicalNames") {
      read_physical_names(sc, c);
    } else if (t == "$Entities" && v41) {
      if (binary) sc.skip_newline();
      surface_physical = read_entities41(r);
      expect(sc, "$EndEntities", binary);
    } else if (t == "$Nodes") {
      if (v41) {
        if (binary) sc.skip_newline();
        read_nodes41(r, c);
      } else {
        read_nodes22(sc, c, binary);
      }
      have_nodes = true;
    } else if (t == "$Elements") {
      if (v41) {
        if (binary) sc.skip_newline();
        read_elements41(r, c, surface_physical);
      } else {
        read_elements22(sc, c, binary);
      }
      have_elements = true;
    } else {
      // $Periodic, $NodeData, $PartitionedEntities, ...: not needed for the mesh; skipped.
      const std::string end = "$End" + t.substr(1);
      DEL_REQUIRE(sc.skip_past(end), path << ": section " << t << " has no " << end << " (truncated?)");
    }
  }
  DEL_REQUIRE(have_nodes, path << ": no $Nodes section (truncated?)");
  DEL_REQUIRE(have_elements, path << ": no $Elements section (truncated?)");
  if (!c.refused.empty()) {
    std::ostringstream os;
    bool first = true;
    for (const auto& [type, n] : c.refused) {
      os << (first ? "" : ", ") << n << " " << type_name(type);
      first = false;
    }
    DEL_FAIL(bad_input, path << ": the mesh has " << os.str() << " besides " << c.tet_nodes.size() / 4
                             << " tetrahedra; only linear tetrahedra (and triangles on the boundary) are imported");
  }
  DEL_REQUIRE(!c.tet_nodes.empty(), path << ": no tetrahedra (is this a surface mesh? mesh the volume with gmsh -3)");
  VolumeMesh m;
  m.source = path;
  m.format = "gmsh " + version + (binary ? " binary" : " ASCII");
  m.sha256 = sha256_hex(sc.bytes());
  const NodeIdMap ids(c.node_ids, path);
  m.tets.resize(c.tet_nodes.size() / 4);
  for (std::size_t e = 0; e < m.tets.size(); ++e)
    for (int k = 0; k < 4; ++k) m.tets[e][k] = ids.row(c.tet_nodes[4 * e + k], "a tetrahedron");
  m.tris.resize(c.tri_nodes.size() / 3);
  for (std::size_t e = 0; e < m.tris.size(); ++e)
    for (int k = 0; k < 3; ++k) m.tris[e][k] = ids.row(c.tri_nodes[3 * e + k], "a triangle");
  m.tri_group = std::move(c.tri_group);
  for (int g : m.tri_group) {
    const auto it = c.names.find(g);
    m.group_names[g] = it == c.names.end() ? "" : it->second;
  }
  m.nodes = std::move(c.nodes);
  m.node_ids = std::move(c.node_ids);
  return m;
}

}  // namespace del::meshimport
