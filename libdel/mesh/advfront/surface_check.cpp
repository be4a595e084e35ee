#include "libdel/mesh/advfront/surface_check.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/mesh/advfront/geometry.hpp"
#include "libdel/mesh/advfront/octree.hpp"
#include "libdel/mesh/advfront/predicates.hpp"

namespace del::advfront {
namespace {

std::vector<Vec3> points_of(const Surface& s) {
  std::vector<Vec3> x(s.nodes.rows());
  for (Index i = 0; i < s.nodes.rows(); ++i) x[i] = s.nodes.row(i).transpose();
  return x;
}

std::string where_tri(const Surface& s, int t) {
  std::ostringstream os;
  const Vec3 c = (s.nodes.row(s.tris(t, 0)) + s.nodes.row(s.tris(t, 1)) + s.nodes.row(s.tris(t, 2))).transpose() / 3.0;
  os << "triangle " << t << " (tag " << s.tags[t] << ", nodes " << s.tris(t, 0) << " " << s.tris(t, 1) << " "
     << s.tris(t, 2) << ", centre " << c.x() << ", " << c.y() << ", " << c.z() << ")";
  return os.str();
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

std::string where_node(const Surface& s, int i) {
  std::ostringstream os;
  os << "node " << i << " (" << s.nodes(i, 0) << ", " << s.nodes(i, 1) << ", " << s.nodes(i, 2) << ")";
  return os.str();
}

SurfaceReport check_and_orient(Surface& s, const SurfaceCheckOptions& opt, const Log& log) {
  SurfaceReport rep;
  const int nt = static_cast<int>(s.tris.rows());
  const int nn = static_cast<int>(s.nodes.rows());
  const std::vector<Vec3> x = points_of(s);
  for (int i = 0; i < nn; ++i)
    DEL_REQUIRE(x[i].allFinite(), s.source << ": " << where_node(s, i) << " has a non-finite coordinate");

  // Degenerate triangles and unused vertices.
  std::vector<int> used(nn, 0);
  for (int t = 0; t < nt; ++t) {
    const int a = s.tris(t, 0), b = s.tris(t, 1), c = s.tris(t, 2);
    DEL_REQUIRE(a != b && b != c && a != c, s.source << ": " << where_tri(s, t) << " repeats a vertex");
    DEL_REQUIRE(!collinear(x[a], x[b], x[c]),
                s.source << ": " << where_tri(s, t) << " is degenerate (its vertices are collinear)");
    used[a] = used[b] = used[c] = 1;
  }
  for (int i = 0; i < nn; ++i)
    DEL_REQUIRE(used[i], s.source << ": " << where_node(s, i) << " is used by no triangle; remove unused vertices");

  // Edges: each undirected edge exactly twice, once in each direction (watertight, manifold,
  // consistently oriented). Directed edges sorted by (min, max, direction).
  struct DirEdge {
    int lo, hi, tri;
    bool forward;  // stored as lo -> hi
  };
  std::vector<DirEdge> edges;
  edges.reserve(3 * nt);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = s.tris(t, k), b = s.tris(t, (k + 1) % 3);
      edges.push_back({std::min(a, b), std::max(a, b), t, a < b});
    }
  std::sort(edges.begin(), edges.end(), [](const DirEdge& p, const DirEdge& q) {
    return std::tie(p.lo, p.hi, p.tri) < std::tie(q.lo, q.hi, q.tri);
  });
  std::vector<int> parent(nt);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    const DirEdge& e = edges[i];
    const std::size_t uses = j - i;
    DEL_REQUIRE(uses != 1, s.source << ": the surface is open: the edge between " << where_node(s, e.lo) << " and "
                                    << where_node(s, e.hi) << " belongs only to " << where_tri(s, e.tri)
                                    << "; every edge must be shared by exactly two triangles");
    DEL_REQUIRE(uses == 2, s.source << ": the surface is not manifold: the edge between " << where_node(s, e.lo)
                                    << " and " << where_node(s, e.hi) << " is shared by " << uses << " triangles");
    DEL_REQUIRE(edges[i].forward != edges[i + 1].forward,
                s.source << ": inconsistent orientation: " << where_tri(s, edges[i].tri) << " and "
                         << where_tri(s, edges[i + 1].tri) << " run their shared edge " << e.lo << "-" << e.hi
                         << " in the same direction; one of them is flipped");
    const int ra = find_root(parent, edges[i].tri), rb = find_root(parent, edges[i + 1].tri);
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
    i = j;
  }

