#include "libdel/mesh/advfront/topology.hpp"

#include <algorithm>
#include <numeric>

#include "libdel/core/error.hpp"
#include "libdel/mesh/advfront/key_map.hpp"

namespace del::advfront {
namespace {

constexpr int kOutFace[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

std::uint64_t key3(int a, int b, int c) {
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 42) | (static_cast<std::uint64_t>(b) << 21) | static_cast<std::uint64_t>(c);
}

bool rotation_of(const std::array<int, 3>& f, int a, int b, int c) {
  return (f[0] == a && f[1] == b && f[2] == c) || (f[0] == b && f[1] == c && f[2] == a) ||
         (f[0] == c && f[1] == a && f[2] == b);
}

}  // namespace

Topology build_topology(const TetMesh& m, const std::vector<std::array<int, 3>>& tris, const std::vector<int>& tags) {
  Topology top;
  const int nt = static_cast<int>(m.tets.size());
  KeyMap face_of(2 * static_cast<std::size_t>(nt) + 16);
  for (int t = 0; t < nt; ++t)
    for (const auto& lf : kOutFace) {
      const int a = m.tets[t][lf[0]], b = m.tets[t][lf[1]], c = m.tets[t][lf[2]];
      const int found = face_of.emplace(key3(a, b, c), static_cast<int>(top.faces.size()));
      if (found < 0) {
        top.faces.push_back({a, b, c});
        top.face_cells.push_back({t, -1});
      } else {
        auto& fc = top.face_cells[found];
        DEL_CHECK(fc[1] < 0, "mesh contract: face " << a << " " << b << " " << c << " belongs to three cells");
        DEL_CHECK(rotation_of(top.faces[found], a, c, b),
                  "mesh contract: cells " << fc[0] << " and " << t << " overlap across face " << a << " " << b << " " << c);
        fc[1] = t;
      }
    }
  long open = 0;
  for (const auto& fc : top.face_cells) open += fc[1] < 0;
  DEL_CHECK(open == static_cast<long>(tris.size()),
            "mesh contract: " << open << " faces with one cell but the boundary has " << tris.size() << " triangles");
  const int nn = static_cast<int>(m.nodes.size());
  top.node_tags.assign(nn, 0);
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const auto& f = tris[i];
    const int fi = face_of.find(key3(f[0], f[1], f[2]));
    DEL_CHECK(fi >= 0, "mesh contract: boundary triangle " << i << " is not a face of the mesh");
    DEL_CHECK(top.face_cells[fi][1] < 0 && rotation_of(top.faces[fi], f[0], f[1], f[2]),
              "mesh contract: boundary triangle " << i << " is not an outward boundary face of the mesh");
    top.boundary_faces.push_back(f);
    top.boundary_tags.push_back(tags[i]);
    top.boundary_face_index.push_back(fi);
    top.boundary_cell.push_back(top.face_cells[fi][0]);
    for (int k : f) top.node_tags[k] |= (tags[i] >= 1 && tags[i] <= 31) ? (1 << (tags[i] - 1)) : 0;
  }
  std::vector<std::uint64_t> ekeys;
  ekeys.reserve(7 * nt);
  static const int e6[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (const auto& c : m.tets)
    for (const auto& e : e6) {
      const int a = std::min(c[e[0]], c[e[1]]), b = std::max(c[e[0]], c[e[1]]);
      ekeys.push_back((static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b));
    }
  std::sort(ekeys.begin(), ekeys.end());
  ekeys.erase(std::unique(ekeys.begin(), ekeys.end()), ekeys.end());
  top.edges.reserve(ekeys.size());
  for (auto k : ekeys) top.edges.push_back({static_cast<int>(k >> 32), static_cast<int>(k & 0xffffffffu)});
  return top;
}

std::vector<int> renumber(TetMesh& m, int keep) {
  const int nn = static_cast<int>(m.nodes.size());
  // Node graph (CSR) from the cells' edges.
  std::vector<std::vector<int>> adj(nn);
  static const int e6[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (const auto& c : m.tets)
    for (const auto& e : e6) {
      adj[c[e[0]]].push_back(c[e[1]]);
      adj[c[e[1]]].push_back(c[e[0]]);
    }
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  std::vector<int> order;  // old ids of the free nodes in Cuthill-McKee order
  order.reserve(nn - keep);
  std::vector<char> seen(nn, 0);
  for (int i = 0; i < keep; ++i) seen[i] = 1;
  auto degree_less = [&](int a, int b) { return adj[a].size() < adj[b].size() || (adj[a].size() == adj[b].size() && a < b); };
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
      for (int w : adj[v])
        if (!seen[w]) nbr.push_back(w);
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
