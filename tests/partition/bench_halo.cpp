// Benchmark (not a test): the cost of one halo exchange on a real mesh. Under mpirun, every rank
// reads mesh.h5, cuts it into one spanwise slab per rank (par::partition_slabs, or a partition
// file), builds its local mesh, and times K exchanges of a 5-component and a 1-component nodal
// field through par::MpiHalo, after checking that one exchange fills every ghost with its
// owner's value. Prints the busiest rank's mean time per exchange and the bytes it sends.
//   mpirun -n 2 build/bin/bench_halo mesh.h5 [--ghost-layers L] [--exchanges K] [--partition part.h5]
// pipelines/bench_parallel.sh runs it on the production FX-35 mesh (docs/results/parallel-scaling.md).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "libdel/core/error.hpp"
#include "libdel/core/log.hpp"
#include "libdel/io/product.hpp"
#include "libdel/mesh/advfront/mesh_reader.hpp"
#include "libdel/parallel/local_mesh.hpp"
#include "libdel/parallel/mpi_context.hpp"
#include "libdel/parallel/mpi_halo.hpp"
#include "libdel/parallel/mpi_reduction.hpp"
#include "libdel/parallel/partition_file.hpp"

using namespace del;

namespace {

struct Args {
  std::string mesh, partition;
  int layers = 1, exchanges = 2000;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) DEL_FAIL(usage, "bench_halo: " << s << " needs a value");
      return argv[++i];
    };
    if (s == "--ghost-layers")
      a.layers = std::atoi(value().c_str());
    else if (s == "--exchanges")
      a.exchanges = std::atoi(value().c_str());
    else if (s == "--partition")
      a.partition = value();
    else if (a.mesh.empty() && s[0] != '-')
      a.mesh = s;
    else
      DEL_FAIL(usage, "bench_halo: unknown argument '" << s
                                                       << "'; usage: mpirun -n N bench_halo mesh.h5 [--ghost-layers L] "
                                                          "[--exchanges K] [--partition part.h5]");
  }
  if (a.mesh.empty()) DEL_FAIL(usage, "bench_halo: usage: mpirun -n N bench_halo mesh.h5 [--ghost-layers L] ...");
  if (a.layers < 1 || a.layers > 4) DEL_FAIL(usage, "bench_halo: --ghost-layers must be 1 to 4");
  if (a.exchanges < 1) DEL_FAIL(usage, "bench_halo: --exchanges must be at least 1");
  return a;
}

// Seconds per exchange of an n_comp field on the busiest rank: `batches` batches of `k` exchanges
// started together, each batch's mean on the slowest rank; the fastest batch and the median. The
// machine is shared (other processes take cores at times), so the fastest batch is the cost of
// the exchange itself and the median what a loaded machine gives.
struct Cost {
  double best = 0, median = 0;
};
Cost time_exchanges(par::MpiHalo& halo, par::MpiReduction& reduce, std::vector<double>& f, int n_comp, Index n_local,
                    int k, int batches) {
  const par::NodalField field{f.data(), n_comp, n_local};
  for (int i = 0; i < 20; ++i) halo.exchange(field);  // warm-up: connections, caches
  std::vector<double> t(static_cast<std::size_t>(batches));
  for (auto& tb : t) {
    (void)reduce.max(0.0);  // start together
    const Timer timer;
    for (int i = 0; i < k; ++i) halo.exchange(field);
    tb = reduce.max(timer.seconds() / k);
  }
  std::sort(t.begin(), t.end());
  return {t.front(), t[t.size() / 2]};
}

