#pragma once
// The mutable tetrahedral mesh of the improvement pass (improve.hpp): cells with their mean
// ratio, a node-to-cell index and replacement of a cavity's cells by new ones. The swaps
// (swaps.hpp) and the smoothing (smooth.hpp) work on it; nodes below n_fixed never move.
#include <array>
#include <initializer_list>
#include <vector>

#include "libdel/mesh/advfront/geometry.hpp"

namespace del::advfront {

using Cell = std::array<int, 4>;

struct CellSet {
  std::vector<Vec3> x;
  std::vector<Cell> cells;
  std::vector<char> alive;
  std::vector<double> q;  ///< mean ratio of each cell (geometry.hpp)
  std::vector<std::vector<int>> node_cells;
  int n_fixed = 0;

  CellSet(std::vector<Vec3> nodes, const std::vector<Cell>& tets, int fixed);

  [[nodiscard]] double quality(const Cell& c) const { return mean_ratio(x[c[0]], x[c[1]], x[c[2]], x[c[3]]); }
  /// Exact orientation of a cell (predicates.hpp): +1 positive.
  [[nodiscard]] int orientation(const Cell& c) const;
  /// Live cells holding every given node.
  [[nodiscard]] std::vector<int> sharing(std::initializer_list<int> nodes) const;
  /// The same into `out` (cleared first).
  void sharing(std::initializer_list<int> nodes, std::vector<int>& out) const;
  /// Smallest mean ratio of the live cells.
  [[nodiscard]] double worst() const;
  /// Live cells under `target`, worst first (ties by index: deterministic).
  [[nodiscard]] std::vector<int> cells_below(double target) const;
  /// Kills `old` and appends `fresh` (which must be positive and fill the same region).
  void replace(const std::vector<int>& old, const std::vector<Cell>& fresh);
  /// The live cells, in order.
  [[nodiscard]] std::vector<Cell> live_cells() const;
};

}  // namespace del::advfront
