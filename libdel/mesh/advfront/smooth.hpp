#pragma once
// Optimization-based smoothing of one interior node: the node moves to lower the sum over its
// cells of the cubed inverse mean ratio, (1/q)^3 = S^3 / (1728 (3V)^2) with S the sum of
// squared edge lengths and V the volume (the inverse mean ratio is Knupp's, "Algebraic mesh
// quality metrics", SIAM J. Sci. Comput. 23, 2001, used as the objective of local optimization
// by Freitag & Knupp, IJNME 53, 2002). It is a barrier (it grows without bound as a cell
// flattens); the cube weights the worst cells more than the plain sum does (FX-35 coarse: worst
// mean ratio 0.55 instead of 0.45) and needs no cube root. Its gradient is analytic:
// grad (1/q)^3 = (1/q)^3 (3 grad S / S - 2 grad V / V). Steepest descent with a backtracking
// line search; a step is kept only if the sum falls, the smallest mean ratio of the node's
// cells does not, and every cell stays positive (exact orientation).
#include "libdel/mesh/advfront/cell_set.hpp"

namespace del::advfront {

/// Moves node k (which must be >= m.n_fixed) by up to `iterations` descent steps; true if it
/// moved. Updates the qualities of its cells.
bool smooth_node(CellSet& m, int k, int iterations);

}  // namespace del::advfront
