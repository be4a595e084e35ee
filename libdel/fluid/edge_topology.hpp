#pragma once
// Mesh connectivity in the form the edge-based solver loops over, built once per mesh:
// the unique edges (sorted by their end nodes' global numbers, low then high, and oriented from the
// lower global number to the higher: on a rank's local mesh the same order and orientation as in
// the serial mesh, so every owned node sums the same terms in the same order, bit for bit),
// the six edges of every tetrahedron (to rebuild edge coefficients when nodes move), and the
// boundary faces oriented outward and grouped by boundary kind.
#include <map>
#include <cstdint>
#include <span>
#include <vector>

#include "libdel/core/arrays.hpp"

namespace del::fluid {

/// What a boundary face tag means to the flow (docs/method.md section 3).
enum class BoundaryKind {
  slip_wall,    ///< fixed wall, u.n = 0 (tunnel walls, symmetry planes)
  moving_wall,  ///< wall moving with the mesh, (u - U).n = 0 (wing surface)
  far_field,    ///< characteristic (Riemann-invariant) far field, sub- or supersonic, in or out
  extrapolate,  ///< supersonic outlet: every quantity from the interior
};
inline constexpr int n_boundary_kinds = 4;

/// Boundary triangles with an integer tag each (as in mesh.h5) and the kind of every tag.
struct BoundaryFaces {
  Tris tri;                             ///< n_f x 3 node indices (any orientation)
  std::vector<int> tag;                 ///< n_f tags
  std::map<int, BoundaryKind> kind_of;  ///< every tag present must be mapped
};

/// Faces of one boundary kind, and the nodes they touch.
struct BoundaryGroup {
  BoundaryKind kind = BoundaryKind::slip_wall;
  Tris face;                       ///< n x 3 global nodes, ordered so the right-hand normal points out
  Tris face_local;                 ///< the same faces as indices into `node`
  std::vector<Index> node;         ///< unique nodes of these faces, ascending
  std::vector<Index> face_global;  ///< global index of each face (serial: its row in BoundaryFaces)
  std::vector<char> face_counted;  ///< 1 where this rank counts the face in global sums (its
                                   ///< lowest-numbered node is owned here): each face on one rank
};

/// How a rank's local mesh is numbered (libdel/parallel): owned nodes first, and the global
/// number of every local node and face. Empty spans: the serial mesh (identity numbering).
struct LocalNumbering {
  Index n_owned = -1;                  ///< -1: every node owned
  std::span<const Index> node_global;  ///< n_nodes global numbers, or empty (identity)
  std::span<const Index> face_global;  ///< per BoundaryFaces row, or empty (identity)
  /// Ghost layers the exchange refreshes whose cells are all present (every local cell kept):
  /// the solver then computes on the inner layers itself and exchanges less (flow_solver.hpp).
  /// 1: the fluid contract (cells touching owned nodes), an exchange before every use.
  int ghost_layers = 1;
};

struct EdgeTopology {
  Index n_nodes = 0;
  /// Nodes 0..n_owned-1 are owned by this rank, the rest are ghosts (docs/architecture.md: owned
  /// first, ghosts appended). Serial: n_owned = n_nodes. Norms and reductions count owned only.
  Index n_owned = 0;
  int ghost_layers = 1;  ///< LocalNumbering::ghost_layers
  /// Global number of every local node (empty in serial: the identity).
  std::vector<Index> node_global;
  IndexRows<2> edge;      ///< n_e x 2, global(edge(e,0)) < global(edge(e,1)), sorted by them
  Tets tet;               ///< n_t x 4 cells (positively oriented: det[x1-x0,x2-x0,x3-x0] > 0)
  IndexRows<6> tet_edge;  ///< edges of local pairs (0,1),(0,2),(0,3),(1,2),(1,3),(2,3)
  /// Per tet, bit p set when edge tet_edge(c, p) runs from the pair's first local node to its
  /// second (the edge's orientation seen from the tet, for the eta sign without a lookup).
  std::vector<std::uint8_t> tet_edge_forward;
  std::vector<BoundaryGroup> group;  ///< one per kind present, in BoundaryKind order

  [[nodiscard]] Index global(Index i) const {
    return node_global.empty() ? i : node_global[static_cast<std::size_t>(i)];
  }
  [[nodiscard]] Index n_edges() const { return static_cast<Index>(edge.rows()); }
  [[nodiscard]] Index n_tets() const { return static_cast<Index>(tet.rows()); }
  /// The group of a kind, or nullptr when no face has that kind.
  [[nodiscard]] const BoundaryGroup* find(BoundaryKind kind) const;
};

/// Local node pairs of the six tetrahedron edges, in tet_edge column order.
inline constexpr int tet_edge_pair[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

/// Builds the edge topology. Tets with negative orientation (in `x`) are reordered; faces are
/// oriented away from the tet that owns them. Refuses (exit 3) faces that are not tet faces,
/// unmapped tags, out-of-range node indices and degenerate tets. `numbering` names a rank's
/// local mesh (owned count, global numbers); without it the mesh is the serial one.
[[nodiscard]] EdgeTopology build_edge_topology(const Points3& x, const Tets& tets, const BoundaryFaces& faces,
                                               const LocalNumbering& numbering = {});

}  // namespace del::fluid
