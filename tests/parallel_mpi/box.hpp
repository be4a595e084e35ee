#pragma once
// A structured box of nx x ny x nz cubes for the MPI tests, each cube split into the six
// tetrahedra of the Kuhn (Freudenthal) split: the tets are the monotone vertex paths from the
// cube's low corner to its high corner, one per order of the three axes. Neighbouring cubes
// then split their shared face along the same diagonal (low corner to high corner), so the mesh
// is conforming and each boundary quad gives the two triangles (a, b, c), (a, c, d) with a the
// low and c the high corner. Nodes are numbered x fastest, then y, then z.
#include <array>
#include <cstdint>
#include <vector>

#include "libdel/core/arrays.hpp"
#include "tests/support/kuhn_tets.hpp"

namespace del::test {

enum BoxSide : int { x_min = 1, x_max = 2, y_min = 3, y_max = 4, z_min = 5, z_max = 6 };

struct Box {
  int nx = 0, ny = 0, nz = 0;
  Points3 x;
  Tets tet;
  Tris face;
  std::vector<int> tag;  ///< BoxSide of each face
  [[nodiscard]] Index node(int i, int j, int k) const { return static_cast<Index>(i + (nx + 1) * (j + (ny + 1) * k)); }
};

/// Unit-spaced box scaled to [0, lx] x [0, ly] x [0, lz]; interior nodes moved by a deterministic
/// offset of at most `jitter` cell sizes per direction (below 1/4 every tet stays positive).
inline Box make_box(int nx, int ny, int nz, double lx, double ly, double lz, double jitter) {
  Box b;
  b.nx = nx, b.ny = ny, b.nz = nz;
  const double h[3] = {lx / nx, ly / ny, lz / nz};
  b.x.resize(static_cast<Eigen::Index>(nx + 1) * (ny + 1) * (nz + 1), 3);
  std::uint32_t state = 12345u;  // a local linear congruential generator (Numerical Recipes constants)
  auto uniform = [&state] {
    state = 1664525u * state + 1013904223u;
    return static_cast<double>(state >> 8) / static_cast<double>(1u << 24) * 2.0 - 1.0;  // [-1, 1)
  };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const int ijk[3] = {i, j, k};
        const bool interior = i > 0 && i < nx && j > 0 && j < ny && k > 0 && k < nz;
        for (int d = 0; d < 3; ++d) {
          const double offset = uniform() * jitter;
          b.x(b.node(i, j, k), d) = h[d] * (ijk[d] + (interior ? offset : 0.0));
        }
      }
  b.tet = test::kuhn_tets(nx, ny, nz, [&b](int i, int j, int k) { return b.node(i, j, k); });
  std::vector<std::array<Index, 3>> tri;
  auto quad = [&](Index a, Index bb, Index c, Index d, int side) {
    tri.push_back({a, bb, c});
    tri.push_back({a, c, d});
    b.tag.push_back(side);
    b.tag.push_back(side);
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int s = 0; s < 2; ++s) {
        const int i = s == 0 ? 0 : nx;
        quad(b.node(i, j, k), b.node(i, j + 1, k), b.node(i, j + 1, k + 1), b.node(i, j, k + 1),
             s == 0 ? x_min : x_max);
      }
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i)
      for (int s = 0; s < 2; ++s) {
        const int j = s == 0 ? 0 : ny;
        quad(b.node(i, j, k), b.node(i + 1, j, k), b.node(i + 1, j, k + 1), b.node(i, j, k + 1),
             s == 0 ? y_min : y_max);
      }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int s = 0; s < 2; ++s) {
        const int k = s == 0 ? 0 : nz;
        quad(b.node(i, j, k), b.node(i + 1, j, k), b.node(i + 1, j + 1, k), b.node(i, j + 1, k),
             s == 0 ? z_min : z_max);
      }
  b.face.resize(static_cast<Eigen::Index>(tri.size()), 3);
  for (std::size_t f = 0; f < tri.size(); ++f)
    for (int a = 0; a < 3; ++a) b.face(static_cast<Eigen::Index>(f), a) = tri[f][static_cast<std::size_t>(a)];
  return b;
}

}  // namespace del::test
