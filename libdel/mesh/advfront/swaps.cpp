#include "libdel/mesh/advfront/swaps.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "libdel/mesh/advfront/predicates.hpp"

namespace del::advfront {
namespace {

// The cube of the mean ratio, q^3 = 1728 (3V)^2 / S^3 with the sign of V (geometry.hpp's
// mean_ratio without the cube root): the search below only compares qualities, and q -> q^3 keeps
// the order.
double cubed_quality(const CellSet& m, const Cell& c) {
  const Vec3 &a = m.x[c[0]], &b = m.x[c[1]], &cc = m.x[c[2]], &d = m.x[c[3]];
  const double v = signed_tet_volume(a, b, cc, d);
  const double S = (b - a).squaredNorm() + (cc - a).squaredNorm() + (d - a).squaredNorm() + (cc - b).squaredNorm() +
                   (d - b).squaredNorm() + (d - cc).squaredNorm();
  if (S <= 0) return 0;
  const double w = 3.0 * v;
  return std::copysign(1728.0 * w * w / (S * S * S), v);
}

// The ring of edge (a, b): the far vertices p_0 .. p_{m-1} of the cells around it, ordered so
// that every cell (a, b, p_i, p_{i+1}) is positive (counter-clockwise seen from b). m, or 0
// when the ring does not close (an edge on the boundary) or is longer than kMaxEdgeRing. Fixed
// arrays: this runs for every edge of every cell under the target.
int edge_ring(const CellSet& m, int a, int b, const std::vector<int>& around, std::array<int, kMaxEdgeRing>& ring) {
  const int n = static_cast<int>(around.size());
  if (n < 3 || n > kMaxEdgeRing) return 0;
  // Each cell gives an ordered pair (p, q) with (a, b, p, q) positive.
  std::array<std::array<int, 2>, kMaxEdgeRing> pairs{};
  for (int i = 0; i < n; ++i) {
    // Every cell is positive, so (a, b, o0, o1) is positive iff it is an even permutation of
    // the cell's own order: the sign comes from the positions, with no predicate.
    const Cell& c = m.cells[around[i]];
    int o[2], k = 0, pos[4] = {-1, -1, -1, -1};  // pos[j]: place of c[j] in (a, b, o0, o1)
    for (int j = 0; j < 4; ++j) {
      if (c[j] == a)
        pos[j] = 0;
      else if (c[j] == b)
        pos[j] = 1;
      else {
        pos[j] = 2 + k;
        o[k++] = c[j];
      }
    }
    int inversions = 0;
    for (int j = 0; j < 4; ++j)
      for (int l = j + 1; l < 4; ++l) inversions += pos[j] > pos[l];
    if (inversions % 2) std::swap(o[0], o[1]);
    pairs[i] = {o[0], o[1]};
  }
  std::array<char, kMaxEdgeRing> used{};
  used[0] = 1;
  ring[0] = pairs[0][0];
  int last = pairs[0][1];
  for (int step = 1; step < n; ++step) {
    int next = -1;
    for (int i = 0; i < n && next < 0; ++i)
      if (!used[i] && pairs[i][0] == last) next = i;
    if (next < 0) return 0;
    used[next] = 1;
    ring[step] = last;
    last = pairs[next][1];
  }
  return last == ring[0] ? n : 0;
}

}  // namespace

bool remove_an_edge(CellSet& m, int t, EdgeMemo& memo) {
  static const int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (const auto& e : kEdges) {
    if (!m.alive[t]) return false;
    const int a = m.cells[t][e[0]], b = m.cells[t][e[1]];
    const std::uint64_t key =
        (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
    if (memo.tried.emplace(key, 1) >= 0) continue;
    std::vector<int>& around = memo.around;
    m.sharing({a, b}, around);
    std::array<int, kMaxEdgeRing> ring{};
    const int n = edge_ring(m, a, b, around, ring);
    if (n == 0) continue;
    double before = 1;
    for (int c : around) before = std::min(before, m.q[c]);
    // Compared as cubes (cubed_quality); the 1e-9 margin of improvement applies to q itself.
    const double before3 = before * before * before;
    const double need3 = (before + 1e-9) * (before + 1e-9) * (before + 1e-9);
    // Triangle (p_i, p_j, p_k), i < j < k, is counter-clockwise seen from b: cells
    // (p_i, p_j, p_k, b) and (p_i, p_k, p_j, a) are positive when valid.
    constexpr double kBad = -std::numeric_limits<double>::infinity();
    auto tri_quality = [&](int i, int j, int k) {
      const Cell cb{ring[i], ring[j], ring[k], b}, ca{ring[i], ring[k], ring[j], a};
      const double qb = cubed_quality(m, cb), qa = cubed_quality(m, ca);
      // Only a candidate that could win pays for the exact orientation tests.
      if (std::min(qa, qb) <= before3) return kBad;
      if (m.orientation(cb) <= 0 || m.orientation(ca) <= 0) return kBad;
      return std::min(qa, qb);
    };
    // best[i][j]: best smallest (cubed) quality over triangulations of the sub-polygon p_i .. p_j.
    double best[kMaxEdgeRing][kMaxEdgeRing];
    int split[kMaxEdgeRing][kMaxEdgeRing];
    for (int i = 0; i + 1 < n; ++i) best[i][i + 1] = std::numeric_limits<double>::infinity();
    for (int len = 2; len < n; ++len)
      for (int i = 0; i + len < n; ++i) {
        const int j = i + len;
        best[i][j] = kBad;
        split[i][j] = -1;
        for (int k = i + 1; k < j; ++k) {
          const double lo = std::min(best[i][k], best[k][j]);
          if (lo <= best[i][j]) continue;
          const double q = std::min(lo, tri_quality(i, k, j));
          if (q > best[i][j]) {
            best[i][j] = q;
            split[i][j] = k;
          }
        }
      }
    if (!(best[0][n - 1] > need3)) continue;
    std::vector<Cell> fresh;
    std::vector<std::array<int, 2>> stack{{0, n - 1}};
    while (!stack.empty()) {
      const auto [i, j] = stack.back();
      stack.pop_back();
      if (j - i < 2) continue;
      const int k = split[i][j];
      fresh.push_back({ring[i], ring[k], ring[j], b});
      fresh.push_back({ring[i], ring[j], ring[k], a});
      stack.push_back({i, k});
      stack.push_back({k, j});
    }
    m.replace(around, fresh);
    return true;
  }
  return false;
}

namespace {

// Does segment (u, w) pass through the interior of triangle (p, q, r)? u and w strictly on
// opposite sides of its plane and the three orientations of (u, w) with its edges of one
// nonzero sign.
bool pierces(const CellSet& m, int u, int w, int p, int q, int r) {
  const auto& x = m.x;
  const int su = orient3d(x[p], x[q], x[r], x[u]), sw = orient3d(x[p], x[q], x[r], x[w]);
  if (su == 0 || su != -sw) return false;
  const int s1 = orient3d(x[u], x[w], x[p], x[q]);
  const int s2 = orient3d(x[u], x[w], x[q], x[r]);
  const int s3 = orient3d(x[u], x[w], x[r], x[p]);
  return s1 != 0 && s1 == s2 && s2 == s3;
}

Cell positive(const CellSet& m, Cell c) {
  if (m.orientation(c) < 0) std::swap(c[0], c[1]);
  return c;
}

}  // namespace

bool swap_a_face(CellSet& m, int t) {
  for (int f = 0; f < 4; ++f) {
    const Cell& T = m.cells[t];
    const int d = T[f];
    const int a = T[(f + 1) % 4], b = T[(f + 2) % 4], c = T[(f + 3) % 4];
    const auto across = m.sharing({a, b, c});
    if (across.size() != 2) continue;  // a boundary face
    const int u = across[0] == t ? across[1] : across[0];
    int e = -1;
    for (int k : m.cells[u])
      if (k != a && k != b && k != c) e = k;
    const double before = std::min(m.q[t], m.q[u]);
    const Cell guess[3] = {{a, b, d, e}, {b, c, d, e}, {c, a, d, e}};
    double after = 1;
    for (const Cell& g : guess) after = std::min(after, std::abs(m.quality(g)));
    if (!(after > before + 1e-9)) continue;
    // d and e on opposite sides of abc with segment de through it: the three cells around de,
    // oriented, are then positive and fill the pair.
    if (!pierces(m, d, e, a, b, c)) continue;
    m.replace({t, u}, {positive(m, guess[0]), positive(m, guess[1]), positive(m, guess[2])});
    return true;
  }
  return false;
}

}  // namespace del::advfront
