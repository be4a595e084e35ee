// Edge topology: unique sorted edges, tet-to-edge map, outward-oriented boundary groups.
#include "libdel/fluid/edge_topology.hpp"

#include <algorithm>
#include <array>
#include <cstdint>

#include <Eigen/Geometry>

#include "libdel/core/error.hpp"

namespace del::fluid {

namespace {

std::uint64_t edge_key(Index a, Index b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

using Triple = std::array<Index, 3>;

Triple sorted(Index a, Index b, Index c) {
  Triple t{a, b, c};
  std::sort(t.begin(), t.end());
  return t;
}

double orientation(const Points3& x, Index a, Index b, Index c, Index d) {
  const Eigen::Vector3d e1 = x.row(b) - x.row(a);
  const Eigen::Vector3d e2 = x.row(c) - x.row(a);
  const Eigen::Vector3d e3 = x.row(d) - x.row(a);
  return e1.dot(e2.cross(e3));
}

}  // namespace

const BoundaryGroup* EdgeTopology::find(BoundaryKind kind) const {
  for (const auto& g : group)
    if (g.kind == kind) return &g;
  return nullptr;
}

EdgeTopology build_edge_topology(const Points3& x, const Tets& tets, const BoundaryFaces& faces,
                                 const LocalNumbering& numbering) {
  EdgeTopology t;
  t.n_nodes = static_cast<Index>(x.rows());
  t.n_owned = numbering.n_owned < 0 ? t.n_nodes : numbering.n_owned;
  const Index n_t = static_cast<Index>(tets.rows());
  DEL_REQUIRE(n_t > 0, "the mesh has no tetrahedra");
  DEL_REQUIRE(faces.tri.rows() == static_cast<Eigen::Index>(faces.tag.size()),
              "boundary faces: " << faces.tri.rows() << " triangles but " << faces.tag.size() << " tags");
  DEL_REQUIRE(t.n_owned <= t.n_nodes, "local mesh: " << t.n_owned << " owned nodes of " << t.n_nodes);
  DEL_REQUIRE(numbering.node_global.empty() || numbering.node_global.size() == static_cast<std::size_t>(t.n_nodes),
              "local mesh: " << numbering.node_global.size() << " global node numbers for " << t.n_nodes << " nodes");
  DEL_REQUIRE(
      numbering.face_global.empty() || numbering.face_global.size() == faces.tag.size(),
      "local mesh: " << numbering.face_global.size() << " global face numbers for " << faces.tag.size() << " faces");
  t.node_global.assign(numbering.node_global.begin(), numbering.node_global.end());
  DEL_REQUIRE(numbering.ghost_layers >= 1 && numbering.ghost_layers <= 8,
              "local mesh: " << numbering.ghost_layers << " ghost layers (1 to 8)");
  t.ghost_layers = numbering.ghost_layers;

  // Cells, positively oriented (swap two nodes of a negative one).
  t.tet = tets;
  for (Index c = 0; c < n_t; ++c) {
    for (int j = 0; j < 4; ++j)
      DEL_REQUIRE(t.tet(c, j) >= 0 && t.tet(c, j) < t.n_nodes,
                  "tet " << c << " refers to node " << t.tet(c, j) << " of " << t.n_nodes);
    const double o = orientation(x, t.tet(c, 0), t.tet(c, 1), t.tet(c, 2), t.tet(c, 3));
    DEL_REQUIRE(o != 0.0, "tet " << c << " is degenerate (zero volume)");
    if (o < 0.0) std::swap(t.tet(c, 2), t.tet(c, 3));
  }

  // Unique edges, sorted by the (low, high) global numbers of their ends and oriented low ->
  // high in global numbers: a rank's edges come in the serial order and orientation.
  auto key_of = [&](Index a, Index b) { return edge_key(t.global(a), t.global(b)); };
  struct KeyedEdge {
    std::uint64_t key;
    Index from, to;  // local nodes, from = the lower global number
  };
  std::vector<KeyedEdge> keyed;
  keyed.reserve(static_cast<std::size_t>(n_t) * 6);
  for (Index c = 0; c < n_t; ++c)
    for (const auto& pr : tet_edge_pair) {
      Index a = t.tet(c, pr[0]), b = t.tet(c, pr[1]);
      if (t.global(b) < t.global(a)) std::swap(a, b);
      keyed.push_back({key_of(a, b), a, b});
    }
  std::sort(keyed.begin(), keyed.end(), [](const KeyedEdge& p, const KeyedEdge& q) { return p.key < q.key; });
  keyed.erase(
      std::unique(keyed.begin(), keyed.end(), [](const KeyedEdge& p, const KeyedEdge& q) { return p.key == q.key; }),
      keyed.end());
  std::vector<std::uint64_t> keys(keyed.size());
  t.edge.resize(static_cast<Eigen::Index>(keyed.size()), 2);
  for (std::size_t e = 0; e < keyed.size(); ++e) {
    keys[e] = keyed[e].key;
    t.edge(static_cast<Eigen::Index>(e), 0) = keyed[e].from;
    t.edge(static_cast<Eigen::Index>(e), 1) = keyed[e].to;
  }
  t.tet_edge.resize(n_t, 6);
  t.tet_edge_forward.assign(static_cast<std::size_t>(n_t), 0);
  for (Index c = 0; c < n_t; ++c)
    for (int j = 0; j < 6; ++j) {
      const Index a = t.tet(c, tet_edge_pair[j][0]), b = t.tet(c, tet_edge_pair[j][1]);
      t.tet_edge(c, j) = static_cast<Index>(std::lower_bound(keys.begin(), keys.end(), key_of(a, b)) - keys.begin());
      if (t.global(a) < t.global(b)) t.tet_edge_forward[static_cast<std::size_t>(c)] |= std::uint8_t(1u << j);
    }

  // Boundary faces: find the owning tet's opposite node and orient the face away from it.
  std::vector<std::pair<Triple, Index>> tet_faces;
  tet_faces.reserve(static_cast<std::size_t>(n_t) * 4);
  for (Index c = 0; c < n_t; ++c)
    for (int skip = 0; skip < 4; ++skip) {
      Index v[3];
      int m = 0;
      for (int j = 0; j < 4; ++j)
        if (j != skip) v[m++] = t.tet(c, j);
      tet_faces.emplace_back(sorted(v[0], v[1], v[2]), t.tet(c, skip));
    }
  std::sort(tet_faces.begin(), tet_faces.end());

  std::vector<std::vector<Index>> faces_of_kind(n_boundary_kinds);
  const Index n_f = static_cast<Index>(faces.tri.rows());
  Tris oriented(n_f, 3);
  for (Index f = 0; f < n_f; ++f) {
    const auto it = faces.kind_of.find(faces.tag[static_cast<std::size_t>(f)]);
    DEL_REQUIRE(it != faces.kind_of.end(), "boundary face " << f << " has tag "
                                                            << faces.tag[static_cast<std::size_t>(f)]
                                                            << " with no boundary kind assigned");
    const Index a = faces.tri(f, 0), b = faces.tri(f, 1), c = faces.tri(f, 2);
    const Triple key = sorted(a, b, c);
    const auto hit = std::lower_bound(tet_faces.begin(), tet_faces.end(), std::make_pair(key, Index{-1}));
    DEL_REQUIRE(hit != tet_faces.end() && hit->first == key,
                "boundary face " << f << " (" << a << ", " << b << ", " << c << ") is not a face of any tet");
    const bool inward = orientation(x, a, b, c, hit->second) > 0.0;  // opposite node on the normal side
    oriented(f, 0) = a;
    oriented(f, 1) = inward ? c : b;
    oriented(f, 2) = inward ? b : c;
    faces_of_kind[static_cast<std::size_t>(it->second)].push_back(f);
  }

  for (int k = 0; k < n_boundary_kinds; ++k) {
    const auto& list = faces_of_kind[static_cast<std::size_t>(k)];
    if (list.empty()) continue;
    BoundaryGroup g;
    g.kind = static_cast<BoundaryKind>(k);
    g.face.resize(static_cast<Eigen::Index>(list.size()), 3);
    g.face_global.resize(list.size());
    g.face_counted.resize(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Index f = list[i];
      g.face.row(static_cast<Eigen::Index>(i)) = oriented.row(f);
      g.face_global[i] = numbering.face_global.empty() ? f : numbering.face_global[static_cast<std::size_t>(f)];
      // Counted by the rank owning the face's lowest-numbered node (a local face touches an owned
      // node, so that rank holds it): each face enters a global sum exactly once.
      Index low = oriented(f, 0);
      for (int j = 1; j < 3; ++j)
        if (t.global(oriented(f, j)) < t.global(low)) low = oriented(f, j);
      g.face_counted[i] = static_cast<char>(low < t.n_owned);
    }
    g.node.assign(g.face.data(), g.face.data() + g.face.size());
    std::sort(g.node.begin(), g.node.end());
    g.node.erase(std::unique(g.node.begin(), g.node.end()), g.node.end());
    g.face_local.resize(g.face.rows(), 3);
    for (Eigen::Index i = 0; i < g.face.rows(); ++i)
      for (int j = 0; j < 3; ++j)
        g.face_local(i, j) =
            static_cast<Index>(std::lower_bound(g.node.begin(), g.node.end(), g.face(i, j)) - g.node.begin());
    t.group.push_back(std::move(g));
  }
  return t;
}

}  // namespace del::fluid
