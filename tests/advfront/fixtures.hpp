#pragma once
// Test surfaces built from formulas (independent of the mesher): a cube, a sphere in a box, a
// thin plate with sharp edges in a box. All outward from the domain, tags as docs/wings.md.
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "libdel/mesh/advfront/surface.hpp"

namespace fixtures {

using del::advfront::Surface;

struct Builder {
  std::vector<std::array<double, 3>> x;
  std::vector<std::array<int, 3>> t;
  std::vector<int> tags;
  std::map<std::array<long, 3>, int> index;  // dedupe nodes on shared box edges
  int node(double a, double b, double c) {
    const std::array<long, 3> k{std::lround(a * 1e9), std::lround(b * 1e9), std::lround(c * 1e9)};
    auto it = index.find(k);
    if (it != index.end()) return it->second;
    x.push_back({a, b, c});
    return index[k] = static_cast<int>(x.size()) - 1;
  }
  void tri(int a, int b, int c, int tag) {
    t.push_back({a, b, c});
    tags.push_back(tag);
  }
  Surface surface() const {
    Surface s;
    s.source = "fixture";
    s.nodes.resize(static_cast<Eigen::Index>(x.size()), 3);
    for (std::size_t i = 0; i < x.size(); ++i)
      for (int k = 0; k < 3; ++k) s.nodes(i, k) = x[i][k];
    s.tris.resize(static_cast<Eigen::Index>(t.size()), 3);
    for (std::size_t i = 0; i < t.size(); ++i)
      for (int k = 0; k < 3; ++k) s.tris(i, k) = t[i][k];
    s.tags = tags;
    return s;
  }
};

/// Box [lo, hi] with n cells per unit length on each face (at least 1), outward normals.
/// Tags: x- 2 inflow, x+ 3 outflow, y- 4 root wall, y+ 5 far wall, z- 6 floor, z+ 7 ceiling.
inline void add_box(Builder& b, std::array<double, 3> lo, std::array<double, 3> hi, double h) {
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int nu = std::max(1, static_cast<int>(std::lround((hi[u] - lo[u]) / h)));
      const int nv = std::max(1, static_cast<int>(std::lround((hi[v] - lo[v]) / h)));
      const int tag = 2 + 2 * axis + side;
      auto at = [&](int i, int j) {
        std::array<double, 3> p{};
        p[axis] = side ? hi[axis] : lo[axis];
        p[u] = lo[u] + (hi[u] - lo[u]) * i / nu;
        p[v] = lo[v] + (hi[v] - lo[v]) * j / nv;
        return b.node(p[0], p[1], p[2]);
      };
      for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
          const int a = at(i, j), c = at(i + 1, j), d = at(i + 1, j + 1), e = at(i, j + 1);
          // (u, v, axis) is right-handed: u x v = +axis, so (a, c, d) faces +axis.
          // Alternate the diagonal for a less directional triangulation.
          const bool diag = (i + j) % 2 == 0;
          if (side) {
            if (diag) {
              b.tri(a, c, d, tag);
              b.tri(a, d, e, tag);
            } else {
              b.tri(a, c, e, tag);
              b.tri(c, d, e, tag);
            }
          } else {
            if (diag) {
              b.tri(a, d, c, tag);
              b.tri(a, e, d, tag);
            } else {
              b.tri(a, e, c, tag);
              b.tri(c, e, d, tag);
            }
          }
        }
    }
}

inline Surface cube(double h) {
  Builder b;
  add_box(b, {0, 0, 0}, {1, 1, 1}, h);
  return b.surface();
}

