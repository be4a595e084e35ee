#include "libdel/mesh/advfront/mesh_reader.hpp"

#include <algorithm>

#include "libdel/core/error.hpp"

namespace del::advfront {
namespace {

// A corrupt or hand-made file must fail here with its name, not later as a wild index.
void require_node_rows(const io::InputFile& mesh, const char* dataset, const std::vector<std::int32_t>& idx,
                       std::uint64_t n_nodes) {
  const auto bad = std::find_if(idx.begin(), idx.end(),
                                [&](std::int32_t k) { return k < 0 || static_cast<std::uint64_t>(k) >= n_nodes; });
  DEL_REQUIRE(bad == idx.end(), mesh.path() << ":/" << dataset << ": node index " << (bad == idx.end() ? 0 : *bad)
                                            << " out of range 0.." << n_nodes << " (the file is damaged)");
}

}  // namespace

MeshData read_mesh(const io::InputFile& mesh, MeshParts parts) {
  const auto& r = mesh.root();
  MeshData m;
  h5::Dims d;
  const auto x = r.read<double>("nodes", {0, 3}, &d);
  const std::uint64_t nn = d[0];
  m.nodes = Eigen::Map<const Points3>(x.data(), static_cast<Eigen::Index>(nn), 3);
  const auto t = r.read<std::int32_t>("tets", {0, 4}, &d);
  require_node_rows(mesh, "tets", t, nn);
  m.tets = Eigen::Map<const Tets>(t.data(), static_cast<Eigen::Index>(d[0]), 4);
  if (parts == MeshParts::volume) return m;
  const auto f = r.read<std::int32_t>("boundary/faces", {0, 3}, &d);
  const std::uint64_t nf = d[0];
  require_node_rows(mesh, "boundary/faces", f, nn);
  m.boundary_faces = Eigen::Map<const Tris>(f.data(), static_cast<Eigen::Index>(nf), 3);
  m.boundary_tags = r.read<std::int32_t>("boundary/tags", {nf});
  return m;
}

}  // namespace del::advfront
