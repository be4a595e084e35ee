#include "libdel/parallel/partition.hpp"

#include <algorithm>
#include <numeric>

#include "libdel/core/error.hpp"

namespace del::par {
namespace {

// Node-to-node adjacency (the edges of the tets) in compressed rows.
void node_graph(Index n, const Tets& tets, std::vector<Index>& ptr, std::vector<Index>& adj) {
  std::vector<std::vector<Index>> nb(static_cast<std::size_t>(n));
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        if (a != b) nb[static_cast<std::size_t>(tets(t, a))].push_back(tets(t, b));
  ptr.assign(static_cast<std::size_t>(n) + 1, 0);
  adj.clear();
  for (Index i = 0; i < n; ++i) {
    auto& v = nb[static_cast<std::size_t>(i)];
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    adj.insert(adj.end(), v.begin(), v.end());
    ptr[static_cast<std::size_t>(i) + 1] = static_cast<Index>(adj.size());
  }
}

}  // namespace

Partition partition_slabs(const Points3& nodes, const Tets& tets, int n_parts, int ghost_layers) {
  const auto n = static_cast<Index>(nodes.rows());
  DEL_REQUIRE(n_parts >= 1, "partition: --parts must be at least 1, got " << n_parts);
  DEL_REQUIRE(ghost_layers >= 1 && ghost_layers <= 4, "partition: --ghost-layers must be 1 to 4, got " << ghost_layers);
  DEL_REQUIRE(n >= 2 * n_parts,
              "partition: " << n << " nodes cannot make " << n_parts << " slabs of two nodes or more");
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    for (int a = 0; a < 4; ++a)
      DEL_REQUIRE(tets(t, a) >= 0 && tets(t, a) < n,
                  "partition: tet " << t << " names node " << tets(t, a) << ", the mesh has " << n);
  Partition p;
  p.n_parts = n_parts;
  p.ghost_layers = ghost_layers;

  // Slabs of equal node counts along y; ties on a plane split by global index.
  std::vector<Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return nodes(a, 1) < nodes(b, 1); });
  p.owner.assign(static_cast<std::size_t>(n), 0);
  for (Index k = 0; k < n; ++k)
    p.owner[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])] =
        static_cast<std::int32_t>((static_cast<std::int64_t>(k) * n_parts) / n);
  for (int r = 1; r < n_parts; ++r) {
    const Index first = static_cast<Index>((static_cast<std::int64_t>(r) * n + n_parts - 1) / n_parts);
    p.cuts.push_back(0.5 * (nodes(order[static_cast<std::size_t>(first) - 1], 1) +
                            nodes(order[static_cast<std::size_t>(first)], 1)));
  }

  std::vector<Index> ptr, adj;
  node_graph(n, tets, ptr, adj);

  // Per rank: breadth-first layers outward from the owned nodes.
  std::vector<int> layer(static_cast<std::size_t>(n), -1);
  for (int r = 0; r < n_parts; ++r) {
    RankPart part;
    std::vector<Index> front, touched;
    for (Index i = 0; i < n; ++i)
      if (p.owner[static_cast<std::size_t>(i)] == r)
        front.push_back(i), layer[static_cast<std::size_t>(i)] = 0, touched.push_back(i);
    part.local_to_global = front;
    part.layer_offsets = {0, static_cast<Index>(front.size())};
    for (int l = 1; l <= ghost_layers; ++l) {
      std::vector<Index> next;
      for (Index i : front)
        for (Index q = ptr[static_cast<std::size_t>(i)]; q < ptr[static_cast<std::size_t>(i) + 1]; ++q) {
          const Index j = adj[static_cast<std::size_t>(q)];
          if (layer[static_cast<std::size_t>(j)] < 0)
            layer[static_cast<std::size_t>(j)] = l, next.push_back(j), touched.push_back(j);
        }
      std::sort(next.begin(), next.end());
      part.local_to_global.insert(part.local_to_global.end(), next.begin(), next.end());
      part.layer_offsets.push_back(static_cast<Index>(part.local_to_global.size()));
      front = std::move(next);
    }
    // Global to local for this rank (a sorted search keeps memory at the rank's size).
    std::vector<std::pair<Index, Index>> g2l;
    g2l.reserve(part.local_to_global.size());
    for (Index k = 0; k < part.n_local(); ++k) g2l.emplace_back(part.local_to_global[static_cast<std::size_t>(k)], k);
    std::sort(g2l.begin(), g2l.end());
    auto local_of = [&](Index g) -> Index {
      auto it = std::lower_bound(g2l.begin(), g2l.end(), std::make_pair(g, Index{-1}));
      return (it != g2l.end() && it->first == g) ? it->second : -1;
    };
    for (Eigen::Index t = 0; t < tets.rows(); ++t) {
      Index loc[4];
      bool complete = true;
      for (int a = 0; a < 4; ++a) complete = complete && (loc[a] = local_of(tets(t, a))) >= 0;
      if (!complete) continue;
      part.tets.insert(part.tets.end(), loc, loc + 4);
      part.tet_global.push_back(static_cast<Index>(t));
    }
    // Receive lists: ghosts grouped by owner, ascending global index within each.
    std::vector<std::pair<int, Index>> ghosts;  // (owner, global)
    for (Index k = part.n_owned(); k < part.n_local(); ++k) {
      const Index g = part.local_to_global[static_cast<std::size_t>(k)];
      ghosts.emplace_back(p.owner[static_cast<std::size_t>(g)], g);
    }
    std::sort(ghosts.begin(), ghosts.end());
    part.recv_ptr = {0};
    for (std::size_t q = 0; q < ghosts.size(); ++q) {
      if (part.neighbours.empty() || part.neighbours.back() != ghosts[q].first) {
        if (!part.neighbours.empty()) part.recv_ptr.push_back(static_cast<Index>(part.recv.size()));
        part.neighbours.push_back(ghosts[q].first);
      }
      part.recv.push_back(local_of(ghosts[q].second));
    }
    if (!part.neighbours.empty()) part.recv_ptr.push_back(static_cast<Index>(part.recv.size()));
    for (Index i : touched) layer[static_cast<std::size_t>(i)] = -1;
    p.ranks.push_back(std::move(part));
  }

  // Send lists mirror the receive lists: what r receives from s, s sends to r (same order).
  for (int r = 0; r < n_parts; ++r) {
    auto& part = p.ranks[static_cast<std::size_t>(r)];
    part.send_ptr = {0};
    for (int s : part.neighbours) {
      const auto& other = p.ranks[static_cast<std::size_t>(s)];
      const auto it = std::find(other.neighbours.begin(), other.neighbours.end(), r);
      // Ghost relations are symmetric on an edge graph: r's owned nodes reach into s's ghosts.
      DEL_CHECK(it != other.neighbours.end(),
                "partition: rank " << s << " holds ghosts of rank " << r << " but not the reverse");
      const auto q = static_cast<std::size_t>(it - other.neighbours.begin());
      // Local (on r) indices of the nodes s receives from r, in s's order (ascending global).
      std::vector<Index> globals;
      for (Index k = other.recv_ptr[q]; k < other.recv_ptr[q + 1]; ++k)
        globals.push_back(other.local_to_global[static_cast<std::size_t>(other.recv[static_cast<std::size_t>(k)])]);
      // Owned nodes of r are its first n_owned locals, in ascending global order: binary search.
      const auto owned_begin = part.local_to_global.begin(), owned_end = owned_begin + part.n_owned();
      for (Index g : globals) {
        const auto at = std::lower_bound(owned_begin, owned_end, g);
        DEL_CHECK(at != owned_end && *at == g,
                  "partition: node " << g << " sent by rank " << r << " is not owned by it");
        part.send.push_back(static_cast<Index>(at - owned_begin));
      }
      part.send_ptr.push_back(static_cast<Index>(part.send.size()));
    }
  }
  return p;
}

}  // namespace del::par