/// Icosphere of radius r at c, subdivided `level` times, normals into the sphere (tag 1).
inline void add_sphere(Builder& b, std::array<double, 3> c, double r, int level) {
  const double p = (1 + std::sqrt(5.0)) / 2;
  std::vector<std::array<double, 3>> v = {{-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                                          {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  auto unit = [](std::array<double, 3> a) {
    const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    return std::array<double, 3>{a[0] / n, a[1] / n, a[2] / n};
  };
  for (auto& q : v) q = unit(q);
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto m = [&](int a, int c2) {
      auto k = std::minmax(a, c2);
      auto it = mid.find(k);
      if (it != mid.end()) return it->second;
      v.push_back(unit({v[a][0] + v[c2][0], v[a][1] + v[c2][1], v[a][2] + v[c2][2]}));
      return mid[k] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> g;
    for (auto& t : f) {
      const int ab = m(t[0], t[1]), bc = m(t[1], t[2]), ca = m(t[2], t[0]);
      g.push_back({t[0], ab, ca});
      g.push_back({t[1], bc, ab});
      g.push_back({t[2], ca, bc});
      g.push_back({ab, bc, ca});
    }
    f = g;
  }
  std::vector<int> id(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) id[i] = b.node(c[0] + r * v[i][0], c[1] + r * v[i][1], c[2] + r * v[i][2]);
  // The icosahedron faces above are counter-clockwise seen from outside the sphere; reverse
  // them so that they point into the sphere (out of the air domain).
  for (auto& t : f) b.tri(id[t[0]], id[t[2]], id[t[1]], 1);
}

inline Surface sphere_in_box(double h_box, int level) {
  Builder b;
  add_box(b, {-1, -1, -1}, {1, 1, 1}, h_box);
  add_sphere(b, {0, 0, 0}, 0.4, level);
  return b.surface();
}

/// A thin plate of chord 1 (x 0..1) and span 0.5 (y 0.25..0.75) with a symmetric biconvex
/// section of thickness ratio `tc` (sharp leading and trailing edges), flat caps, tag 1; inside
/// the box [-1, 2] x [-0.25, 1.25] x [-1, 1].
inline Surface plate_in_box(int nx, int ny, double tc, double h_box) {
  Builder b;
  add_box(b, {-1, -0.25, -1}, {2, 1.25, 1}, h_box);
  auto zs = [&](int i) {
    const double x = static_cast<double>(i) / nx;
    return 2 * tc * x * (1 - x);  // half thickness, max tc/2 at mid chord
  };
  auto up = [&](int i, int j) { return b.node(static_cast<double>(i) / nx, 0.25 + 0.5 * j / ny, zs(i)); };
  auto lo = [&](int i, int j) {
    if (i == 0 || i == nx) return up(i, j);  // sharp edges: shared nodes
    return b.node(static_cast<double>(i) / nx, 0.25 + 0.5 * j / ny, -zs(i));
  };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      // Upper surface: normal +z outward of the plate = out of the air? No: the plate is a
      // body, so the domain's outward normal points into the plate (-z on the upper skin).
      b.tri(up(i, j), up(i, j + 1), up(i + 1, j), 1);
      b.tri(up(i + 1, j), up(i, j + 1), up(i + 1, j + 1), 1);
      b.tri(lo(i, j), lo(i + 1, j), lo(i, j + 1), 1);
      b.tri(lo(i + 1, j), lo(i + 1, j + 1), lo(i, j + 1), 1);
    }
  // Caps at y = 0.25 (j = 0) and y = 0.75 (j = ny): strips between upper and lower skins.
  for (int i = 0; i < nx; ++i) {
    for (int side = 0; side < 2; ++side) {
      const int j = side ? ny : 0;
      const int a = up(i, j), c = up(i + 1, j), d = lo(i + 1, j), e = lo(i, j);
      // Normal into the plate: +y at j = 0, -y at j = ny.
      std::vector<std::array<int, 3>> t;
      if (i == 0)
        t = {{a, c, d}};
      else if (i + 1 == nx)
        t = {{a, c, e}};
      else
        t = {{a, c, d}, {a, d, e}};
      for (auto q : t) {
        if (side) std::swap(q[1], q[2]);
        b.tri(q[0], q[1], q[2], 1);
      }
    }
  }
  return b.surface();
}

/// Volume enclosed by a closed triangulation, by the divergence theorem (sign from orientation).
inline double signed_volume(const Surface& s) {
  double v = 0;
  for (Eigen::Index t = 0; t < s.tris.rows(); ++t) {
    const Eigen::Vector3d a = s.nodes.row(s.tris(t, 0)), b = s.nodes.row(s.tris(t, 1)), c = s.nodes.row(s.tris(t, 2));
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

}  // namespace fixtures