int run(int argc, char** argv) {
  par::MpiSession session(argc, argv);
  par::MpiComm comm;
  par::MpiReduction reduce(comm);
  const Args a = parse(argc, argv);
  const io::InputFile mesh_file(a.mesh, io::schema::mesh);
  const auto m = advfront::read_mesh(mesh_file, advfront::MeshParts::with_boundary);
  const Timer tp;
  par::Partition p;
  if (!a.partition.empty()) {
    const io::InputFile pf(a.partition, io::schema::partition);
    p = par::read_partition(pf, &mesh_file, comm.size());
  } else {
    p = par::partition_slabs(m.nodes, m.tets, comm.size(), a.layers);
  }
  const double partition_s = tp.seconds();
  const par::RankPart& part = p.ranks[static_cast<std::size_t>(comm.rank())];
  const std::vector<int> tags(m.boundary_tags.begin(), m.boundary_tags.end());
  const auto local =
      par::build_local_mesh(m.nodes, m.tets, m.boundary_faces, tags, part,
                            p.ghost_layers > 1 ? par::LocalCells::all_local : par::LocalCells::touching_owned);
  par::MpiHalo halo(comm, part, 5);
  const Index n_local = part.n_local();

  // Correctness first: ghosts get the owner's coordinates (5 components: x, y, z, x+y, rank-free).
  std::vector<double> f(static_cast<std::size_t>(5 * n_local), -1.0);
  for (Index i = 0; i < part.n_owned(); ++i)
    for (int c = 0; c < 5; ++c) f[static_cast<std::size_t>(5 * i + c)] = c < 3 ? local.x(i, c) : local.x(i, 0) + c;
  halo.exchange({f.data(), 5, n_local});
  double wrong = 0;
  for (Index i = 0; i < n_local; ++i)
    for (int c = 0; c < 5; ++c)
      wrong += f[static_cast<std::size_t>(5 * i + c)] != (c < 3 ? local.x(i, c) : local.x(i, 0) + c);
  wrong = reduce.sum(wrong);
  if (wrong > 0) DEL_FAIL(compute, "bench_halo: " << wrong << " ghost values differ from their owners'");

  const int batches = std::max(1, std::min(20, a.exchanges / 50));
  const int k = std::max(1, a.exchanges / batches);
  const Cost t5 = time_exchanges(halo, reduce, f, 5, n_local, k, batches);
  const Cost t1 = time_exchanges(halo, reduce, f, 1, n_local, k, batches);
  const double sent_max = reduce.max(static_cast<double>(halo.n_sent()));
  const double sent_all = reduce.sum(static_cast<double>(halo.n_sent()));
  const double ghosts_max = reduce.max(static_cast<double>(n_local - part.n_owned()));
  const double neighbours_max = reduce.max(halo.n_neighbours());
  if (comm.rank() == 0) {
    std::printf("bench_halo: %s, %lld nodes, %lld tets; %d ranks, L = %d (partition %.2f s)\n", a.mesh.c_str(),
                static_cast<long long>(m.nodes.rows()), static_cast<long long>(m.tets.rows()), comm.size(),
                p.ghost_layers, partition_s);
    std::printf("  busiest rank: %.0f ghosts, %.0f nodes sent per exchange (all ranks %.0f), %.0f neighbours\n",
                ghosts_max, sent_max, sent_all, neighbours_max);
    std::printf("  5-component exchange: %.1f us (fastest of %d batches of %d; median %.1f us), %.1f KiB sent\n",
                1e6 * t5.best, batches, k, 1e6 * t5.median, 40.0 * sent_max / 1024.0);
    std::printf("  1-component exchange: %.1f us (median %.1f us), %.1f KiB sent\n", 1e6 * t1.best, 1e6 * t1.median,
                8.0 * sent_max / 1024.0);
    std::printf("  csv: ranks,L,nodes,sent_max,us_5comp,us_5comp_median,us_1comp,us_1comp_median\n");
    std::printf("  csv: %d,%d,%lld,%.0f,%.2f,%.2f,%.2f,%.2f\n", comm.size(), p.ghost_layers,
                static_cast<long long>(m.nodes.rows()), sent_max, 1e6 * t5.best, 1e6 * t5.median, 1e6 * t1.best,
                1e6 * t1.median);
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
