#include "libdel/mesh/import/export.hpp"

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>

#include "libdel/core/error.hpp"
#include "libdel/io/product.hpp"
#include "libdel/mesh/advfront/mesh_reader.hpp"
#include "libdel/mesh/import/tag_map.hpp"

namespace del::meshimport {
namespace {

/// Buffered text/binary output. Doubles in the shortest form that reads back exactly
/// (std::to_chars), so a round trip keeps every coordinate bit.
class Out {
 public:
  explicit Out(const std::string& path) : f_(path, std::ios::binary) {
    DEL_REQUIRE(f_, "cannot write '" << path << "'");
  }
  Out& operator<<(std::string_view s) {
    buf_.append(s);
    flush_if_full();
    return *this;
  }
  Out& num(double v) {
    char b[32];
    const auto r = std::to_chars(b, b + sizeof b, v);
    buf_.append(b, r.ptr);
    return *this;
  }
  Out& num(long long v) {
    char b[24];
    const auto r = std::to_chars(b, b + sizeof b, v);
    buf_.append(b, r.ptr);
    return *this;
  }
  template <class T>
  Out& raw(T v) {
    buf_.append(reinterpret_cast<const char*>(&v), sizeof v);
    flush_if_full();
    return *this;
  }
  void close() {
    f_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
    f_.close();
    DEL_REQUIRE(!f_.fail(), "writing a mesh file failed");
  }

