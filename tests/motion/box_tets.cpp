#include "box_tets.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <utility>

namespace del::motion::test {

bool BoxTets::on_outer_boundary(Index n) const {
  const int i = n % (nx + 1), j = (n / (nx + 1)) % (ny + 1), k = n / ((nx + 1) * (ny + 1));
  return i == 0 || i == nx || j == 0 || j == ny || k == 0 || k == nz;
}

double tet_volume(const Points3& x, const Tets& tets, Index t) {
  const Eigen::Vector3d a = x.row(tets(t, 0)), b = x.row(tets(t, 1)), c = x.row(tets(t, 2)), d = x.row(tets(t, 3));
  return (b - a).cross(c - a).dot(d - a) / 6.0;
}

BoxTets make_box_tets(int nx, int ny, int nz, double h) {
  BoxTets box;
  box.nx = nx;
  box.ny = ny;
  box.nz = nz;
  const Index n = static_cast<Index>((nx + 1) * (ny + 1) * (nz + 1));
  box.x.resize(n, 3);
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) box.x.row(box.node(i, j, k)) << h * i, h * j, h * k;
  box.tets.resize(static_cast<Eigen::Index>(6) * nx * ny * nz, 4);
  const std::array<std::array<int, 3>, 6> perms = {{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  Index t = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& p : perms) {
          std::array<int, 3> c = {i, j, k};
          std::array<Index, 4> v{};
          v[0] = box.node(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[static_cast<std::size_t>(p[static_cast<std::size_t>(s)])];
            v[static_cast<std::size_t>(s) + 1] = box.node(c[0], c[1], c[2]);
          }
          box.tets.row(t) << v[0], v[1], v[2], v[3];
          if (tet_volume(box.x, box.tets, t) < 0) std::swap(box.tets(t, 2), box.tets(t, 3));
          ++t;
        }
  box.edges = unique_edges(box.tets, n);
  return box;
}

Edges unique_edges(const Tets& tets, Index) {
  std::vector<std::pair<Index, Index>> e;
  e.reserve(static_cast<std::size_t>(tets.rows()) * 6);
  for (Index t = 0; t < tets.rows(); ++t)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        e.emplace_back(std::min(tets(t, a), tets(t, b)), std::max(tets(t, a), tets(t, b)));
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  Edges out(static_cast<Eigen::Index>(e.size()), 2);
  for (std::size_t i = 0; i < e.size(); ++i) out.row(static_cast<Eigen::Index>(i)) << e[i].first, e[i].second;
  return out;
}

void perturb(BoxTets& box, const std::vector<NodeRole>& roles, double h, double fraction, std::uint32_t seed) {
  std::uint64_t s = seed * 2654435761ull + 1;
  auto next = [&s] {  // 64-bit LCG (Knuth MMIX constants), uniform in [-1, 1)
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) / static_cast<double>(1ull << 52) - 1.0;
  };
  for (Index n = 0; n < box.x.rows(); ++n) {
    if (roles[static_cast<std::size_t>(n)] != NodeRole::free || box.on_outer_boundary(n)) continue;
    for (int d = 0; d < 3; ++d) box.x(n, d) += fraction * h * next();
  }
}

std::vector<NodeRole> block_roles(const BoxTets& box, int i0, int i1, int j0, int j1, int k0, int k1, NodeRole outer) {
  std::vector<NodeRole> roles(static_cast<std::size_t>(box.x.rows()), NodeRole::free);
  for (int k = 0; k <= box.nz; ++k)
    for (int j = 0; j <= box.ny; ++j)
      for (int i = 0; i <= box.nx; ++i) {
        const Index n = box.node(i, j, k);
        if (box.on_outer_boundary(n)) roles[static_cast<std::size_t>(n)] = outer;
        if (i >= i0 && i <= i1 && j >= j0 && j <= j1 && k >= k0 && k <= k1)
          roles[static_cast<std::size_t>(n)] = NodeRole::prescribed;
      }
  return roles;
}

}  // namespace del::motion::test
