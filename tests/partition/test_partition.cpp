// Spanwise slab partition: every node owned once, slabs of equal counts ordered in y, ghost
// layers equal to the edge-distance layers found by brute force, tets complete on every rank,
// matching send/receive lists, and an in-memory halo exchange that fills every ghost correctly.
#include <boost/test/unit_test.hpp>
#include <random>
#include <set>

#include "libdel/core/error.hpp"
#include "libdel/parallel/partition.hpp"

using namespace del;

namespace {
// Structured box of nx x ny x nz cells, 6 tets per cell (Kuhn split), perturbed inside.
void box(int nx, int ny, int nz, Points3& x, Tets& t) {
  auto id = [&](int i, int j, int k) { return static_cast<Index>(i + (nx + 1) * (j + (ny + 1) * k)); };
  x.resize((nx + 1) * (ny + 1) * (nz + 1), 3);
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const bool inner = i > 0 && i < nx && j > 0 && j < ny && k > 0 && k < nz;
        x.row(id(i, j, k)) << i + (inner ? u(gen) : 0), j + (inner ? u(gen) : 0), k + (inner ? u(gen) : 0);
      }
  std::vector<Index> tv;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& p : perms) {
          int c[3] = {i, j, k};
          tv.push_back(id(c[0], c[1], c[2]));
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            tv.push_back(id(c[0], c[1], c[2]));
          }
        }
  t = Eigen::Map<Tets>(tv.data(), static_cast<Eigen::Index>(tv.size() / 4), 4);
}
}  // namespace

BOOST_AUTO_TEST_CASE(slabs_layers_and_lists) {
  Points3 x;
  Tets t;
  box(6, 12, 5, x, t);
  const Index n = static_cast<Index>(x.rows());
  std::vector<std::set<Index>> nb(n);
  for (Eigen::Index e = 0; e < t.rows(); ++e)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        if (a != b) nb[t(e, a)].insert(t(e, b));
  for (int parts : {1, 3, 4}) {
    for (int layers : {1, 2, 4}) {
      const auto p = par::partition_slabs(x, t, parts, layers);
      // Ownership: once each, equal counts within one, slabs ordered in y.
      std::vector<int> count(parts, 0);
      for (auto o : p.owner) ++count[o];
      for (int r = 0; r < parts; ++r) BOOST_TEST(std::abs(count[r] - n / parts) <= 1);
      for (Index i = 0; i < n; ++i)
        for (Index j = 0; j < n; ++j)
          if (p.owner[i] < p.owner[j]) BOOST_REQUIRE(x(i, 1) <= x(j, 1));
      for (int r = 0; r < parts; ++r) {
        const auto& rp = p.ranks[r];
        // Layers by brute force: layer k = nodes at edge distance exactly k from the owned set.
        std::set<Index> seen;
        std::vector<Index> front;
        for (Index i = 0; i < n; ++i)
          if (p.owner[i] == r) seen.insert(i), front.push_back(i);
        for (int l = 1; l <= layers; ++l) {
          std::set<Index> next;
          for (Index i : front)
            for (Index j : nb[i])
              if (!seen.count(j)) next.insert(j);
          std::set<Index> got(rp.local_to_global.begin() + rp.layer_offsets[l],
                              rp.local_to_global.begin() + rp.layer_offsets[l + 1]);
          BOOST_TEST((got == next), "rank " << r << " layer " << l);
          seen.insert(next.begin(), next.end());
          front.assign(next.begin(), next.end());
        }
        // Every tet touching an owned node is complete locally.
        std::set<Index> local_tets(rp.tet_global.begin(), rp.tet_global.end());
        for (Eigen::Index e = 0; e < t.rows(); ++e) {
          bool touches = false;
          for (int a = 0; a < 4; ++a) touches = touches || p.owner[t(e, a)] == r;
          if (touches) BOOST_REQUIRE(local_tets.count(static_cast<Index>(e)));
        }
      }
      // Halo exchange in memory: owners write g(i), ghosts start as garbage.
      std::vector<std::vector<double>> f(parts);
      for (int r = 0; r < parts; ++r) {
        const auto& rp = p.ranks[r];
        f[r].assign(rp.n_local(), -1.0);
        for (Index k = 0; k < rp.n_owned(); ++k) f[r][k] = 10.0 * rp.local_to_global[k] + 1;
      }
      for (int r = 0; r < parts; ++r) {
        const auto& rp = p.ranks[r];
        for (std::size_t q = 0; q < rp.neighbours.size(); ++q) {
          const int s = rp.neighbours[q];
          const auto& sp = p.ranks[s];
          const auto it = std::find(sp.neighbours.begin(), sp.neighbours.end(), r);
          BOOST_REQUIRE(it != sp.neighbours.end());
          const auto qs = static_cast<std::size_t>(it - sp.neighbours.begin());
          BOOST_REQUIRE(sp.send_ptr[qs + 1] - sp.send_ptr[qs] == rp.recv_ptr[q + 1] - rp.recv_ptr[q]);
          for (Index m = 0; m < rp.recv_ptr[q + 1] - rp.recv_ptr[q]; ++m)
            f[r][rp.recv[rp.recv_ptr[q] + m]] = f[s][sp.send[sp.send_ptr[qs] + m]];
        }
        for (Index k = 0; k < rp.n_local(); ++k) BOOST_REQUIRE(f[r][k] == 10.0 * rp.local_to_global[k] + 1);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(impossible_requests_are_refused) {
  Points3 x;
  Tets t;
  box(2, 2, 2, x, t);
  BOOST_CHECK_THROW(par::partition_slabs(x, t, 0, 1), del::Error);
  BOOST_CHECK_THROW(par::partition_slabs(x, t, 2, 5), del::Error);
  BOOST_CHECK_THROW(par::partition_slabs(x, t, 1000, 1), del::Error);
}
