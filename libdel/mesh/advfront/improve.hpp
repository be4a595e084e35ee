#pragma once
// Quality improvement of a tetrahedral mesh without touching its boundary. Each pass: local
// reconnection of the cells under a target mean ratio (edge removal, which includes the 3-2
// and 4-4 swaps, then the 2-3 face swap; swaps.hpp), then optimization-based smoothing of every
// interior node (smooth.hpp). Swapping and smoothing alternate because each opens moves for the
// other (Freitag & Ollivier-Gooch, "Tetrahedral mesh improvement using swapping and smoothing",
// IJNME 40, 1997; Klingner & Shewchuk, "Agressive tetrahedral mesh improvement", IMR 2007).
// Boundary nodes never move and boundary faces are never swapped, so the input surface
// triangulation survives exactly.
#include "libdel/mesh/advfront/front.hpp"

namespace del::advfront {

struct ImproveStats {
  long swaps23 = 0, edge_removals = 0, moves = 0;
  double worst_before = 0, worst_after = 0;  ///< smallest mean ratio
};

/// `passes` rounds of (swap, smooth) and a last swap round; nodes below
/// mesh.n_boundary_nodes are fixed.
void improve(TetMesh& mesh, int passes, ImproveStats* stats = nullptr);

}  // namespace del::advfront
