#include "libdel/parallel/mpi_halo.hpp"

#include <string>

#include "libdel/core/error.hpp"

namespace del::par {
namespace {

// One tag for every halo message: a begin/end pair completes before the next begins and MPI
// keeps messages between two ranks on one communicator in order, so messages cannot cross.
constexpr int halo_tag = 7101;

void check_list(const std::vector<Index>& ptr, const std::vector<Index>& list, std::size_t n_neighbours, Index lo,
                Index hi, const char* what) {
  DEL_REQUIRE(ptr.size() == n_neighbours + 1 && ptr.front() == 0 && ptr.back() == static_cast<Index>(list.size()),
              "MpiHalo: " << what << "_ptr has " << ptr.size() << " entries for " << n_neighbours << " neighbours");
  for (std::size_t q = 0; q + 1 < ptr.size(); ++q)
    DEL_REQUIRE(ptr[q] <= ptr[q + 1], "MpiHalo: " << what << "_ptr decreases at neighbour " << q);
  for (Index i : list)
    DEL_REQUIRE(i >= lo && i < hi,
                "MpiHalo: " << what << " names local node " << i << ", outside [" << lo << ", " << hi << ")");
}

// Collective: throws on every rank (exit 3) when `problem` is set on any rank.
void agree(const MpiComm& comm, const std::string& problem) {
  int bad = problem.empty() ? 0 : 1, any = 0;
  mpi_check(MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, comm.handle()), "MPI_Allreduce (halo check)");
  if (!any) return;
  DEL_REQUIRE(!bad, problem << " (partition made for another mesh or rank count? rerun `partition`)");
  DEL_FAIL(bad_input, "MpiHalo: another rank refused its partition (see its message)");
}

}  // namespace

MpiHalo::MpiHalo(const MpiComm& comm, const RankPart& part, int max_comp)
    : comm_(comm.handle()),
      n_owned_(part.n_owned()),
      n_local_(part.n_local()),
      max_comp_(max_comp),
      neighbours_(part.neighbours),
      send_ptr_(part.send_ptr),
      send_(part.send),
      recv_ptr_(part.recv_ptr),
      recv_(part.recv) {
  DEL_REQUIRE(max_comp >= 1, "MpiHalo: max_comp must be at least 1, got " << max_comp);
  // A part with no neighbours may carry empty pointer arrays.
  if (neighbours_.empty()) {
    if (send_ptr_.empty()) send_ptr_ = {0};
    if (recv_ptr_.empty()) recv_ptr_ = {0};
  }
  // The checks are collective: a rank that refuses its part must not leave the others waiting
  // in a collective call, so every rank learns whether any rank refused and all throw.
  std::string problem;
  try {
    check_list(send_ptr_, send_, neighbours_.size(), 0, n_owned_, "send");
    check_list(recv_ptr_, recv_, neighbours_.size(), n_owned_, n_local_, "recv");
    for (int q : neighbours_)
      DEL_REQUIRE(q >= 0 && q < comm.size() && q != comm.rank(),
                  "MpiHalo: neighbour rank " << q << " on rank " << comm.rank() << " of " << comm.size());
  } catch (const Error& e) {
    problem = e.what();
  }
  agree(comm, problem);
  // Every list must match its partner's length: what q sends to r is what r receives from q.
  std::vector<int> send_count(static_cast<std::size_t>(comm.size()), 0), expect(send_count.size(), 0);
  for (std::size_t q = 0; q < neighbours_.size(); ++q)
    send_count[static_cast<std::size_t>(neighbours_[q])] = static_cast<int>(send_ptr_[q + 1] - send_ptr_[q]);
  mpi_check(MPI_Alltoall(send_count.data(), 1, MPI_INT, expect.data(), 1, MPI_INT, comm_),
            "MPI_Alltoall (halo counts)");
  std::vector<int> recv_count(send_count.size(), 0);
  for (std::size_t q = 0; q < neighbours_.size(); ++q)
    recv_count[static_cast<std::size_t>(neighbours_[q])] = static_cast<int>(recv_ptr_[q + 1] - recv_ptr_[q]);
  for (std::size_t q = 0; q < recv_count.size() && problem.empty(); ++q)
    if (recv_count[q] != expect[q])
      problem = "MpiHalo: rank " + std::to_string(comm.rank()) + " expects " + std::to_string(recv_count[q]) +
                " ghosts from rank " + std::to_string(q) + ", which sends " + std::to_string(expect[q]);
  agree(comm, problem);
  send_buf_.resize(send_.size() * static_cast<std::size_t>(max_comp_));
  recv_buf_.resize(recv_.size() * static_cast<std::size_t>(max_comp_));
  requests_.assign(2 * neighbours_.size(), MPI_REQUEST_NULL);
}

MpiHalo::~MpiHalo() {
  // A transfer still in flight (an exception between begin and end) must complete before the
  // buffers go away.
  if (active_) MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
}

void MpiHalo::begin(NodalField f) {
  DEL_REQUIRE(!active_, "MpiHalo: begin called twice without end");
  DEL_REQUIRE(f.n_comp >= 1 && f.n_comp <= max_comp_,
              "MpiHalo: field of " << f.n_comp << " components, the exchange was built for at most " << max_comp_);
  DEL_REQUIRE(f.n_nodes == n_local_, "MpiHalo: field of " << f.n_nodes << " nodes, the rank holds " << n_local_);
  const auto nc = static_cast<std::size_t>(f.n_comp);
  const auto m = neighbours_.size();
  for (std::size_t q = 0; q < m; ++q) {
    const auto lo = static_cast<std::size_t>(recv_ptr_[q]), hi = static_cast<std::size_t>(recv_ptr_[q + 1]);
    mpi_check(MPI_Irecv(recv_buf_.data() + lo * nc, static_cast<int>((hi - lo) * nc), MPI_DOUBLE, neighbours_[q],
                        halo_tag, comm_, &requests_[q]),
              "MPI_Irecv (halo)");
  }
  for (std::size_t q = 0; q < m; ++q) {
    const auto lo = static_cast<std::size_t>(send_ptr_[q]), hi = static_cast<std::size_t>(send_ptr_[q + 1]);
    double* out = send_buf_.data() + lo * nc;
    for (std::size_t k = lo; k < hi; ++k, out += nc) {
      const double* node = f.data + static_cast<std::size_t>(send_[k]) * nc;
      for (std::size_t c = 0; c < nc; ++c) out[c] = node[c];
    }
    mpi_check(MPI_Isend(send_buf_.data() + lo * nc, static_cast<int>((hi - lo) * nc), MPI_DOUBLE, neighbours_[q],
                        halo_tag, comm_, &requests_[m + q]),
              "MPI_Isend (halo)");
  }
  in_flight_ = f;
  active_ = true;
}

void MpiHalo::end(NodalField f) {
  DEL_REQUIRE(active_, "MpiHalo: end called without begin");
  DEL_REQUIRE(f.data == in_flight_.data && f.n_comp == in_flight_.n_comp,
              "MpiHalo: end called with another field than its begin");
  active_ = false;
  mpi_check(MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE),
            "MPI_Waitall (halo)");
  const auto nc = static_cast<std::size_t>(f.n_comp);
  const double* in = recv_buf_.data();
  for (std::size_t k = 0; k < recv_.size(); ++k, in += nc) {
    double* node = f.data + static_cast<std::size_t>(recv_[k]) * nc;
    for (std::size_t c = 0; c < nc; ++c) node[c] = in[c];
  }
}

}  // namespace del::par
