#include "libdel/mesh/advfront/improve.hpp"

#include "libdel/mesh/advfront/cell_set.hpp"
#include "libdel/mesh/advfront/smooth.hpp"
#include "libdel/mesh/advfront/swaps.hpp"

namespace del::advfront {
namespace {

// Cells below this mean ratio are tried for reconnection. Not only the bad ones: removing the
// edges of middling cells (0.55-0.75) raised the 1st-percentile dihedral of FX-35 coarse from
// 29.1 to 32.0 degrees and the mean radius ratio from 0.804 to 0.824 for 0.06 s more; 0.9
// gained nothing more for five times the cost.
constexpr double kSwapTarget = 0.75;
// Descent steps per node and smoothing round.
constexpr int kSmoothSteps = 2;

void swap_round(CellSet& m, ImproveStats& st) {
  EdgeMemo memo;
  for (int t : m.cells_below(kSwapTarget)) {
    if (!m.alive[t] || m.q[t] >= kSwapTarget) continue;
    if (remove_an_edge(m, t, memo))
      ++st.edge_removals;
    else if (swap_a_face(m, t))
      ++st.swaps23;
  }
}

void smooth_round(CellSet& m, ImproveStats& st) {
  for (int k = m.n_fixed; k < static_cast<int>(m.x.size()); ++k)
    if (smooth_node(m, k, kSmoothSteps)) ++st.moves;
}

}  // namespace

void improve(TetMesh& mesh, int passes, ImproveStats* stats) {
  ImproveStats st;
  CellSet m(std::move(mesh.nodes), mesh.tets, mesh.n_boundary_nodes);
  st.worst_before = m.worst();
  for (int p = 0; p < passes; ++p) {
    swap_round(m, st);
    smooth_round(m, st);
  }
  if (passes > 0) swap_round(m, st);
  st.worst_after = m.worst();
  mesh.nodes = std::move(m.x);
  mesh.tets = m.live_cells();
  if (stats) *stats = st;
}

}  // namespace del::advfront
