// MpiReduction under mpiexec: min and max equal the closed-form extremes of the rank values,
// the sum equals the rank-order sum computed here from the same closed form (so the order is
// the documented one, 0, 1, ..., N-1), and every result is bit-identical on every rank
// (checked through the reduction itself: min over ranks == max over ranks of the result).
// Also the RAII contracts of MpiSession (nested sessions) and MpiComm (moves).
#include <cmath>
#include <cstring>
#include <limits>

#include "libdel/parallel/mpi_context.hpp"
#include "libdel/parallel/mpi_reduction.hpp"
#include "tests/support/mpi_test.hpp"

using namespace del;

namespace {

/// Rank r's contribution to element i: magnitudes spread over 16 decades, so that the sum's
/// rounding depends on its order (a sum in another order would differ in the last bits).
double value(int r, std::size_t i) {
  const double sign = ((r + static_cast<int>(i)) % 2 == 0) ? 1.0 : -1.0;
  return sign * std::pow(10.0, static_cast<double>((3 * r + static_cast<int>(i)) % 17)) / 3.0 + 0.1 * r;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

void del::test::run_mpi_test(const del::test::MpiTest& t) {
  par::MpiSession& session = t.session;
  par::MpiComm& comm = t.comm;
  par::MpiReduction& reduce = t.reduce;
  test::MpiCheck& check = t.check;
  const int n = comm.size(), me = comm.rank();
  check.note("ranks: " + std::to_string(n));
  check(reduce.rank() == me && reduce.n_ranks() == n, "rank and rank count");
  // RAII contracts: the outer session initialised MPI; a nested one finds it initialised and
  // will not finalise it; a moved communicator keeps working and the moved-from one is empty.
  check(session.owns_mpi(), "the first session initialises MPI");
  {
    par::MpiSession nested;
    check(!nested.owns_mpi(), "a nested session leaves MPI alone");
  }
  {
    par::MpiComm a;
    par::MpiComm b(std::move(a));
    check(a.handle() == MPI_COMM_NULL && b.rank() == me && b.size() == n, "a moved communicator");
    par::MpiReduction rb(b);
    check(rb.sum(1.0) == n, "a reduction on the moved communicator");
    a = std::move(b);
    check(b.handle() == MPI_COMM_NULL && par::MpiReduction(a).max(me) == n - 1, "move assignment");
  }

  // min / max: rank r contributes 2.5 - r^2 / 7.
  const double mine = 2.5 - me * me / 7.0;
  const double lo = reduce.min(mine), hi = reduce.max(mine);
  check(same_bits(lo, 2.5 - (n - 1) * (n - 1) / 7.0), "min is the last rank's value");
  check(same_bits(hi, 2.5), "max is rank 0's value");
  check(same_bits(reduce.min(lo), reduce.max(lo)) && same_bits(reduce.min(hi), reduce.max(hi)),
        "min/max identical on all ranks");
  check(reduce.min(std::numeric_limits<double>::infinity()) == std::numeric_limits<double>::infinity(), "min of +inf");

  // Element-wise sum of 9 values per rank, expected in rank order.
  const std::size_t m = 9;
  std::vector<double> v(m);
  for (std::size_t i = 0; i < m; ++i) v[i] = value(me, i);
  reduce.sum(std::span<double>(v));
  int wrong = 0, differ = 0;
  for (std::size_t i = 0; i < m; ++i) {
    double expected = value(0, i);
    for (int r = 1; r < n; ++r) expected += value(r, i);
    wrong += same_bits(v[i], expected) ? 0 : 1;
    differ += same_bits(reduce.min(v[i]), reduce.max(v[i])) ? 0 : 1;
  }
  check(wrong == 0, "element-wise sum equals the rank-order sum (" + std::to_string(wrong) + " of 9 differ)");
  check(differ == 0, "element-wise sum identical on all ranks");

  // Cancellation: order matters, so the rank-order result is pinned exactly.
  // Rank 0: 1e16, rank 1: 1, rank 2: -1e16, others 0: ((1e16 + 1) - 1e16) = 0 in doubles (1e16 + 1
  // rounds to 1e16), whereas (1e16 - 1e16) + 1 would be 1.
  if (n >= 3) {
    const double c = me == 0 ? 1e16 : me == 1 ? 1.0 : me == 2 ? -1e16 : 0.0;
    check(reduce.sum(c) == 0.0, "cancellation follows rank order 0, 1, 2");
  }
  // Scalar sum of the rank numbers is exact: n(n-1)/2.
  check(reduce.sum(static_cast<double>(me)) == n * (n - 1) / 2.0, "sum of rank numbers");
  // A wider second sum reuses (grows) the gather space.
  std::vector<double> w(40, 1.0);
  reduce.sum(std::span<double>(w));
  check(w.front() == n && w.back() == n, "40-wide sum after a 9-wide one");
}
