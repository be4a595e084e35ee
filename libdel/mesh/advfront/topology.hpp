#pragma once
// Connectivity of the finished mesh as the solver reads it (docs/mesh.md): unique edges,
// unique faces with a fixed orientation and the cells on either side, boundary faces, node
// tags; and the locality renumbering (reverse Cuthill-McKee) that keeps a leading block.
#include <array>
#include <cstdint>
#include <vector>

#include "libdel/mesh/advfront/front.hpp"

namespace del::advfront {

struct Topology {
  std::vector<std::array<int, 2>> edges;           ///< i < j, sorted
  std::vector<std::array<int, 3>> faces;           ///< oriented outward of face_cells[.][0]
  std::vector<std::array<int, 2>> face_cells;      ///< [cell the normal leaves, cell it enters or -1]
  std::vector<std::array<int, 3>> boundary_faces;  ///< input triangles (renumbered), outward
  std::vector<int> boundary_tags, boundary_face_index, boundary_cell;
  std::vector<std::int32_t> node_tags;  ///< bit (t-1) set when the node touches a face of tag t
};

/// Builds the topology and checks the contract: every face has one or two cells, the
/// one-cell faces are exactly the input triangles, oriented outward. `tris` are the boundary
/// triangles in output numbering (outward), `tags` their face tags. Exit 1 on a violation.
Topology build_topology(const TetMesh& m, const std::vector<std::array<int, 3>>& tris, const std::vector<int>& tags);

/// Renumbers nodes: [0, keep) stay, the rest in reverse Cuthill-McKee order of the node graph
/// (George & Liu, Computer Solution of Large Sparse Positive Definite Systems, 1981); cells are
/// then sorted by their smallest node. Returns new index of each old node.
std::vector<int> renumber(TetMesh& m, int keep);

}  // namespace del::advfront
