#include "libdel/solver/flow/flow_domain.hpp"

#include <numeric>

#include "libdel/core/error.hpp"
#include "libdel/io/schemas.hpp"
#include "libdel/parallel/local_mesh.hpp"
#include "libdel/parallel/partition_file.hpp"

namespace del::flowrun {

FlowDomain make_flow_domain(const par::World& world, FlowMesh global, const io::InputFile& mesh_file,
                            const std::string& partition_path, const Log& log) {
  FlowDomain d;
  d.world = &world;
  d.n_global = static_cast<Index>(global.x.rows());
  const int n_ranks = world.size();
  if (n_ranks == 1 && partition_path.empty()) {
    d.n_owned = d.n_global;
    d.local_to_global.resize(static_cast<std::size_t>(d.n_global));
    std::iota(d.local_to_global.begin(), d.local_to_global.end(), 0);
    d.face_global.resize(global.faces.tag.size());
    std::iota(d.face_global.begin(), d.face_global.end(), 0);
    d.tet_global.resize(static_cast<std::size_t>(global.tets.rows()));
    std::iota(d.tet_global.begin(), d.tet_global.end(), 0);
    d.mesh = std::move(global);
    d.halo = std::make_unique<par::SingleRank>();
    return d;
  }
  par::Partition p;
  if (!partition_path.empty()) {
    const io::InputFile part_file(partition_path, io::schema::partition);
    p = par::read_partition(part_file, &mesh_file, n_ranks);
  } else {
    p = par::partition_slabs(global.x, global.tets, n_ranks, 1);
    if (world.root())
      log.note("partitioned " + mesh_file.path() + " on the fly into " + std::to_string(n_ranks) +
               " spanwise slabs with 1 ghost layer; to make it once and reuse it: partition " + mesh_file.path() +
               " --parts " + std::to_string(n_ranks) + " --ghost-layers 1 -o part-" + std::to_string(n_ranks) +
               "x1.h5, then delrun ... --partition part-" + std::to_string(n_ranks) + "x1.h5");
  }
  DEL_REQUIRE(p.owner.size() == static_cast<std::size_t>(d.n_global), partition_path
                                                                          << " has " << p.owner.size() << " nodes but "
                                                                          << mesh_file.path() << " has " << d.n_global);
  const par::RankPart& part = p.ranks[static_cast<std::size_t>(world.rank())];
  // With more than one ghost layer every local cell is kept, so the solver computes on the inner
  // ghost layers itself and exchanges less often (the same bits: flow_solver.cpp).
  const par::LocalCells cells = p.ghost_layers > 1 ? par::LocalCells::all_local : par::LocalCells::touching_owned;
  const par::LocalMesh m =
      par::build_local_mesh(global.x, global.tets, global.faces.tri, global.faces.tag, part, cells);
  d.ghost_layers = p.ghost_layers;
  d.n_owned = m.n_owned;
  d.local_to_global = m.local_to_global;
  d.face_global = m.face_global;
  d.tet_global = m.tet_global;
  d.mesh.x = m.x;
  d.mesh.tets = m.tets;
  d.mesh.faces.tri = m.faces;
  d.mesh.faces.tag = m.face_tag;
  d.mesh.faces.kind_of = global.faces.kind_of;
  d.halo = world.make_halo(part, 5);
  return d;
}

std::vector<double> FlowDomain::gather(const double* local, int n_comp) const {
  const auto n = static_cast<std::size_t>(n_owned) * static_cast<std::size_t>(n_comp);
  return world->gather_to_root(std::span<const double>(local, n), owned_global(), n_comp, n_global);
}

fluid::State FlowDomain::gather(const fluid::State& w) const {
  const auto all = gather(w.data(), fluid::n_vars);
  if (all.empty()) return {};
  return Eigen::Map<const fluid::State>(all.data(), fluid::n_vars, n_global);
}

Points3 FlowDomain::gather(const Points3& x) const {
  const auto all = gather(x.data(), 3);
  if (all.empty()) return {};
  return Eigen::Map<const Points3>(all.data(), n_global, 3);
}

fluid::State FlowDomain::scatter(const fluid::State& global) const {
  fluid::State out(fluid::n_vars, static_cast<Eigen::Index>(local_to_global.size()));
  for (std::size_t l = 0; l < local_to_global.size(); ++l)
    out.col(static_cast<Eigen::Index>(l)) = global.col(local_to_global[l]);
  return out;
}

Points3 FlowDomain::scatter(const Points3& global) const {
  Points3 out(static_cast<Eigen::Index>(local_to_global.size()), 3);
  for (std::size_t l = 0; l < local_to_global.size(); ++l)
    out.row(static_cast<Eigen::Index>(l)) = global.row(local_to_global[l]);
  return out;
}

}  // namespace del::flowrun
