#include "libdel/mesh/advfront/topology.hpp"

#include <algorithm>
#include <numeric>

#include "libdel/core/error.hpp"

namespace del::advfront {
namespace {

constexpr int kOutFace[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

bool rotation_of(const std::array<int, 3>& f, int a, int b, int c) {
  return (f[0] == a && f[1] == b && f[2] == c) || (f[0] == b && f[1] == c && f[2] == a) ||
         (f[0] == c && f[1] == a && f[2] == b);
}

// The cells of each node, compressed: cells[first[i] .. first[i + 1]) hold node i.
struct NodeCells {
  std::vector<int> first, cells;
  explicit NodeCells(const TetMesh& m) : first(m.nodes.size() + 1, 0), cells(4 * m.tets.size()) {
    for (const auto& c : m.tets)
      for (int k : c) ++first[k + 1];
    for (std::size_t i = 0; i + 1 < first.size(); ++i) first[i + 1] += first[i];
    std::vector<int> at(first.begin(), first.end() - 1);
    for (std::size_t t = 0; t < m.tets.size(); ++t)
      for (int k : m.tets[t]) cells[at[k]++] = static_cast<int>(t);
  }
};

// The nodes sharing a cell with node i (above i only, when `above`), sorted, into `out`.
void neighbours(const TetMesh& m, const NodeCells& nc, int i, bool above, std::vector<int>& out) {
  out.clear();
  for (int j = nc.first[i]; j < nc.first[i + 1]; ++j)
    for (int v : m.tets[nc.cells[j]])
      if (above ? v > i : v != i) out.push_back(v);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace

Topology build_topology(const TetMesh& m, const std::vector<std::array<int, 3>>& tris, const std::vector<int>& tags) {
  Topology top;
  const int nt = static_cast<int>(m.tets.size());
  const int nn = static_cast<int>(m.nodes.size());
  // A face's other cell is among the cells of its lowest node: about 20 of them, read from
  // one short array, where a hash table of all faces missed the cache at every lookup (3x
  // slower on 350 k cells).
  const NodeCells nc(m);
  const std::vector<int>& first = nc.first;
  const std::vector<int>& cells = nc.cells;
  // Which local face of cell u is the face {a, b, c}, or -1: the face opposite the vertex of u
  // that is not one of them.
  constexpr int kFaceOpposite[4] = {2, 3, 1, 0};  // local face opposite local vertex j
  auto face_in = [&](int u, int a, int b, int c) {
    int other = -1;
    for (int j = 0; j < 4; ++j) {
      const int v = m.tets[u][j];
      if (v != a && v != b && v != c) {
        if (other >= 0) return -1;
        other = j;
      }
    }
    return other < 0 ? -1 : kFaceOpposite[other];
  };
  // Faces are numbered in order of first appearance, cell by cell.
  std::vector<int> cell_face(4 * static_cast<std::size_t>(nt), -1);
  for (int t = 0; t < nt; ++t)
    for (int f = 0; f < 4; ++f) {
      if (cell_face[4 * t + f] >= 0) continue;  // numbered from the cell across it
      const auto& lf = kOutFace[f];
      const int a = m.tets[t][lf[0]], b = m.tets[t][lf[1]], c = m.tets[t][lf[2]];
      const int id = static_cast<int>(top.faces.size());
      top.faces.push_back({a, b, c});
      top.face_cells.push_back({t, -1});
      cell_face[4 * t + f] = id;
      const int low = std::min({a, b, c});
      for (int i = first[low]; i < first[low + 1]; ++i) {
        const int u = cells[i];
        if (u == t) continue;
        const int g = face_in(u, a, b, c);
        if (g < 0) continue;
        auto& fc = top.face_cells[id];
        DEL_CHECK(fc[1] < 0, "mesh contract: face " << a << " " << b << " " << c << " belongs to three cells");
        const auto& lg = kOutFace[g];
        DEL_CHECK(rotation_of(top.faces[id], m.tets[u][lg[0]], m.tets[u][lg[2]], m.tets[u][lg[1]]),
                  "mesh contract: cells " << t << " and " << u << " overlap across face " << a << " " << b << " " << c);
        DEL_CHECK(cell_face[4 * u + g] < 0,
                  "mesh contract: cell " << u << " repeats face " << a << " " << b << " " << c);
        fc[1] = u;
        cell_face[4 * u + g] = id;
      }
    }
  long open = 0;
  for (const auto& fc : top.face_cells) open += fc[1] < 0;
  DEL_CHECK(open == static_cast<long>(tris.size()),
            "mesh contract: " << open << " faces with one cell but the boundary has " << tris.size() << " triangles");
  top.node_tags.assign(nn, 0);
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const auto& f = tris[i];
    int fi = -1;
    const int low = std::min({f[0], f[1], f[2]});
    for (int j = first[low]; j < first[low + 1] && fi < 0; ++j) {
      const int g = face_in(cells[j], f[0], f[1], f[2]);
      if (g >= 0) fi = cell_face[4 * cells[j] + g];
    }
    DEL_CHECK(fi >= 0, "mesh contract: boundary triangle " << i << " is not a face of the mesh");
    DEL_CHECK(top.face_cells[fi][1] < 0 && rotation_of(top.faces[fi], f[0], f[1], f[2]),
              "mesh contract: boundary triangle " << i << " is not an outward boundary face of the mesh");
    top.boundary_faces.push_back(f);
    top.boundary_tags.push_back(tags[i]);
    top.boundary_face_index.push_back(fi);
    top.boundary_cell.push_back(top.face_cells[fi][0]);
    for (int k : f) top.node_tags[k] |= (tags[i] >= 1 && tags[i] <= 31) ? (1 << (tags[i] - 1)) : 0;
  }
  // Edges (i, j), i < j, sorted: node by node, the larger neighbours from its cells.
  std::vector<int> nbr;
  top.edges.reserve(static_cast<std::size_t>(nt) * 6 / 5 + 16);
  for (int i = 0; i < nn; ++i) {
    neighbours(m, nc, i, true, nbr);
    for (int v : nbr) top.edges.push_back({i, v});
  }
  return top;
}

std::vector<int> renumber(TetMesh& m, int keep) {
  const int nn = static_cast<int>(m.nodes.size());
  // Node graph (compressed), each node's neighbours sorted.
  std::vector<int> adj_first(nn + 1, 0), adj;
  {
    const NodeCells nc(m);
    std::vector<int> nbr;
    adj.reserve(14 * static_cast<std::size_t>(nn));
    for (int i = 0; i < nn; ++i) {
      neighbours(m, nc, i, false, nbr);
      adj.insert(adj.end(), nbr.begin(), nbr.end());
      adj_first[i + 1] = static_cast<int>(adj.size());
    }
  }
  auto degree = [&](int v) { return adj_first[v + 1] - adj_first[v]; };
  std::vector<int> order;  // old ids of the free nodes in Cuthill-McKee order
  order.reserve(nn - keep);
  std::vector<char> seen(nn, 0);
  for (int i = 0; i < keep; ++i) seen[i] = 1;
  auto degree_less = [&](int a, int b) { return degree(a) < degree(b) || (degree(a) == degree(b) && a < b); };
  // Start each component at the free node with smallest degree (a cheap pseudo-peripheral
  // choice), then breadth first with neighbours by increasing degree.
  std::vector<int> free_nodes;
  for (int i = keep; i < nn; ++i) free_nodes.push_back(i);
  std::stable_sort(free_nodes.begin(), free_nodes.end(), degree_less);
  std::vector<int> nbr;
  for (int start : free_nodes) {
    if (seen[start]) continue;
    std::size_t head = order.size();
    order.push_back(start);
    seen[start] = 1;
    while (head < order.size()) {
      const int v = order[head++];
      nbr.clear();
      for (int j = adj_first[v]; j < adj_first[v + 1]; ++j)
        if (!seen[adj[j]]) nbr.push_back(adj[j]);
      std::sort(nbr.begin(), nbr.end(), degree_less);
      for (int w : nbr) {
        seen[w] = 1;
        order.push_back(w);
      }
    }
  }
  std::reverse(order.begin(), order.end());
  std::vector<int> new_of(nn);
  for (int i = 0; i < keep; ++i) new_of[i] = i;
  for (std::size_t k = 0; k < order.size(); ++k) new_of[order[k]] = keep + static_cast<int>(k);
  std::vector<Vec3> x(nn);
  for (int i = 0; i < nn; ++i) x[new_of[i]] = m.nodes[i];
  m.nodes = std::move(x);
  for (auto& c : m.tets)
    for (int& k : c) k = new_of[k];
  std::stable_sort(m.tets.begin(), m.tets.end(), [](const std::array<int, 4>& a, const std::array<int, 4>& b) {
    return *std::min_element(a.begin(), a.end()) < *std::min_element(b.begin(), b.end());
  });
  return new_of;
}

}  // namespace del::advfront