 private:
  void flush_if_full() {
    if (buf_.size() > (1u << 20)) {
      f_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
      buf_.clear();
    }
  }
  std::ofstream f_;
  std::string buf_;
};

/// Triangle rows grouped by group number, groups in order of first appearance.
std::vector<std::pair<int, std::vector<int>>> groups_of(const VolumeMesh& m) {
  std::vector<std::pair<int, std::vector<int>>> g;
  std::map<int, std::size_t> at;
  for (std::size_t t = 0; t < m.tris.size(); ++t) {
    const int k = m.tri_group[t];
    auto [it, fresh] = at.emplace(k, g.size());
    if (fresh) g.push_back({k, {}});
    g[it->second].second.push_back(static_cast<int>(t));
  }
  return g;
}

std::string name_of(const VolumeMesh& m, int group) {
  const auto it = m.group_names.find(group);
  return it != m.group_names.end() && !it->second.empty() ? it->second : tag_name(group);
}

constexpr int kFluidPhysical = 1000;  // physical volume number, kept clear of the face tags

void physical_names(Out& o, const VolumeMesh& m, const std::vector<std::pair<int, std::vector<int>>>& groups) {
  o << "$PhysicalNames\n";
  o.num(static_cast<long long>(groups.size() + 1)) << "\n";
  for (const auto& [g, rows] : groups) {
    o << "2 ";
    o.num(static_cast<long long>(g)) << " \"" << name_of(m, g) << "\"\n";
  }
  o << "3 ";
  o.num(static_cast<long long>(kFluidPhysical)) << " \"fluid\"\n$EndPhysicalNames\n";
}

void write_gmsh22(Out& o, const VolumeMesh& m, bool binary) {
  const auto groups = groups_of(m);
  o << "$MeshFormat\n2.2 " << (binary ? "1" : "0") << " 8\n";
  if (binary) o.raw<std::int32_t>(1) << "\n";
  o << "$EndMeshFormat\n";
  physical_names(o, m, groups);
  o << "$Nodes\n";
  o.num(static_cast<long long>(m.nodes.size())) << "\n";
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    if (binary) {
      o.raw<std::int32_t>(static_cast<std::int32_t>(i + 1));
      for (int k = 0; k < 3; ++k) o.raw<double>(m.nodes[i][k]);
    } else {
      o.num(static_cast<long long>(i + 1));
      for (int k = 0; k < 3; ++k) o << " ", o.num(m.nodes[i][k]);
      o << "\n";
    }
  }
  if (binary) o << "\n";
  o << "$EndNodes\n$Elements\n";
  o.num(static_cast<long long>(m.tris.size() + m.tets.size())) << "\n";
  long long id = 0;
  // Two tags per element: physical group, elementary entity (the same number here).
  for (const auto& [g, rows] : groups) {
    if (binary) o.raw<std::int32_t>(2).raw<std::int32_t>(static_cast<std::int32_t>(rows.size())).raw<std::int32_t>(2);
    for (int t : rows) {
      if (binary) {
        o.raw<std::int32_t>(static_cast<std::int32_t>(++id)).raw<std::int32_t>(g).raw<std::int32_t>(g);
        for (int k : m.tris[t]) o.raw<std::int32_t>(k + 1);
      } else {
        o.num(++id) << " 2 2 ";
        o.num(static_cast<long long>(g)) << " ";
        o.num(static_cast<long long>(g));
        for (int k : m.tris[t]) o << " ", o.num(static_cast<long long>(k + 1));
        o << "\n";
      }
    }
  }
  if (binary) o.raw<std::int32_t>(4).raw<std::int32_t>(static_cast<std::int32_t>(m.tets.size())).raw<std::int32_t>(2);
  for (const auto& c : m.tets) {
    if (binary) {
      o.raw<std::int32_t>(static_cast<std::int32_t>(++id)).raw<std::int32_t>(kFluidPhysical).raw<std::int32_t>(1);
      for (int k : c) o.raw<std::int32_t>(k + 1);
    } else {
      o.num(++id) << " 4 2 ";
      o.num(static_cast<long long>(kFluidPhysical)) << " 1";
      for (int k : c) o << " ", o.num(static_cast<long long>(k + 1));
      o << "\n";
    }
  }
  if (binary) o << "\n";
  o << "$EndElements\n";
}

void write_gmsh41(Out& o, const VolumeMesh& m, bool binary) {
  const auto groups = groups_of(m);
  o << "$MeshFormat\n4.1 " << (binary ? "1" : "0") << " 8\n";
  if (binary) o.raw<std::int32_t>(1) << "\n";
  o << "$EndMeshFormat\n";
  physical_names(o, m, groups);
  const auto sz = [&](std::uint64_t v) -> Out& {
    if (binary) return o.raw<std::uint64_t>(v);
    return o.num(static_cast<long long>(v)) << " ";
  };
  const auto i32 = [&](std::int32_t v) -> Out& {
    if (binary) return o.raw<std::int32_t>(v);
    return o.num(static_cast<long long>(v)) << " ";
  };
  const auto f64 = [&](double v) -> Out& {
    if (binary) return o.raw<double>(v);
    return o.num(v) << " ";
  };
  const auto eol = [&] {
    if (!binary) o << "\n";
  };
  Vec3 lo = m.nodes[0], hi = m.nodes[0];
  for (const auto& p : m.nodes) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Entities: one surface per face tag (entity tag = the tag), one volume (tag 1) bounded by
  // them. Bounding boxes: the whole mesh's (the manual allows any enclosing box).
  o << "$Entities\n";
  sz(0), sz(0), sz(groups.size()), sz(1), eol();
  for (const auto& [g, rows] : groups) {
    i32(g);
    for (int k = 0; k < 3; ++k) f64(lo[k]);
    for (int k = 0; k < 3; ++k) f64(hi[k]);
    sz(1), i32(g), sz(0), eol();
  }
  i32(1);
  for (int k = 0; k < 3; ++k) f64(lo[k]);
  for (int k = 0; k < 3; ++k) f64(hi[k]);
  sz(1), i32(kFluidPhysical), sz(groups.size());
  for (const auto& gr : groups) i32(gr.first);
  eol();
  if (binary) o << "\n";
  o << "$EndEntities\n$Nodes\n";
  const std::uint64_t nn = m.nodes.size();
  sz(1), sz(nn), sz(1), sz(nn), eol();
  i32(3), i32(1), i32(0), sz(nn), eol();
  for (std::uint64_t i = 0; i < nn; ++i) sz(i + 1), eol();
  for (std::uint64_t i = 0; i < nn; ++i) f64(m.nodes[i][0]), f64(m.nodes[i][1]), f64(m.nodes[i][2]), eol();
  if (binary) o << "\n";
  o << "$EndNodes\n$Elements\n";
  const std::uint64_t ne = m.tris.size() + m.tets.size();
  sz(groups.size() + 1), sz(ne), sz(1), sz(ne), eol();
  std::uint64_t id = 0;
  for (const auto& [g, rows] : groups) {
    i32(2), i32(g), i32(2), sz(rows.size()), eol();
    for (int t : rows) {
      sz(++id);
      for (int k : m.tris[t]) sz(static_cast<std::uint64_t>(k) + 1);
      eol();
    }
  }
  i32(3), i32(1), i32(4), sz(m.tets.size()), eol();
  for (const auto& c : m.tets) {
    sz(++id);
    for (int k : c) sz(static_cast<std::uint64_t>(k) + 1);
    eol();
  }
  if (binary) o << "\n";
  o << "$EndElements\n";
}

}  // namespace

