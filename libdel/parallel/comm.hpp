#pragma once
// The two communication interfaces every numerical kernel goes through (docs/architecture.md,
// "Parallel design"): a halo (ghost-node) exchange of nodal fields and global reductions.
// Kernels receive these objects as arguments and never call MPI themselves; only this folder
// may include <mpi.h>. Calls are per field and per stage, never inside node or edge loops, so
// the virtual dispatch costs nothing measurable.
#include <span>
#include <vector>

#include "libdel/core/arrays.hpp"

namespace del::par {

/// A nodal field laid out node by node: `n_comp` contiguous doubles per node, nodes numbered
/// owned first, ghosts appended (the exchange rewrites the ghost tail only).
struct NodalField {
  double* data = nullptr;
  int n_comp = 1;
  Index n_nodes = 0;
};

/// Refreshes the ghost copies of a nodal field from their owners. `begin` starts the transfer,
/// `end` completes it; work that needs only owned data may run in between.
class HaloExchange {
 public:
  virtual ~HaloExchange() = default;
  virtual void begin(NodalField field) = 0;
  virtual void end(NodalField field) = 0;
  /// begin + end, for call sites with nothing to overlap.
  void exchange(NodalField field) {
    begin(field);
    end(field);
  }
};

/// The serial loop of `Reduction::ordered_sum` over gathered items (keys distinct): items in
/// ascending key (sorted only when the keys are not ascending already). `order` is workspace.
void sum_in_key_order(std::span<const Index> key, std::span<const double> values, std::span<double> out,
                      std::vector<Index>& order);

/// Global reductions over all ranks; every rank gets the same result (bit-identical).
class Reduction {
 public:
  virtual ~Reduction() = default;
  [[nodiscard]] virtual double min(double local) const = 0;
  [[nodiscard]] virtual double max(double local) const = 0;
  /// In-place element-wise sum over ranks of `values`.
  virtual void sum(std::span<double> values) const = 0;
  [[nodiscard]] double sum(double local) const {
    sum(std::span<double>(&local, 1));
    return local;
  }
  /// A sum over items spread over the ranks, in one global order that does not depend on the
  /// rank count: this rank's items carry distinct global keys `key` and `out.size()` values
  /// each in `values` (item by item); every rank gets
  ///   out[c] = (((0 + v_0[c]) + v_1[c]) + ...) over all ranks' items in ascending key,
  /// the bits of the serial loop over the items in key order, on any number of ranks. (A sum of
  /// per-rank partial sums would depend on where the slab cuts fall.)
  virtual void ordered_sum(std::span<const Index> key, std::span<const double> values, std::span<double> out) const = 0;
  /// Every rank's items copied into one array on every rank: item i of this rank (`n_comp`
  /// values) goes to out[key[i] * n_comp ...]; entries no rank gave are left as they were. No
  /// arithmetic: the same bits everywhere (the wing's surface pressures for the replicated plate).
  virtual void gather_all(std::span<const Index> key, std::span<const double> values, int n_comp,
                          std::span<double> out) const = 0;
  [[nodiscard]] virtual int rank() const = 0;
  [[nodiscard]] virtual int n_ranks() const = 0;
};

/// The one-rank gather_all: each item copied to its key's place.
void place_items(std::span<const Index> key, std::span<const double> values, int n_comp, std::span<double> out);

/// One rank, no ghosts: the exchange has nothing to do and a reduction is the identity.
/// Needs no MPI, so serial tools and tests run without MPI_Init.
class SingleRank final : public HaloExchange, public Reduction {
 public:
  void begin(NodalField) override {}
  void end(NodalField) override {}
  [[nodiscard]] double min(double local) const override { return local; }
  [[nodiscard]] double max(double local) const override { return local; }
  void sum(std::span<double>) const override {}
  using Reduction::sum;
  void ordered_sum(std::span<const Index> key, std::span<const double> values, std::span<double> out) const override;
  void gather_all(std::span<const Index> key, std::span<const double> values, int n_comp,
                  std::span<double> out) const override {
    place_items(key, values, n_comp, out);
  }
  [[nodiscard]] int rank() const override { return 0; }
  [[nodiscard]] int n_ranks() const override { return 1; }
};

}  // namespace del::par
