#include "libdel/mesh/advfront/mesh_file.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "libdel/core/error.hpp"

namespace del::advfront {
namespace {

template <std::size_t K>
std::vector<std::int32_t> flat(const std::vector<std::array<int, K>>& v) {
  std::vector<std::int32_t> out;
  out.reserve(K * v.size());
  for (const auto& r : v)
    for (int k : r) out.push_back(k);
  return out;
}

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const auto& p : v) out.insert(out.end(), {p.x(), p.y(), p.z()});
  return out;
}

using h5::Dims;

}  // namespace

void write_mesh(const io::OutputFile& out, const TetMesh& m, const Topology& top, const QualityReport& q,
                const MeshInfo& info) {
  const auto& r = out.root();
  const std::uint64_t nn = m.nodes.size(), nt = m.tets.size();
  r.set_attr("n_nodes", static_cast<std::int64_t>(nn));
  r.set_attr("n_tets", static_cast<std::int64_t>(nt));
  r.set_attr("n_fixed_nodes", static_cast<std::int64_t>(info.n_fixed_nodes));
  r.set_attr("fixed_block", info.fixed_block);
  r.write("nodes", flat(m.nodes), Dims{nn, 3});
  r.write("tets", flat(m.tets), Dims{nt, 4});
  r.write("edges", flat(top.edges), Dims{top.edges.size(), 2});
  r.write("faces", flat(top.faces), Dims{top.faces.size(), 3});
  r.write("face_cells", flat(top.face_cells), Dims{top.face_cells.size(), 2});
  r.write("node_tags", top.node_tags);
  const auto b = r.create_group("boundary");
  b.write("faces", flat(top.boundary_faces), Dims{top.boundary_faces.size(), 3});
  std::vector<std::int32_t> tags(top.boundary_tags.begin(), top.boundary_tags.end());
  b.write("tags", tags);
  b.write("face_index", std::vector<std::int32_t>(top.boundary_face_index.begin(), top.boundary_face_index.end()));
  b.write("cells", std::vector<std::int32_t>(top.boundary_cell.begin(), top.boundary_cell.end()));
  const auto s = r.create_group("sizing");
  s.set_attr("growth", info.growth);
  s.set_attr("h_max", info.h_max);
  s.set_attr("resolution", info.resolution);
  const auto g = r.create_group("quality");
  g.write("cell_min_dihedral", q.cell_min_dihedral);
  g.write("cell_radius_ratio", q.cell_radius_ratio);
  g.write("dihedral_hist", q.dihedral_hist);
  g.write("min_dihedral_hist", q.min_dihedral_hist);
  g.write("radius_ratio_hist", q.radius_ratio_hist);
  g.write("worst_cells", std::vector<std::int32_t>(q.worst.begin(), q.worst.end()));
  g.write("worst_centroids", flat(q.worst_centroid), Dims{q.worst_centroid.size(), 3});
  g.set_attr("min_dihedral", q.min_dihedral);
  g.set_attr("max_dihedral", q.max_dihedral);
  g.set_attr("p1_min_dihedral", q.p1_min_dihedral);
  g.set_attr("share_under_10deg", q.share_under_10deg);
  g.set_attr("mean_radius_ratio", q.mean_radius_ratio);
  g.set_attr("min_radius_ratio", q.min_radius_ratio);
}

void write_xdmf(const std::string& h5_path, const std::string& xdmf_path, const TetMesh& m, const Topology& top) {
  const std::string h5 = std::filesystem::path(h5_path).filename().string();
  std::ostringstream x;
  const auto nn = m.nodes.size(), nt = m.tets.size(), nb = top.boundary_faces.size();
  x << "<?xml version=\"1.0\"?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
    << "<Grid Name=\"volume\" GridType=\"Uniform\">\n"
    << "  <Topology TopologyType=\"Tetrahedron\" NumberOfElements=\"" << nt << "\">\n"
    << "    <DataItem Dimensions=\"" << nt << " 4\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << h5
    << ":/tets</DataItem>\n  </Topology>\n"
    << "  <Geometry GeometryType=\"XYZ\">\n    <DataItem Dimensions=\"" << nn
    << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":/nodes</DataItem>\n  </Geometry>\n"
    << "  <Attribute Name=\"min_dihedral_rad\" Center=\"Cell\">\n    <DataItem Dimensions=\"" << nt
    << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5
    << ":/quality/cell_min_dihedral</DataItem>\n  </Attribute>\n"
    << "  <Attribute Name=\"radius_ratio\" Center=\"Cell\">\n    <DataItem Dimensions=\"" << nt
    << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5
    << ":/quality/cell_radius_ratio</DataItem>\n  </Attribute>\n</Grid>\n"
    << "<Grid Name=\"boundary\" GridType=\"Uniform\">\n"
    << "  <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << nb << "\">\n"
    << "    <DataItem Dimensions=\"" << nb << " 3\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << h5
    << ":/boundary/faces</DataItem>\n  </Topology>\n"
    << "  <Geometry GeometryType=\"XYZ\">\n    <DataItem Dimensions=\"" << nn
    << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":/nodes</DataItem>\n  </Geometry>\n"
    << "  <Attribute Name=\"tag\" Center=\"Cell\">\n    <DataItem Dimensions=\"" << nb
    << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << h5 << ":/boundary/tags</DataItem>\n  </Attribute>\n"
    << "</Grid>\n</Domain>\n</Xdmf>\n";
  io::write_text_atomically(xdmf_path, x.str());
}

}  // namespace del::advfront
