#include "libdel/mesh/import/checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/mesh/advfront/predicates.hpp"

namespace del::meshimport {
namespace {

// Faces of tetrahedron (0,1,2,3) oriented out of it when it is positive: the same local faces
// as advfront's topology (libdel/mesh/advfront/topology.cpp), so both agree on orientation.
constexpr int kOutFace[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

std::string xyz(const Vec3& p) {
  std::ostringstream os;
  os.precision(9);
  os << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return os.str();
}

/// Sorted triple packed in 64 bits (21 bits a node: advfront's mesh.h5 limit of 2^21 nodes).
std::uint64_t key3(int a, int b, int c) {
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 42) | (static_cast<std::uint64_t>(b) << 21) | static_cast<std::uint64_t>(c);
}

bool same_rotation(const std::array<int, 3>& f, const std::array<int, 3>& g) {
  for (int s = 0; s < 3; ++s)
    if (f[0] == g[s] && f[1] == g[(s + 1) % 3] && f[2] == g[(s + 2) % 3]) return true;
  return false;
}

struct Namer {
  const VolumeMesh& m;
  [[nodiscard]] std::string node(int i) const {
    std::ostringstream os;
    os << "node " << m.node_ids[i] << " at " << xyz(m.nodes[i]);
    return os.str();
  }
  [[nodiscard]] std::string cell(int c) const {
    const auto& t = m.tets[c];
    const Vec3 g = (m.nodes[t[0]] + m.nodes[t[1]] + m.nodes[t[2]] + m.nodes[t[3]]) / 4.0;
    std::ostringstream os;
    os << "tetrahedron " << c + 1 << " of the file (nodes " << m.node_ids[t[0]] << " " << m.node_ids[t[1]] << " "
       << m.node_ids[t[2]] << " " << m.node_ids[t[3]] << ", centroid " << xyz(g) << ")";
    return os.str();
  }
  [[nodiscard]] std::string face(const std::array<int, 3>& f) const {
    const Vec3 g = (m.nodes[f[0]] + m.nodes[f[1]] + m.nodes[f[2]]) / 3.0;
    std::ostringstream os;
    os << "face of nodes " << m.node_ids[f[0]] << " " << m.node_ids[f[1]] << " " << m.node_ids[f[2]] << " at "
       << xyz(g);
    return os.str();
  }
};

void check_nodes(const VolumeMesh& m, const Namer& nm, const CheckOptions& opt) {
  const int nn = static_cast<int>(m.nodes.size());
  std::vector<char> used(nn, 0);
  for (const auto& t : m.tets)
    for (int k : t) used[k] = 1;
  for (int i = 0; i < nn; ++i)
    DEL_REQUIRE(used[i], m.source << ": " << nm.node(i) << " is in no tetrahedron (unused node)");
  Vec3 lo = m.nodes[0], hi = m.nodes[0];
  for (const auto& p : m.nodes) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double tol = std::max(opt.duplicate_rel * (hi - lo).norm(), 1e-300);
  // Nodes binned on a grid of spacing tol: a node within tol of another lies in one of the 27
  // cells around it. Sorted bins, looked up by binary search (no sweep that a structured mesh's
  // planes of equal x would make quadratic).
  struct Bin {
    std::array<std::int64_t, 3> q;
    int node;
  };
  std::vector<Bin> bins(nn);
  for (int i = 0; i < nn; ++i)
    for (int k = 0; k < 3; ++k) bins[i].q[k] = static_cast<std::int64_t>(std::floor((m.nodes[i][k] - lo[k]) / tol));
  for (int i = 0; i < nn; ++i) bins[i].node = i;
  const auto less = [](const Bin& a, const Bin& b) { return a.q < b.q || (a.q == b.q && a.node < b.node); };
  std::sort(bins.begin(), bins.end(), less);
  for (const Bin& b : bins)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const Bin probe{{b.q[0] + dx, b.q[1] + dy, b.q[2] + dz}, -1};
          for (auto it = std::lower_bound(bins.begin(), bins.end(), probe, less); it != bins.end() && it->q == probe.q;
               ++it) {
            if (it->node <= b.node) continue;
            const double d = (m.nodes[it->node] - m.nodes[b.node]).norm();
            DEL_REQUIRE(d > tol, m.source << ": duplicate nodes: " << nm.node(b.node) << " and " << nm.node(it->node)
                                          << " are " << d << " m apart (tolerance " << tol << " m)");
          }
        }
}

long orient_cells(VolumeMesh& m, const Namer& nm, const CheckOptions& opt, CheckReport& rep) {
  long flipped = 0;
  double emin = 1e300, emax = 0;
  for (std::size_t c = 0; c < m.tets.size(); ++c) {
    auto& t = m.tets[c];
    const Vec3 &a = m.nodes[t[0]], &b = m.nodes[t[1]], &d = m.nodes[t[2]], &e = m.nodes[t[3]];
    const int s = advfront::orient3d(a, b, d, e);
    double l2 = 0, s2 = 1e300;
    for (const auto& [p, q] : {std::pair{&a, &b}, {&a, &d}, {&a, &e}, {&b, &d}, {&b, &e}, {&d, &e}}) {
      const double len = (*p - *q).squaredNorm();
      l2 = std::max(l2, len);
      s2 = std::min(s2, len);
    }
    emin = std::min(emin, s2);
    emax = std::max(emax, l2);
    const double six_v = std::abs(advfront::signed_tet_volume(a, b, d, e)) * 6.0;
    DEL_REQUIRE(s != 0 && six_v > opt.sliver_rel * l2 * std::sqrt(l2),
                m.source << ": " << nm.cell(static_cast<int>(c)) << " has zero volume (6V = " << six_v
                         << " m^3, a flat sliver): re-orientation cannot fix it; repair the mesh");
    if (s < 0) {
      std::swap(t[1], t[2]);
      ++flipped;
    }
  }
  rep.min_edge = std::sqrt(emin);
  rep.max_edge = std::sqrt(emax);
  return flipped;
}

void check_surface_closed(const VolumeMesh& m, const std::vector<int>& tags, const Namer& nm) {
  // Every edge of the tagged triangles in exactly two of them: closed and edge-manifold.
  struct EdgeUse {
    std::uint64_t key;
    int tri;
  };
  std::vector<EdgeUse> uses;
  uses.reserve(3 * m.tris.size());
  for (std::size_t t = 0; t < m.tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      int a = m.tris[t][k], b = m.tris[t][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      uses.push_back({(static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b), static_cast<int>(t)});
    }
  std::sort(uses.begin(), uses.end(),
            [](const EdgeUse& x, const EdgeUse& y) { return x.key < y.key || (x.key == y.key && x.tri < y.tri); });
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    const int a = static_cast<int>(uses[i].key >> 32), b = static_cast<int>(uses[i].key & 0xffffffffu);
    const int t = uses[i].tri;
    DEL_REQUIRE(j - i != 1, m.source << ": the boundary has a hole: the edge from " << nm.node(a) << " to "
                                     << nm.node(b) << " borders only one boundary triangle (" << nm.face(m.tris[t])
                                     << ", tag " << tags[t] << ")");
    DEL_REQUIRE(j - i == 2, m.source << ": the boundary is not manifold: the edge from " << nm.node(a) << " to "
                                     << nm.node(b) << " borders " << j - i << " boundary triangles");
    i = j;
  }
}

void check_surface_vertex_manifold(const VolumeMesh& m, const Namer& nm) {
  // Around every boundary node its triangles must form one fan (one cycle of link edges), not
  // two surfaces touching at a point. The edge check above already made every link node of
  // degree two, so the link is a union of cycles: trace one and compare its length.
  const std::size_t nn = m.nodes.size();
  std::vector<int> start(nn + 1, 0);
  for (const auto& f : m.tris)
    for (int k : f) ++start[k + 1];
  for (std::size_t i = 0; i < nn; ++i) start[i + 1] += start[i];
  std::vector<int> fill(start.begin(), start.end() - 1), inc(static_cast<std::size_t>(start[nn]));
  for (std::size_t t = 0; t < m.tris.size(); ++t)
    for (int k : m.tris[t]) inc[static_cast<std::size_t>(fill[k]++)] = static_cast<int>(t);
  std::vector<std::array<int, 2>> link;
  for (std::size_t v = 0; v < nn; ++v) {
    const int n = start[v + 1] - start[v];
    if (n == 0) continue;
    link.clear();
    for (int q = start[v]; q < start[v + 1]; ++q) {
      const auto& f = m.tris[inc[static_cast<std::size_t>(q)]];
      std::array<int, 2> e{};
      int j = 0;
      for (int k : f)
        if (k != static_cast<int>(v)) e[j++] = k;
      link.push_back(e);
    }
    // Walk the cycle from the first link edge.
    int steps = 1, cur = link[0][1];
    std::size_t used_edge = 0;
    while (cur != link[0][0] && steps <= n) {
      std::size_t next = link.size();
      for (std::size_t e = 0; e < link.size(); ++e)
        if (e != used_edge && (link[e][0] == cur || link[e][1] == cur)) {
          next = e;
          break;
        }
      if (next == link.size()) break;
      cur = link[next][0] == cur ? link[next][1] : link[next][0];
      used_edge = next;
      ++steps;
    }
    DEL_REQUIRE(steps == n,
                m.source << ": the boundary is pinched at " << nm.node(static_cast<int>(v)) << ": its " << n
                         << " boundary triangles form more than one fan (two surfaces touch at this point)");
  }
}

/// Matches the cells' open faces to the tagged triangles and orients the triangles outward.
long match_boundary(VolumeMesh& m, const std::vector<int>& tags, const Namer& nm) {
  const std::size_t nt = m.tets.size();
  struct FaceUse {
    std::uint64_t key;
    std::uint32_t cell_face;  // 4 * cell + local face
  };
  std::vector<FaceUse> uses(4 * nt);
  for (std::size_t c = 0; c < nt; ++c)
    for (int f = 0; f < 4; ++f) {
      const auto& t = m.tets[c];
      uses[4 * c + f] = {key3(t[kOutFace[f][0]], t[kOutFace[f][1]], t[kOutFace[f][2]]),
                         static_cast<std::uint32_t>(4 * c + f)};
    }
  std::sort(uses.begin(), uses.end(), [](const FaceUse& a, const FaceUse& b) {
    return a.key < b.key || (a.key == b.key && a.cell_face < b.cell_face);
  });
  const auto out_face = [&](std::uint32_t cf) {
    const auto& t = m.tets[cf / 4];
    const int* lf = kOutFace[cf % 4];
    return std::array<int, 3>{t[lf[0]], t[lf[1]], t[lf[2]]};
  };
  // The tagged triangles by key.
  std::vector<std::pair<std::uint64_t, int>> tri_keys(m.tris.size());
  for (std::size_t t = 0; t < m.tris.size(); ++t)
    tri_keys[t] = {key3(m.tris[t][0], m.tris[t][1], m.tris[t][2]), static_cast<int>(t)};
  std::sort(tri_keys.begin(), tri_keys.end());
  for (std::size_t i = 1; i < tri_keys.size(); ++i)
    DEL_REQUIRE(tri_keys[i].first != tri_keys[i - 1].first,
                m.source << ": boundary triangles " << tri_keys[i - 1].second + 1 << " and " << tri_keys[i].second + 1
                         << " are the same " << nm.face(m.tris[tri_keys[i].second]));
  std::vector<char> matched(m.tris.size(), 0);
  long flipped = 0;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    const auto f = out_face(uses[i].cell_face);
    const int c0 = static_cast<int>(uses[i].cell_face / 4);
    DEL_REQUIRE(j - i <= 2, m.source << ": the " << nm.face(f) << " belongs to " << j - i << " cells (first "
                                     << nm.cell(c0) << "): the mesh is not manifold or cells overlap");
    const auto it = std::lower_bound(tri_keys.begin(), tri_keys.end(), std::make_pair(uses[i].key, -1));
    const bool tagged = it != tri_keys.end() && it->first == uses[i].key;
    if (j - i == 2) {
      DEL_REQUIRE(!same_rotation(f, out_face(uses[i + 1].cell_face)),
                  m.source << ": " << nm.cell(c0) << " and " << nm.cell(static_cast<int>(uses[i + 1].cell_face / 4))
                           << " lie on the same side of their shared " << nm.face(f) << ": the cells overlap");
      DEL_REQUIRE(!tagged, m.source << ": boundary triangle " << it->second + 1 << " (tag " << tags[it->second]
                                    << ") is the " << nm.face(f) << " inside the mesh, between two cells ("
                                    << nm.cell(c0) << ")");
    } else {
      DEL_REQUIRE(tagged, m.source << ": the boundary " << nm.face(f) << " of " << nm.cell(c0)
                                   << " has no tag: it is in no physical group / marker (an untagged boundary face, "
                                      "or a cavity in the mesh)");
      auto& tri = m.tris[it->second];
      if (!same_rotation(tri, f)) {
        tri = f;
        ++flipped;
      }
      matched[it->second] = 1;
    }
    i = j;
  }
  for (std::size_t t = 0; t < m.tris.size(); ++t)
    DEL_REQUIRE(matched[t], m.source << ": boundary triangle " << t + 1 << " (tag " << tags[t] << ", "
                                     << nm.face(m.tris[t]) << ") is not a face of any cell");
  return flipped;
}

}  // namespace

