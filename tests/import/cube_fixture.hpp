#pragma once
// The unit cube [0,1]^3 cut into n^3 small cubes, each split into six tetrahedra around its
// diagonal from the min to the max corner (Kuhn's triangulation: neighbouring cubes share the
// split of their common face, so the mesh is conforming). Independent numbers for the tests:
// volume 1, 6 n^3 cells, (n+1)^3 nodes, 12 n^2 boundary triangles, the six faces tagged as the
// tunnel walls of docs/wings.md (x min 2 inflow, x max 3 outflow, y min 4 root wall, y max 5 far
// wall, z min 6 floor, z max 7 ceiling).
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "libdel/mesh/import/volume_mesh.hpp"

namespace cube {

using del::meshimport::Vec3;

inline double det(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).cross(c - a).dot(d - a);
}

inline int wall_tag(const Vec3& g) {
  const double e = 1e-9;
  if (g.x() < e) return 2;
  if (g.x() > 1 - e) return 3;
  if (g.y() < e) return 4;
  if (g.y() > 1 - e) return 5;
  if (g.z() < e) return 6;
  return 7;
}

/// The cube mesh; all cells positive, boundary triangles outward, group = tag, named.
inline del::meshimport::VolumeMesh make(int n) {
  del::meshimport::VolumeMesh m;
  m.source = "cube";
  const auto id = [n](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        m.nodes.emplace_back(double(i) / n, double(j) / n, double(k) / n);
        m.node_ids.push_back(static_cast<long long>(m.nodes.size()));
      }
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& p : perms) {
          std::array<int, 3> c{i, j, k};
          std::array<int, 4> t{};
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          if (det(m.nodes[t[0]], m.nodes[t[1]], m.nodes[t[2]], m.nodes[t[3]]) < 0) std::swap(t[1], t[2]);
          m.tets.push_back(t);
        }
  // Boundary: the cell faces whose three nodes lie on one wall of the cube (each belongs to
  // one cell), oriented away from the cell's fourth node.
  const auto on_wall = [&](int a, int b, int c) {
    for (int k = 0; k < 3; ++k)
      for (double w : {0.0, 1.0})
        if (m.nodes[a][k] == w && m.nodes[b][k] == w && m.nodes[c][k] == w) return true;
    return false;
  };
  for (const auto& t : m.tets)
    for (int o = 0; o < 4; ++o) {
      std::array<int, 3> f{};
      int q = 0;
      for (int v = 0; v < 4; ++v)
        if (v != o) f[q++] = t[v];
      if (!on_wall(f[0], f[1], f[2])) continue;
      if (det(m.nodes[f[0]], m.nodes[f[1]], m.nodes[f[2]], m.nodes[t[o]]) > 0) std::swap(f[1], f[2]);
      m.tris.push_back(f);
      m.tri_group.push_back(wall_tag((m.nodes[f[0]] + m.nodes[f[1]] + m.nodes[f[2]]) / 3.0));
    }
  const char* names[] = {"", "wing", "inflow", "outflow", "root_wall", "far_wall", "floor", "ceiling"};
  for (int g = 2; g <= 7; ++g) m.group_names[g] = names[g];
  return m;
}

}  // namespace cube
