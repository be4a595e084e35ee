// Benchmark (not a test): what a compact decomposition would give on a mesh where spanwise slabs
// stop scaling. Cuts mesh.h5 by recursive coordinate bisection (split the longest side of each
// part's bounding box at the node median, node counts as equal as slabs') and prints, per part
// count, the one-layer ghost share and the busiest part's cells over the fair share, the same
// measures as `partition --report` for L = 1, beside the slabs' figures.
//   bench_rcb mesh.h5 [N ...]   (default 2 4 8 16 32 64)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <vector>

#include "libdel/core/error.hpp"
#include "libdel/io/product.hpp"
#include "libdel/mesh/advfront/mesh_reader.hpp"
#include "libdel/parallel/partition_report.hpp"

using namespace del;

namespace {

// Owner of every node: parts [first, first + n_parts) over nodes idx, recursively.
void bisect(const Points3& x, std::vector<Index>& idx, std::size_t lo, std::size_t hi, int first, int n_parts,
            std::vector<int>& owner) {
  if (n_parts == 1) {
    for (std::size_t k = lo; k < hi; ++k) owner[static_cast<std::size_t>(idx[k])] = first;
    return;
  }
  int axis = 0;
  double ext[3];
  for (int a = 0; a < 3; ++a) {
    double mn = 1e300, mx = -1e300;
    for (std::size_t k = lo; k < hi; ++k) mn = std::min(mn, x(idx[k], a)), mx = std::max(mx, x(idx[k], a));
    ext[a] = mx - mn;
    if (ext[a] > ext[axis]) axis = a;
  }
  const int left = n_parts / 2;
  const std::size_t mid = lo + (hi - lo) * static_cast<std::size_t>(left) / static_cast<std::size_t>(n_parts);
  std::nth_element(idx.begin() + static_cast<std::ptrdiff_t>(lo), idx.begin() + static_cast<std::ptrdiff_t>(mid),
                   idx.begin() + static_cast<std::ptrdiff_t>(hi),
                   [&](Index a, Index b) { return x(a, axis) < x(b, axis) || (x(a, axis) == x(b, axis) && a < b); });
  bisect(x, idx, lo, mid, first, left, owner);
  bisect(x, idx, mid, hi, first + left, n_parts - left, owner);
}

struct Figures {
  double share_mean = 0, share_max = 0, work_max = 0;
  int neighbours_max = 0;
};

// One-layer ghosts (nodes of other parts sharing a tet with an owned node), tets touching owned.
Figures measure(const Tets& t, Index n, const std::vector<int>& owner, int n_parts) {
  std::vector<std::vector<Index>> ghosts(static_cast<std::size_t>(n_parts));
  std::vector<Index> cells(static_cast<std::size_t>(n_parts), 0), owned(static_cast<std::size_t>(n_parts), 0);
  for (Index i = 0; i < n; ++i) ++owned[static_cast<std::size_t>(owner[static_cast<std::size_t>(i)])];
  for (Eigen::Index e = 0; e < t.rows(); ++e) {
    int parts[4];
    for (int a = 0; a < 4; ++a) parts[a] = owner[static_cast<std::size_t>(t(e, a))];
    for (int a = 0; a < 4; ++a) {
      bool first = true;
      for (int b = 0; b < a; ++b) first = first && parts[b] != parts[a];
      if (!first) continue;
      ++cells[static_cast<std::size_t>(parts[a])];
      for (int b = 0; b < 4; ++b)
        if (parts[b] != parts[a]) ghosts[static_cast<std::size_t>(parts[a])].push_back(t(e, b));
    }
  }
  Figures f;
  std::vector<std::vector<int>> nb(static_cast<std::size_t>(n_parts));
  for (int p = 0; p < n_parts; ++p) {
    auto& g = ghosts[static_cast<std::size_t>(p)];
    std::sort(g.begin(), g.end());
    g.erase(std::unique(g.begin(), g.end()), g.end());
    std::vector<int> q;
    for (Index i : g) q.push_back(owner[static_cast<std::size_t>(i)]);
    std::sort(q.begin(), q.end());
    q.erase(std::unique(q.begin(), q.end()), q.end());
    const double share = static_cast<double>(g.size()) / static_cast<double>(owned[static_cast<std::size_t>(p)]);
    f.share_mean += share / n_parts;
    f.share_max = std::max(f.share_max, share);
    f.work_max = std::max(
        f.work_max, static_cast<double>(cells[static_cast<std::size_t>(p)]) * n_parts / static_cast<double>(t.rows()));
    f.neighbours_max = std::max(f.neighbours_max, static_cast<int>(q.size()));
  }
  return f;
}

int run(int argc, char** argv) {
  if (argc < 2) DEL_FAIL(usage, "usage: bench_rcb mesh.h5 [N ...]");
  std::vector<int> counts;
  for (int i = 2; i < argc; ++i) counts.push_back(std::atoi(argv[i]));
  if (counts.empty()) counts = {2, 4, 8, 16, 32, 64};
  const io::InputFile mesh(argv[1], io::schema::mesh);
  const auto m = advfront::read_mesh(mesh, advfront::MeshParts::volume);
  const auto n = static_cast<Index>(m.nodes.rows());
  std::printf(
      "bench_rcb: %s, %lld nodes, %lld tets; one ghost layer; slabs (partition --report) against recursive "
      "coordinate bisection\n",
      argv[1], static_cast<long long>(n), static_cast<long long>(m.tets.rows()));
  std::printf("     N | slabs: share mean  max  work  nbrs | RCB: share mean  max  work  nbrs\n");
  const auto schedule = par::halo_schedule(1, 3, true);
  for (int np : counts) {
    if (np < 1 || 2 * np > n) DEL_FAIL(usage, "bench_rcb: part count " << np << " out of range");
    const auto slabs = par::partition_slabs(m.nodes, m.tets, np, 1);
    const auto r = par::report_partition(slabs, static_cast<Index>(m.tets.rows()), schedule);
    int nb = 0;
    for (const auto& s : r.slabs) nb = std::max(nb, s.neighbours);
    // The measure below, on the slabs' owners, reproduces the report: the two count alike.
    const Figures fs = measure(m.tets, n, std::vector<int>(slabs.owner.begin(), slabs.owner.end()), np);
    DEL_CHECK(std::abs(fs.share_mean - r.ghost_share.mean) < 1e-9 && std::abs(fs.work_max - r.work.max) < 1e-9 &&
                  fs.neighbours_max == nb,
              "bench_rcb: the measure disagrees with the report on slabs (" << fs.share_mean << " against "
                                                                            << r.ghost_share.mean << ")");
    std::vector<Index> idx(static_cast<std::size_t>(n));
    std::iota(idx.begin(), idx.end(), 0);
    std::vector<int> owner(static_cast<std::size_t>(n), 0);
    bisect(m.nodes, idx, 0, idx.size(), 0, np, owner);
    const Figures f = measure(m.tets, n, owner, np);
    std::printf("  %4d |        %6.3f %6.3f %5.2f %4d |      %6.3f %6.3f %5.2f %4d\n", np, r.ghost_share.mean,
                r.ghost_share.max, r.work.max, nb, f.share_mean, f.share_max, f.work_max, f.neighbours_max);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return static_cast<int>(e.code());
  }
}
