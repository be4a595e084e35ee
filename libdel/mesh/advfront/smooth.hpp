#pragma once
// Optimization-based smoothing of one interior node: the node moves to lower the sum over its
// cells of the inverse mean ratio, 1/q = S / (12 (3V)^(2/3)) with S the sum of squared edge
// lengths and V the volume (Knupp, "Algebraic mesh quality metrics", SIAM J. Sci. Comput. 23,
// 2001; the objective of Freitag & Knupp's local optimization, IJNME 53, 2002). It is a
// barrier (1/q grows without bound as a cell flattens) and its gradient is analytic:
// grad(1/q) = (1/q) (grad S / S - (2/3) grad V / V). Steepest descent with a backtracking line
// search; a step is kept only if the sum falls, the smallest mean ratio of the node's cells
// does not, and every cell stays positive (exact orientation).
#include "libdel/mesh/advfront/cell_set.hpp"

namespace del::advfront {

/// Moves node k (which must be >= m.n_fixed) by up to `iterations` descent steps; true if it
/// moved. Updates the qualities of its cells.
bool smooth_node(CellSet& m, int k, int iterations);

}  // namespace del::advfront
