#pragma once
// Global reductions over an MPI communicator, identical (bit for bit) on every rank.
// min and max are exact whatever the order, so MPI_Allreduce is used as is. A floating-point
// sum depends on its order and MPI_Allreduce promises no order (nor the same one on every rank),
// so `sum` gathers every rank's partial values (MPI_Allgather) and adds them on every rank in
// rank order 0, 1, ..., N-1: every rank performs the same additions on the same operands and
// gets the same bits, and a rerun on the same rank count gets them again.
#include <span>
#include <vector>

#include "libdel/parallel/comm.hpp"
#include "libdel/parallel/mpi_context.hpp"

namespace del::par {

class MpiReduction final : public Reduction {
 public:
  /// `comm` must outlive the reduction. Collective calls: every rank must call each reduction,
  /// in the same order, with the same `values.size()`.
  explicit MpiReduction(const MpiComm& comm) : comm_(comm.handle()), rank_(comm.rank()), n_ranks_(comm.size()) {}

  [[nodiscard]] double min(double local) const override;
  [[nodiscard]] double max(double local) const override;
  /// values[i] <- sum over ranks r = 0..N-1, in that order, of rank r's values[i].
  void sum(std::span<double> values) const override;
  using Reduction::sum;
  /// Every rank's keys and values gathered (MPI_Allgatherv) and summed in key order on every rank.
  void ordered_sum(std::span<const Index> key, std::span<const double> values, std::span<double> out) const override;
  /// Keys and values gathered from every rank (MPI_Allgatherv), then placed.
  void gather_all(std::span<const Index> key, std::span<const double> values, int n_comp,
                  std::span<double> out) const override;
  [[nodiscard]] int rank() const override { return rank_; }
  [[nodiscard]] int n_ranks() const override { return n_ranks_; }

 private:
  /// Every rank's keys into keys_ and values into gathered_, in rank order.
  void gather_items(std::span<const Index> key, std::span<const double> values, int n_comp) const;
  MPI_Comm comm_;
  int rank_, n_ranks_;
  /// Gather space, grown to the widest sum seen (the reduction calls are logically const).
  mutable std::vector<double> gathered_;
  mutable std::vector<Index> keys_, order_;
  mutable std::vector<double> scatter_;
  mutable std::vector<int> counts_, offsets_;
};

}  // namespace del::par