  // Components and their signed volumes (divergence theorem: V = sum a.(b x c) / 6).
  std::vector<int> comp(nt);
  std::vector<int> roots;
  for (int t = 0; t < nt; ++t) {
    const int r = find_root(parent, t);
    auto it = std::find(roots.begin(), roots.end(), r);
    if (it == roots.end()) {
      roots.push_back(r);
      comp[t] = static_cast<int>(roots.size()) - 1;
    } else {
      comp[t] = static_cast<int>(it - roots.begin());
    }
  }
  rep.components = static_cast<int>(roots.size());
  // Signed volumes relative to the surface's centroid, for round-off.
  Vec3 o = Vec3::Zero();
  for (const Vec3& p : x) o += p;
  o /= nn;
  std::vector<double> vol(roots.size(), 0.0);
  for (int t = 0; t < nt; ++t) vol[comp[t]] += signed_tet_volume(o, x[s.tris(t, 0)], x[s.tris(t, 1)], x[s.tris(t, 2)]);
  const int outer = static_cast<int>(
      std::max_element(vol.begin(), vol.end(), [](double a, double b) { return std::abs(a) < std::abs(b); }) -
      vol.begin());
  if (vol[outer] < 0) {
    rep.flipped = true;
    for (int t = 0; t < nt; ++t) std::swap(s.tris(t, 1), s.tris(t, 2));
    for (double& v : vol) v = -v;
    log.note("the surface was oriented into the domain; flipped it to outward");
  }
  for (std::size_t c = 0; c < vol.size(); ++c) {
    if (static_cast<int>(c) == outer) continue;
    if (vol[c] > 0) {
      int t0 = 0;
      while (comp[t0] != static_cast<int>(c)) ++t0;
      DEL_FAIL(bad_input, s.source << ": inconsistent orientation: the closed piece containing " << where_tri(s, t0)
                                   << " is oriented like the outer boundary; an enclosed body must face the other way "
                                   << "(its normals pointing into the body)");
    }
  }
  rep.domain_volume = std::accumulate(vol.begin(), vol.end(), 0.0);
  DEL_REQUIRE(rep.domain_volume > 0, s.source << ": the enclosed bodies are larger than the outer boundary");

  // Self-intersection: candidate pairs from an octree of triangle bounding balls, decided by
  // exact predicates (neighbours sharing vertices are handled inside triangles_conflict).
  Box3 bb{x[0], x[0]};
  for (const Vec3& p : x) {
    bb.lo = bb.lo.cwiseMin(p);
    bb.hi = bb.hi.cwiseMax(p);
  }
  BallOctree tri_tree(bb);
  std::vector<Vec3> centre(nt);
  for (int t = 0; t < nt; ++t) {
    const Vec3& a = x[s.tris(t, 0)];
    const Vec3& b = x[s.tris(t, 1)];
    const Vec3& c = x[s.tris(t, 2)];
    centre[t] = (a + b + c) / 3.0;
    const double r = std::max({(a - centre[t]).norm(), (b - centre[t]).norm(), (c - centre[t]).norm()});
    tri_tree.insert(t, centre[t], r * (1 + 1e-9));
  }
  std::vector<int> near;
  for (int t = 0; t < nt; ++t) {
    const int* ta = &s.tris(t, 0);
    Vec3 lo = x[ta[0]].cwiseMin(x[ta[1]]).cwiseMin(x[ta[2]]);
    Vec3 hi = x[ta[0]].cwiseMax(x[ta[1]]).cwiseMax(x[ta[2]]);
    near.clear();
    tri_tree.query(lo, hi, near);
    for (int u : near) {
      if (u <= t) continue;
      DEL_REQUIRE(!triangles_conflict(ta, &s.tris(u, 0), x),
                  s.source << ": the surface intersects itself: " << where_tri(s, t) << " meets " << where_tri(s, u));
    }
  }