VolumeMesh read_mesh_h5(const std::string& path) {
  const io::InputFile f(path, io::schema::mesh);
  const advfront::MeshData file = advfront::read_mesh(f, advfront::MeshParts::with_boundary);
  const auto& x = file.nodes;
  const auto& t = file.tets;
  const auto& bf = file.boundary_faces;
  VolumeMesh m;
  m.source = path;
  m.format = "mesh.h5";
  m.nodes.resize(static_cast<std::size_t>(x.rows()));
  m.node_ids.resize(m.nodes.size());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    m.nodes[static_cast<std::size_t>(i)] = Vec3(x(i, 0), x(i, 1), x(i, 2));
    m.node_ids[static_cast<std::size_t>(i)] = static_cast<long long>(i);
  }
  m.tets.resize(static_cast<std::size_t>(t.rows()));
  for (Eigen::Index c = 0; c < t.rows(); ++c)
    m.tets[static_cast<std::size_t>(c)] = {t(c, 0), t(c, 1), t(c, 2), t(c, 3)};
  m.tris.resize(static_cast<std::size_t>(bf.rows()));
  for (Eigen::Index c = 0; c < bf.rows(); ++c) m.tris[static_cast<std::size_t>(c)] = {bf(c, 0), bf(c, 1), bf(c, 2)};
  m.tri_group.assign(file.boundary_tags.begin(), file.boundary_tags.end());
  for (int g : m.tri_group) m.group_names[g] = tag_name(g);
  return m;
}

void write_gmsh(const VolumeMesh& m, const std::string& path, const std::string& version, bool binary) {
  DEL_REQUIRE(version == "2.2" || version == "4.1", "Gmsh format '" << version << "': 2.2 or 4.1 is written");
  DEL_REQUIRE(!m.nodes.empty() && !m.tets.empty(), "nothing to write to '" << path << "'");
  Out o(path);
  if (version == "2.2")
    write_gmsh22(o, m, binary);
  else
    write_gmsh41(o, m, binary);
  o.close();
}

void write_su2(const VolumeMesh& m, const std::string& path) {
  const auto groups = groups_of(m);
  Out o(path);
  o << "% SU2 mesh written by advfront --export (del.mesh/1 -> su2); 0-based indices\nNDIME= 3\nNELEM= ";
  o.num(static_cast<long long>(m.tets.size())) << "\n";
  for (std::size_t c = 0; c < m.tets.size(); ++c) {
    o << "10";
    for (int k : m.tets[c]) o << " ", o.num(static_cast<long long>(k));
    o << " ", o.num(static_cast<long long>(c)) << "\n";
  }
  o << "NPOIN= ";
  o.num(static_cast<long long>(m.nodes.size())) << "\n";
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    for (int k = 0; k < 3; ++k) o.num(m.nodes[i][k]) << " ";
    o.num(static_cast<long long>(i)) << "\n";
  }
  o << "NMARK= ";
  o.num(static_cast<long long>(groups.size())) << "\n";
  for (const auto& [g, rows] : groups) {
    o << "MARKER_TAG= " << name_of(m, g) << "\nMARKER_ELEMS= ";
    o.num(static_cast<long long>(rows.size())) << "\n";
    for (int t : rows) {
      o << "5";
      for (int k : m.tris[t]) o << " ", o.num(static_cast<long long>(k));
      o << "\n";
    }
  }
  o.close();
}

void write_volume_mesh(const VolumeMesh& m, const std::string& path, const std::string& version, bool binary) {
  const std::string tmp = path + ".tmp";
  const auto ends = [&](const std::string& e) {
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".msh"))
    write_gmsh(m, tmp, version, binary);
  else if (ends(".su2"))
    write_su2(m, tmp);
  else
    DEL_FAIL(bad_input, "'" << path << "': unknown extension; .msh (Gmsh) and .su2 (SU2) are written");
  std::filesystem::rename(tmp, path);
}

}  // namespace del::meshimport
