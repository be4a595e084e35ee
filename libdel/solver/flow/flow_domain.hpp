#pragma once
// This rank's piece of a flow run's mesh (docs/architecture.md, "Parallel design"): the whole
// mesh on one rank, or on N ranks the rank's slab with its ghost layers from a partition file
// (`--partition part-NxL.h5`, checked against the mesh and the rank count) or made on the fly
// (one ghost layer). Owned nodes come first; `local_to_global` names every local node's global
// number, so the run's outputs gather owned values into global numbering on rank 0.
#include <memory>
#include <string>
#include <vector>

#include "libdel/core/log.hpp"
#include "libdel/fluid/edge_topology.hpp"
#include "libdel/fluid/gas.hpp"
#include "libdel/io/product.hpp"
#include "libdel/parallel/comm.hpp"
#include "libdel/parallel/world.hpp"
#include "libdel/solver/flow/flow_mesh.hpp"

namespace del::flowrun {

struct FlowDomain {
  const par::World* world = nullptr;
  Index n_global = 0;                  ///< nodes of the whole mesh
  Index n_owned = 0;                   ///< owned nodes of this rank (first in the local numbering)
  std::vector<Index> local_to_global;  ///< per local node (serial: the identity)
  std::vector<Index> face_global;      ///< per local boundary face
  std::vector<Index> tet_global;       ///< per local tet
  FlowMesh mesh;                       ///< the local mesh (serial: the whole mesh)
  std::unique_ptr<par::HaloExchange> halo;
  int ghost_layers = 1;  ///< of the partition; with more than 1 every local cell is kept

  [[nodiscard]] bool serial() const { return world->size() == 1; }
  [[nodiscard]] par::Reduction& reduction() const { return world->reduction(); }
  [[nodiscard]] fluid::LocalNumbering numbering() const {
    return {n_owned, local_to_global, face_global, ghost_layers};
  }
  /// The global numbers of the owned nodes.
  [[nodiscard]] std::span<const Index> owned_global() const {
    return std::span<const Index>(local_to_global).first(static_cast<std::size_t>(n_owned));
  }
  /// Collective: the owned nodes of a local nodal field (n_comp contiguous doubles per node, as
  /// State and Points3 store them) in global numbering on rank 0 (n_global x n_comp values);
  /// an empty vector on the other ranks.
  [[nodiscard]] std::vector<double> gather(const double* local, int n_comp) const;
  [[nodiscard]] fluid::State gather(const fluid::State& w) const;
  [[nodiscard]] Points3 gather(const Points3& x) const;
  /// The local nodes of a global nodal field.
  [[nodiscard]] fluid::State scatter(const fluid::State& global) const;
  [[nodiscard]] Points3 scatter(const Points3& global) const;
};

/// The rank's domain of `global` (read from `mesh_file`). `partition_path` empty: one rank
/// needs none, N ranks partition on the fly with one ghost layer and log how to save and reuse
/// a partition. Refuses (exit 3, naming both files) a partition of another mesh or rank count.
[[nodiscard]] FlowDomain make_flow_domain(const par::World& world, FlowMesh global, const io::InputFile& mesh_file,
                                          const std::string& partition_path, const Log& log);

}  // namespace del::flowrun
