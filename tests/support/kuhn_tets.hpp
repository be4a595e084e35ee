#pragma once
// The Kuhn (Freudenthal) split of a structured nx x ny x nz grid of cubes into six positive
// tetrahedra per cube, one per monotone path 000 -> 111 through the cube's corners (the six
// axis permutations): conforming across cubes, every tet of volume h^3/6. The test box meshes of
// tests/fluid and tests/parallel_mpi are built on it.
#include <array>

#include "libdel/core/arrays.hpp"

namespace del::test {

/// `node(i, j, k)` gives the index of grid point (i, j, k), 0 <= i <= nx etc.
template <class NodeIndex>
Tets kuhn_tets(int nx, int ny, int nz, const NodeIndex& node) {
  static constexpr std::array<std::array<int, 3>, 6> perms = {
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  Tets tet(static_cast<Eigen::Index>(6) * nx * ny * nz, 4);
  Eigen::Index t = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& p : perms) {
          int c[3] = {i, j, k};
          tet(t, 0) = node(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[static_cast<std::size_t>(s)]];
            tet(t, s + 1) = node(c[0], c[1], c[2]);
          }
          ++t;
        }
  return tet;
}

}  // namespace del::test
