#pragma once
// Local reconnection of a tetrahedral mesh that keeps its boundary: edge removal and the 2-3
// face swap. Edge removal replaces the ring of m cells around an interior edge (a, b) by the
// 2(m-2) cells of the best triangulation of the ring polygon joined to a and to b, found by
// dynamic programming over the polygon's triangulations (Shewchuk, "Two discrete optimization
// algorithms for the topological improvement of tetrahedral meshes", 2002); m = 3 is the 3-2
// swap, m = 4 the 4-4 swap. The 2-3 swap replaces two cells sharing a face by three around the
// segment joining their far vertices (Joe, SIAM J. Sci. Comput. 16, 1995). A change is kept only
// if it raises the smallest mean ratio of the cells it replaces and every new cell is positive
// (exact orientation: the new cells then tile the same polyhedron). Boundary faces are never
// swapped: an edge on the boundary has an open ring, a boundary face has one cell.
#include <cstdint>

#include "libdel/mesh/advfront/cell_set.hpp"
#include "libdel/mesh/advfront/key_map.hpp"

namespace del::advfront {

/// Largest ring an edge removal considers (the search costs m^3).
constexpr int kMaxEdgeRing = 7;

/// Edges (a < b, packed a * 2^32 + b) whose removal was tried without gain in this round: a
/// cell under the target shares most of its edges with other such cells, and a ring that did
/// not improve rarely does after a change elsewhere in the round. With the scratch list of an
/// edge's cells (this runs for every edge of ~100 k cells: no allocation per edge).
struct EdgeMemo {
  KeyMap tried;
  std::vector<int> around;
};

/// Tries to remove each edge of cell t not in `memo`; true when one was removed. Edges tried
/// without gain go into `memo`.
bool remove_an_edge(CellSet& m, int t, EdgeMemo& memo);

/// Tries the 2-3 swap on each face of cell t; true when one was done.
bool swap_a_face(CellSet& m, int t);

}  // namespace del::advfront
