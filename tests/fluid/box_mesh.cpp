// Structured box meshes split into tetrahedra, for the flow verification tests.
#include "box_mesh.hpp"

#include <array>
#include <random>
#include <vector>

#include "tests/support/kuhn_tets.hpp"

namespace del::fluid::test {

BoxMesh make_box(int nx, int ny, int nz, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  BoxMesh m;
  m.nx = nx;
  m.ny = ny;
  m.nz = nz;
  const Eigen::Index n = static_cast<Eigen::Index>(nx + 1) * (ny + 1) * (nz + 1);
  m.x.resize(n, 3);
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const Index v = m.node(i, j, k);
        m.x(v, 0) = lo.x() + (hi.x() - lo.x()) * i / nx;
        m.x(v, 1) = lo.y() + (hi.y() - lo.y()) * j / ny;
        m.x(v, 2) = lo.z() + (hi.z() - lo.z()) * k / nz;
      }
  m.tet = del::test::kuhn_tets(nx, ny, nz, [&m](int i, int j, int k) { return m.node(i, j, k); });
  // Boundary quads split along the diagonal from their lowest to their highest corner, which is
  // the diagonal the Kuhn split puts there.
  std::vector<std::array<Index, 3>> tris;
  std::vector<int> tags;
  auto quad = [&](Index a, Index b, Index c, Index d, int tag) {  // a lowest, d highest corner
    tris.push_back({a, b, d});
    tris.push_back({a, c, d});
    tags.push_back(tag);
    tags.push_back(tag);
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      quad(m.node(0, j, k), m.node(0, j + 1, k), m.node(0, j, k + 1), m.node(0, j + 1, k + 1), x_min);
      quad(m.node(nx, j, k), m.node(nx, j + 1, k), m.node(nx, j, k + 1), m.node(nx, j + 1, k + 1), x_max);
    }
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      quad(m.node(i, 0, k), m.node(i + 1, 0, k), m.node(i, 0, k + 1), m.node(i + 1, 0, k + 1), y_min);
      quad(m.node(i, ny, k), m.node(i + 1, ny, k), m.node(i, ny, k + 1), m.node(i + 1, ny, k + 1), y_max);
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      quad(m.node(i, j, 0), m.node(i + 1, j, 0), m.node(i, j + 1, 0), m.node(i + 1, j + 1, 0), z_min);
      quad(m.node(i, j, nz), m.node(i + 1, j, nz), m.node(i, j + 1, nz), m.node(i + 1, j + 1, nz), z_max);
    }
  m.faces.tri.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t f = 0; f < tris.size(); ++f)
    for (int j = 0; j < 3; ++j) m.faces.tri(static_cast<Eigen::Index>(f), j) = tris[f][static_cast<std::size_t>(j)];
  m.faces.tag = std::move(tags);
  return m;
}

void perturb_interior(BoxMesh& m, double fraction, std::uint32_t seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-fraction, fraction);
  const Eigen::Vector3d h((m.x(m.node(m.nx, 0, 0), 0) - m.x(0, 0)) / m.nx,
                          (m.x(m.node(0, m.ny, 0), 1) - m.x(0, 1)) / m.ny,
                          (m.x(m.node(0, 0, m.nz), 2) - m.x(0, 2)) / m.nz);
  for (int k = 1; k < m.nz; ++k)
    for (int j = 1; j < m.ny; ++j)
      for (int i = 1; i < m.nx; ++i)
        for (int d = 0; d < 3; ++d) m.x(m.node(i, j, k), d) += u(gen) * h[d];
}

void set_all_sides(BoxMesh& m, BoundaryKind kind) {
  for (int s = x_min; s <= z_max; ++s) m.faces.kind_of[s] = kind;
}

}  // namespace del::fluid::test
