// MpiHalo under mpiexec (2, 3 or 4 ranks): after an exchange every ghost holds its owner's value
// and no owned value changed, for fields of 1 and 5 components and partitions with 1 and 4
// ghost layers. The owner's value is a closed-form function of the global node and component
// (exactly representable), so the expected ghost value is known without any communication.
// Also: pack-at-begin semantics, buffer reuse across calls, refused misuse, and a timing.
#include <chrono>
#include <cmath>
#include <limits>

#include "box.hpp"
#include "libdel/core/error.hpp"
#include "libdel/parallel/mpi_context.hpp"
#include "libdel/parallel/mpi_halo.hpp"
#include "libdel/parallel/mpi_reduction.hpp"
#include "tests/support/mpi_test.hpp"

using namespace del;

namespace {

double owner_value(Index global, int comp, int round) { return 10.0 * global + comp + 0.25 + 1000.0 * round; }

void fill_owned(std::vector<double>& f, const par::RankPart& part, int nc, int round) {
  for (Index l = 0; l < part.n_local(); ++l)
    for (int c = 0; c < nc; ++c)
      f[static_cast<std::size_t>(l) * nc + c] =
          l < part.n_owned() ? owner_value(part.local_to_global[static_cast<std::size_t>(l)], c, round)
                             : std::numeric_limits<double>::quiet_NaN();
}

/// Count of local entries that differ from the owner's value of `round`.
Index wrong_entries(const std::vector<double>& f, const par::RankPart& part, int nc, int round) {
  Index wrong = 0;
  for (Index l = 0; l < part.n_local(); ++l)
    for (int c = 0; c < nc; ++c)
      wrong += f[static_cast<std::size_t>(l) * nc + c] !=
               owner_value(part.local_to_global[static_cast<std::size_t>(l)], c, round);
  return wrong;
}

template <class F>
bool refused(F&& f, Exit code) {
  try {
    f();
  } catch (const Error& e) {
    return e.code() == code;
  }
  return false;
}

}  // namespace

