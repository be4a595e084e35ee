#pragma once
// Spanwise slab partition of a tetrahedral mesh with ghost layers (docs/architecture.md, "Parallel
// design"). N ranks each own the nodes of one slab y in [cut_{r-1}, cut_r), the slabs holding
// equal node counts (nodes on a cut plane are split by global index); every rank also holds L
// layers of ghost nodes (layer k: at edge distance k from its owned nodes). Local numbering is
// owned nodes first, then ghost layer 1, 2, ... each in ascending global order, so loops over
// owned nodes run over 0..n_owned and an exchange rewrites one contiguous tail.
#include <cstdint>
#include <vector>

#include "libdel/core/arrays.hpp"

namespace del::par {

/// What one rank holds.
struct RankPart {
  std::vector<Index> local_to_global;  ///< n_local, owned first then ghost layers
  std::vector<Index> layer_offsets;    ///< L + 2 entries: [0, n_owned, end of layer 1, ..., n_local]
  std::vector<Index> tets;             ///< local connectivity (k x 4) of every tet whose nodes are all local
  std::vector<Index> tet_global;       ///< global index of each local tet
  /// Exchange lists, per neighbour rank: `recv` are local ghost indices filled from that rank,
  /// `send` are local owned indices sent to it; both ordered by global index, so a send list of
  /// rank s towards r matches r's receive list from s entry by entry.
  std::vector<int> neighbours;
  std::vector<Index> recv_ptr, recv, send_ptr, send;
  [[nodiscard]] Index n_owned() const { return layer_offsets[1]; }
  [[nodiscard]] Index n_local() const { return static_cast<Index>(local_to_global.size()); }
};

struct Partition {
  int n_parts = 0, ghost_layers = 0;
  std::vector<double> cuts;         ///< n_parts - 1 planes y = const between slabs, m
  std::vector<std::int32_t> owner;  ///< per global node
  std::vector<RankPart> ranks;
};

/// Partitions `nodes` (n x 3) / `tets` (m x 4) into `n_parts` slabs with `ghost_layers` layers.
Partition partition_slabs(const Points3& nodes, const Tets& tets, int n_parts, int ghost_layers);

}  // namespace del::par