CheckReport check_and_orient(VolumeMesh& m, const std::vector<int>& tags, const CheckOptions& opt) {
  DEL_REQUIRE(tags.size() == m.tris.size(),
              m.source << ": " << tags.size() << " tags for " << m.tris.size() << " triangles");
  DEL_REQUIRE(!m.tris.empty(),
              m.source << ": no boundary triangles: a tagged boundary (physical groups / markers) is needed");
  DEL_REQUIRE(m.nodes.size() < (1u << 21),
              m.source << ": " << m.nodes.size()
                       << " nodes; mesh.h5 holds at most 2^21 - 1 (its face keys have 21 bits a node)");
  const Namer nm{m};
  CheckReport rep;
  check_nodes(m, nm, opt);
  rep.reoriented_cells = orient_cells(m, nm, opt, rep);
  check_surface_closed(m, tags, nm);
  check_surface_vertex_manifold(m, nm);
  rep.flipped_triangles = match_boundary(m, tags, nm);
  for (const auto& t : m.tets)
    rep.volume += advfront::signed_tet_volume(m.nodes[t[0]], m.nodes[t[1]], m.nodes[t[2]], m.nodes[t[3]]);
  // Divergence theorem with the field x/3: V = sum over outward faces of (a . (b x c)) / 6.
  for (const auto& f : m.tris) rep.enclosed_volume += m.nodes[f[0]].dot(m.nodes[f[1]].cross(m.nodes[f[2]])) / 6.0;
  DEL_REQUIRE(std::abs(rep.volume - rep.enclosed_volume) <= opt.volume_rel * std::abs(rep.volume),
              m.source << ": the cells fill " << rep.volume << " m^3 but the boundary encloses " << rep.enclosed_volume
                       << " m^3: cells overlap or leave a gap");
  return rep;
}

}  // namespace del::meshimport