  // Local surface size: mean incident edge length.
  rep.node_size.assign(nn, 0.0);
  std::vector<int> deg(nn, 0);
  for (const DirEdge& e : edges)
    if (e.forward) {  // each undirected edge once
      const double l = (x[e.lo] - x[e.hi]).norm();
      rep.node_size[e.lo] += l;
      rep.node_size[e.hi] += l;
      ++deg[e.lo];
      ++deg[e.hi];
    }
  for (int i = 0; i < nn; ++i) rep.node_size[i] /= deg[i];

  // Smallest feature: a node p and a triangle T that face each other across the domain (T on
  // p's domain side, p on T's), not neighbours (T shares no vertex with the triangles around
  // p). The gap must be a fair fraction of the local size or no regular layer of cells fits.
  std::vector<std::vector<int>> node_tris(nn);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) node_tris[s.tris(t, k)].push_back(t);
  std::vector<Vec3> tri_normal(nt);  // outward unit normals
  for (int t = 0; t < nt; ++t) {
    const Vec3 n = (x[s.tris(t, 1)] - x[s.tris(t, 0)]).cross(x[s.tris(t, 2)] - x[s.tris(t, 0)]);
    tri_normal[t] = n.normalized();
  }
  rep.min_feature_ratio = std::numeric_limits<double>::infinity();
  int worst_node = -1, worst_tri = -1;
  double worst_gap = 0;
  std::vector<int> ring;
  for (int p = 0; p < nn; ++p) {
    Vec3 n = Vec3::Zero();
    ring.clear();
    for (int t : node_tris[p]) {
      n -= tri_normal[t];  // into the domain
      for (int k = 0; k < 3; ++k) ring.push_back(s.tris(t, k));
    }
    if (n.norm() < 1e-12) continue;
    n.normalize();
    const double h = rep.node_size[p];
    near.clear();
    tri_tree.query(x[p] - Vec3::Constant(h), x[p] + Vec3::Constant(h), near);
    for (int t : near) {
      bool neighbour = false;
      for (int k = 0; k < 3 && !neighbour; ++k)
        neighbour = std::find(ring.begin(), ring.end(), s.tris(t, k)) != ring.end();
      if (neighbour) continue;
      const Vec3 q = closest_point_on_triangle(x[p], x[s.tris(t, 0)], x[s.tris(t, 1)], x[s.tris(t, 2)]);
      const Vec3 d = q - x[p];
      const double gap = d.norm();
      if (d.dot(n) < 0.5 * gap || d.dot(tri_normal[t]) <= 0) continue;
      if (gap / h < rep.min_feature_ratio) {
        rep.min_feature_ratio = gap / h;
        worst_node = p;
        worst_tri = t;
        worst_gap = gap;
      }
    }
  }
  if (worst_node >= 0 && rep.min_feature_ratio < opt.min_feature_ratio) {
    DEL_FAIL(bad_input, s.source << ": smallest feature too small for the sizes: the gap between "
                                 << where_node(s, worst_node) << " and " << where_tri(s, worst_tri) << " is "
                                 << worst_gap << " m, " << rep.min_feature_ratio << " times the local surface size "
                                 << rep.node_size[worst_node] << " m (at least " << opt.min_feature_ratio
                                 << " is needed); refine the surface there");
  }
  return rep;
}

}  // namespace del::advfront