void del::test::run_mpi_test(const del::test::MpiTest& t) {
  par::MpiComm& comm = t.comm;
  par::MpiReduction& reduce = t.reduce;
  test::MpiCheck& check = t.check;
  const int n_ranks = comm.size();
  check.note("ranks: " + std::to_string(n_ranks));

  // 6 x 12 x 4 cubes, slabs along y: with 4 ranks and 4 ghost layers a ghost region spans
  // more than one neighbouring slab, so non-adjacent neighbours are exercised too.
  const test::Box box = test::make_box(6, 12, 4, 1.0, 2.0, 0.7, 0.15);
  for (int layers : {1, 4}) {
    const par::Partition p = par::partition_slabs(box.x, box.tet, n_ranks, layers);
    const par::RankPart& part = p.ranks[static_cast<std::size_t>(comm.rank())];
    const std::string where = std::to_string(layers) + " ghost layers";
    // Every rank has ghosts from at least one neighbour when there are two ranks or more, and
    // the outermost layer is not empty.
    check(part.n_local() > part.n_owned() && !part.neighbours.empty(), where + ": the rank holds ghosts");
    check(
        part.layer_offsets[static_cast<std::size_t>(layers) + 1] > part.layer_offsets[static_cast<std::size_t>(layers)],
        where + ": outermost ghost layer is not empty");
    par::MpiHalo halo(comm, part, 5);
    for (int nc : {1, 5}) {
      const std::string what = where + ", " + std::to_string(nc) + " components";
      std::vector<double> f(static_cast<std::size_t>(part.n_local()) * nc);
      for (int round = 0; round < 3; ++round) {  // repeated calls reuse the same buffers
        fill_owned(f, part, nc, round);
        halo.exchange({f.data(), nc, part.n_local()});
        const Index wrong = wrong_entries(f, part, nc, round);
        check(wrong == 0, what + ", round " + std::to_string(round) + ": " + std::to_string(wrong) + " wrong entries");
      }
      // Values are packed at begin: owned values changed between begin and end do not travel.
      fill_owned(f, part, nc, 7);
      halo.begin({f.data(), nc, part.n_local()});
      for (Index l = 0; l < part.n_owned() * nc; ++l) f[static_cast<std::size_t>(l)] = -1.0;
      halo.end({f.data(), nc, part.n_local()});
      Index wrong = 0;
      for (Index l = part.n_owned(); l < part.n_local(); ++l)
        for (int c = 0; c < nc; ++c)
          wrong += f[static_cast<std::size_t>(l) * nc + c] !=
                   owner_value(part.local_to_global[static_cast<std::size_t>(l)], c, 7);
      check(wrong == 0, what + ": ghosts carry the values at begin (" + std::to_string(wrong) + " wrong)");
    }
    // Misuse is refused with exit 3 before any message is posted.
    std::vector<double> g(static_cast<std::size_t>(part.n_local()) * 6);
    check(refused(
              [&] {
                halo.begin({g.data(), 6, part.n_local()});
              },
              Exit::bad_input),
          where + ": 6 components refused");
    check(refused(
              [&] {
                halo.begin({g.data(), 1, part.n_local() - 1});
              },
              Exit::bad_input),
          where + ": wrong node count refused");
    check(refused(
              [&] {
                halo.end({g.data(), 1, part.n_local()});
              },
              Exit::bad_input),
          where + ": end without begin refused");
    halo.begin({g.data(), 1, part.n_local()});
    check(refused(
              [&] {
                halo.begin({g.data(), 1, part.n_local()});
              },
              Exit::bad_input),
          where + ": second begin refused");
    halo.end({g.data(), 1, part.n_local()});
  }
  // A partition for another rank count: rank N-1's part of N+1 slabs names rank N, which does
  // not exist; every rank must be refused (none left waiting in a collective).
  {
    const par::Partition p = par::partition_slabs(box.x, box.tet, n_ranks + 1, 1);
    check(refused([&] { par::MpiHalo h(comm, p.ranks[static_cast<std::size_t>(comm.rank())], 5); }, Exit::bad_input),
          "partition for N+1 ranks refused");
    // Parts of two partitions (1 and 2 ghost layers) mixed: list lengths differ between partners.
    const par::Partition p1 = par::partition_slabs(box.x, box.tet, n_ranks, 1);
    const par::Partition p2 = par::partition_slabs(box.x, box.tet, n_ranks, 2);
    const auto& mixed = (comm.rank() == 0 ? p1 : p2).ranks[static_cast<std::size_t>(comm.rank())];
    check(refused([&] { par::MpiHalo h(comm, mixed, 5); }, Exit::bad_input), "mismatched send/receive lists refused");
  }

  // Timing: 5-component exchanges on a 20 x 40 x 10 box (9471 nodes), one ghost layer.
  {
    const test::Box big = test::make_box(20, 40, 10, 1.0, 2.0, 0.5, 0.1);
    const par::Partition p = par::partition_slabs(big.x, big.tet, n_ranks, 1);
    const par::RankPart& part = p.ranks[static_cast<std::size_t>(comm.rank())];
    par::MpiHalo halo(comm, part, 5);
    std::vector<double> f(static_cast<std::size_t>(part.n_local()) * 5);
    fill_owned(f, part, 5, 0);
    const int reps = 2000;
    halo.exchange({f.data(), 5, part.n_local()});
    const auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < reps; ++r) halo.exchange({f.data(), 5, part.n_local()});
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / reps;
    check(wrong_entries(f, part, 5, 0) == 0, "timed exchanges are correct");
    const double worst = reduce.max(us);
    const double ghosts = reduce.max(static_cast<double>(part.n_local() - part.n_owned()));
    std::ostringstream os;
    os << "timing: " << big.x.rows() << " nodes, up to " << ghosts << " ghosts per rank, 5 components: " << worst
       << " us per exchange (slowest rank, mean of " << reps << ")";
    check.note(os.str());
  }
}
