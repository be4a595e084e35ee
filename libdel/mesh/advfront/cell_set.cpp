#include "libdel/mesh/advfront/cell_set.hpp"

#include <algorithm>

#include "libdel/mesh/advfront/predicates.hpp"

namespace del::advfront {

CellSet::CellSet(std::vector<Vec3> nodes, const std::vector<Cell>& tets, int fixed)
    : x(std::move(nodes)), cells(tets), alive(tets.size(), 1), q(tets.size()), node_cells(x.size()), n_fixed(fixed) {
  for (int t = 0; t < static_cast<int>(cells.size()); ++t) {
    q[t] = quality(cells[t]);
    for (int k : cells[t]) node_cells[k].push_back(t);
  }
}

int CellSet::orientation(const Cell& c) const { return orient3d(x[c[0]], x[c[1]], x[c[2]], x[c[3]]); }

std::vector<int> CellSet::sharing(std::initializer_list<int> nodes) const {
  std::vector<int> out;
  sharing(nodes, out);
  return out;
}

void CellSet::sharing(std::initializer_list<int> nodes, std::vector<int>& out) const {
  out.clear();
  // Walk the shortest of the nodes' cell lists.
  int first = *nodes.begin();
  for (int k : nodes)
    if (node_cells[k].size() < node_cells[first].size()) first = k;
  // (The cells are scattered in memory: ask for all of them before reading the first.)
  for (int t : node_cells[first]) __builtin_prefetch(&cells[t]);
  for (int t : node_cells[first]) {
    const Cell& c = cells[t];
    bool all = true;
    for (int k : nodes)
      if (k != first) all = all && (c[0] == k || c[1] == k || c[2] == k || c[3] == k);
    if (all) out.push_back(t);
  }
}

double CellSet::worst() const {
  double w = 1;
  for (std::size_t t = 0; t < cells.size(); ++t)
    if (alive[t]) w = std::min(w, q[t]);
  return w;
}

std::vector<int> CellSet::cells_below(double target) const {
  std::vector<int> bad;
  for (int t = 0; t < static_cast<int>(cells.size()); ++t)
    if (alive[t] && q[t] < target) bad.push_back(t);
  std::stable_sort(bad.begin(), bad.end(), [&](int a, int b) { return q[a] < q[b]; });
  return bad;
}

void CellSet::replace(const std::vector<int>& old, const std::vector<Cell>& fresh) {
  for (int t : old) {
    alive[t] = 0;
    for (int k : cells[t]) {
      auto& nc = node_cells[k];
      nc.erase(std::find(nc.begin(), nc.end(), t));
    }
  }
  for (const Cell& c : fresh) {
    const int id = static_cast<int>(cells.size());
    cells.push_back(c);
    alive.push_back(1);
    q.push_back(quality(c));
    for (int k : c) node_cells[k].push_back(id);
  }
}

std::vector<Cell> CellSet::live_cells() const {
  std::vector<Cell> out;
  for (std::size_t t = 0; t < cells.size(); ++t)
    if (alive[t]) out.push_back(cells[t]);
  return out;
}

}  // namespace del::advfront
