// World: the MPI session and communicator behind an interface without <mpi.h>.
#include "libdel/parallel/world.hpp"

#include <cstdio>
#include <cstdlib>

#include "libdel/core/error.hpp"
#include "libdel/parallel/mpi_context.hpp"
#include "libdel/parallel/mpi_halo.hpp"
#include "libdel/parallel/mpi_reduction.hpp"

namespace del::par {

struct World::Mpi {
  Mpi(int& argc, char**& argv) : session(argc, argv), reduction(comm) {}
  MpiSession session;
  MpiComm comm;
  MpiReduction reduction;
};

bool launched_by_mpi() {
  // Open MPI (mpirun), MPICH/Intel (hydra: PMI_RANK), PMIx launchers (srun --mpi=pmix, prte).
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_RANK", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

long injected_failure_step(int rank) {
  const char* v = std::getenv("DEL_TEST_FAIL_AT");
  if (!v) return -1;
  int r = -1;
  long k = -1;
  if (std::sscanf(v, "%d:%ld", &r, &k) != 2 || r != rank) return -1;
  return k;
}

World::World(int& argc, char**& argv) {
  if (launched_by_mpi()) mpi_ = std::make_unique<Mpi>(argc, argv);
}
World::World() = default;
World::~World() = default;

int World::rank() const { return mpi_ ? mpi_->comm.rank() : 0; }
int World::size() const { return mpi_ ? mpi_->comm.size() : 1; }

Reduction& World::reduction() const {
  if (mpi_) return mpi_->reduction;
  return single_;
}

std::unique_ptr<HaloExchange> World::make_halo(const RankPart& part, int max_comp) const {
  if (mpi_) return std::make_unique<MpiHalo>(mpi_->comm, part, max_comp);
  return std::make_unique<SingleRank>();
}

std::vector<double> World::gather_to_root(std::span<const double> values, std::span<const Index> global, int n_comp,
                                          Index n_global) const {
  const auto nc = static_cast<std::size_t>(n_comp);
  DEL_CHECK(values.size() == global.size() * nc,
            "internal error: gather of " << global.size() << " items with " << values.size() << " values");
  std::vector<double> out;
  if (!mpi_) {
    out.assign(static_cast<std::size_t>(n_global) * nc, 0.0);
    for (std::size_t i = 0; i < global.size(); ++i)
      std::copy_n(values.data() + i * nc, nc, out.data() + static_cast<std::size_t>(global[i]) * nc);
    return out;
  }
  const MPI_Comm c = mpi_->comm.handle();
  const int n_ranks = size();
  const int mine = static_cast<int>(global.size());
  std::vector<int> counts(static_cast<std::size_t>(n_ranks)), offsets(static_cast<std::size_t>(n_ranks));
  mpi_check(MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, c), "MPI_Gather (counts)");
  int total = 0;
  for (int r = 0; r < n_ranks; ++r) {
    offsets[static_cast<std::size_t>(r)] = total;
    total += counts[static_cast<std::size_t>(r)];
  }
  std::vector<Index> keys(root() ? static_cast<std::size_t>(total) : 0);
  mpi_check(
      MPI_Gatherv(global.data(), mine, MPI_INT32_T, keys.data(), counts.data(), offsets.data(), MPI_INT32_T, 0, c),
      "MPI_Gatherv (global numbers)");
  for (int r = 0; r < n_ranks; ++r) {
    counts[static_cast<std::size_t>(r)] *= n_comp;
    offsets[static_cast<std::size_t>(r)] *= n_comp;
  }
  std::vector<double> all(root() ? static_cast<std::size_t>(total) * nc : 0);
  mpi_check(MPI_Gatherv(values.data(), mine * n_comp, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
                        0, c),
            "MPI_Gatherv (values)");
  if (!root()) return out;
  DEL_CHECK(total == n_global, "internal error: gathered " << total << " items for " << n_global << " positions");
  out.assign(static_cast<std::size_t>(n_global) * nc, 0.0);
  for (std::size_t i = 0; i < keys.size(); ++i)
    std::copy_n(all.data() + i * nc, nc, out.data() + static_cast<std::size_t>(keys[i]) * nc);
  return out;
}

void World::broadcast(std::string& text) const {
  if (!mpi_) return;
  const MPI_Comm c = mpi_->comm.handle();
  long n = static_cast<long>(text.size());
  mpi_check(MPI_Bcast(&n, 1, MPI_LONG, 0, c), "MPI_Bcast (length)");
  text.resize(static_cast<std::size_t>(n));
  mpi_check(MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, c), "MPI_Bcast (text)");
}

void World::barrier() const {
  if (mpi_) mpi_check(MPI_Barrier(mpi_->comm.handle()), "MPI_Barrier");
}

void World::abort(int code) const {
  if (mpi_) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

}  // namespace del::par
