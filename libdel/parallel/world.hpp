#pragma once
// The ranks a program runs on, for code outside this folder (it never includes <mpi.h>): a
// program's main makes one `World`; started by an MPI launcher (mpirun, mpiexec, srun: the
// launcher's environment says so) it initialises MPI and spans MPI_COMM_WORLD, otherwise it is
// one rank without MPI. It hands out the reduction and the halo exchange of a rank's part, the
// gather of owned nodal values to rank 0 in global numbering, and the abort that stops every
// rank when one fails.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "libdel/parallel/comm.hpp"
#include "libdel/parallel/partition.hpp"

namespace del::par {

class World {
 public:
  /// Initialises MPI when launched by an MPI launcher; `argc`/`argv` as main received them.
  World(int& argc, char**& argv);
  /// One rank, no MPI (library callers and tests without a launcher).
  World();
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  [[nodiscard]] int rank() const;
  [[nodiscard]] int size() const;
  [[nodiscard]] bool root() const { return rank() == 0; }
  /// Global reductions over all ranks (bit-identical on every rank).
  [[nodiscard]] Reduction& reduction() const;
  /// The halo exchange of this rank's part (collective when size() > 1: every rank calls it).
  [[nodiscard]] std::unique_ptr<HaloExchange> make_halo(const RankPart& part, int max_comp = 5) const;
  /// Collective: rank 0 receives every rank's items (`n_comp` doubles each, item i at global
  /// position `global[i]`) as one array of n_global x n_comp in global order; other ranks get an
  /// empty vector. Each global position must come from exactly one rank.
  [[nodiscard]] std::vector<double> gather_to_root(std::span<const double> values, std::span<const Index> global,
                                                   int n_comp, Index n_global) const;
  /// Collective: rank 0's bytes on every rank.
  void broadcast(std::string& text) const;
  void barrier() const;
  /// Stops every rank at once (MPI_Abort with `code`; without MPI, std::exit). For a failure on
  /// one rank, which the others cannot learn of while they wait in a collective call.
  [[noreturn]] void abort(int code) const;

 private:
  struct Mpi;
  std::unique_ptr<Mpi> mpi_;  ///< null: one rank, no MPI
  mutable SingleRank single_;
};

/// Whether the program was started by an MPI launcher (its environment variables).
[[nodiscard]] bool launched_by_mpi();

/// Test hook: the step at which DEL_TEST_FAIL_AT=RANK:STEP makes rank `rank` throw (as a rank
/// whose flow goes bad inside a stage would), or -1. The tests of a failing rank use it.
[[nodiscard]] long injected_failure_step(int rank);

}  // namespace del::par
