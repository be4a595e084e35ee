#include "libdel/parallel/mpi_reduction.hpp"

#include <algorithm>
#include <cstdint>

#include "libdel/core/error.hpp"

namespace del::par {

double MpiReduction::min(double local) const {
  double out = 0.0;
  mpi_check(MPI_Allreduce(&local, &out, 1, MPI_DOUBLE, MPI_MIN, comm_), "MPI_Allreduce (min)");
  return out;
}

double MpiReduction::max(double local) const {
  double out = 0.0;
  mpi_check(MPI_Allreduce(&local, &out, 1, MPI_DOUBLE, MPI_MAX, comm_), "MPI_Allreduce (max)");
  return out;
}

void MpiReduction::sum(std::span<double> values) const {
  const std::size_t n = values.size();
  if (n == 0) return;
  const std::size_t need = n * static_cast<std::size_t>(n_ranks_);
  if (gathered_.size() < need) gathered_.resize(need);
  mpi_check(MPI_Allgather(values.data(), static_cast<int>(n), MPI_DOUBLE, gathered_.data(), static_cast<int>(n),
                          MPI_DOUBLE, comm_),
            "MPI_Allgather (sum)");
  // Rank 0's value first, then each next rank's added in turn: the same on every rank.
  for (std::size_t i = 0; i < n; ++i) {
    double s = gathered_[i];
    for (std::size_t r = 1; r < static_cast<std::size_t>(n_ranks_); ++r) s += gathered_[r * n + i];
    values[i] = s;
  }
}

void MpiReduction::gather_all(std::span<const Index> key, std::span<const double> values, int n_comp,
                              std::span<double> out) const {
  gather_items(key, values, n_comp);
  place_items(keys_, gathered_, n_comp, out);
}

void MpiReduction::gather_items(std::span<const Index> key, std::span<const double> values, int n_comp) const {
  DEL_CHECK(values.size() == key.size() * static_cast<std::size_t>(n_comp),
            "internal error: gather of " << key.size() << " items with " << values.size() << " values");
  const auto n_ranks = static_cast<std::size_t>(n_ranks_);
  counts_.resize(n_ranks);
  offsets_.resize(n_ranks);
  int mine = static_cast<int>(key.size());
  mpi_check(MPI_Allgather(&mine, 1, MPI_INT, counts_.data(), 1, MPI_INT, comm_), "MPI_Allgather (ordered sum counts)");
  int total = 0;
  for (std::size_t r = 0; r < n_ranks; ++r) {
    offsets_[r] = total;
    total += counts_[r];
  }
  keys_.resize(static_cast<std::size_t>(total));
  static_assert(sizeof(Index) == sizeof(std::int32_t));
  mpi_check(
      MPI_Allgatherv(key.data(), mine, MPI_INT32_T, keys_.data(), counts_.data(), offsets_.data(), MPI_INT32_T, comm_),
      "MPI_Allgatherv (ordered sum keys)");
  for (std::size_t r = 0; r < n_ranks; ++r) {
    counts_[r] *= n_comp;
    offsets_[r] *= n_comp;
  }
  gathered_.resize(static_cast<std::size_t>(total) * static_cast<std::size_t>(n_comp));
  mpi_check(MPI_Allgatherv(values.data(), mine * n_comp, MPI_DOUBLE, gathered_.data(), counts_.data(), offsets_.data(),
                           MPI_DOUBLE, comm_),
            "MPI_Allgatherv (ordered sum values)");
}

void MpiReduction::ordered_sum(std::span<const Index> key, std::span<const double> values,
                               std::span<double> out) const {
  gather_items(key, values, static_cast<int>(out.size()));
  const auto total = static_cast<Index>(keys_.size());
  // Dense keys 0..total-1 (nodes): scatter into key order, no sort.
  bool dense = true;
  for (const Index k : keys_) dense = dense && k >= 0 && k < total;
  if (dense && total > 0) {
    std::vector<double>& v = scatter_;
    v.resize(gathered_.size());
    for (std::size_t i = 0; i < keys_.size(); ++i)
      std::copy_n(gathered_.data() + i * out.size(), out.size(),
                  v.data() + static_cast<std::size_t>(keys_[i]) * out.size());
    std::fill(out.begin(), out.end(), 0.0);
    for (std::size_t i = 0; i < keys_.size(); ++i)
      for (std::size_t c = 0; c < out.size(); ++c) out[c] += v[i * out.size() + c];
    return;
  }
  sum_in_key_order(keys_, gathered_, out, order_);
}

}  // namespace del::par
