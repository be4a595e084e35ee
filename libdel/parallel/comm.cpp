// The serial ordered sum, shared by the one-rank and the MPI reductions.
#include "libdel/parallel/comm.hpp"

#include <algorithm>
#include <numeric>

#include "libdel/core/error.hpp"

namespace del::par {

void sum_in_key_order(std::span<const Index> key, std::span<const double> values, std::span<double> out,
                      std::vector<Index>& order) {
  const std::size_t n_comp = out.size();
  DEL_CHECK(values.size() == key.size() * n_comp, "internal error: ordered sum of " << key.size() << " items with "
                                                                                    << values.size() << " values for "
                                                                                    << n_comp << " components");
  std::fill(out.begin(), out.end(), 0.0);
  auto add = [&](std::size_t item) {
    const double* v = values.data() + item * n_comp;
    for (std::size_t c = 0; c < n_comp; ++c) out[c] += v[c];
  };
  if (std::is_sorted(key.begin(), key.end())) {
    for (std::size_t i = 0; i < key.size(); ++i) add(i);
    return;
  }
  order.resize(key.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](Index a, Index b) { return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)]; });
  for (const Index i : order) add(static_cast<std::size_t>(i));
}

void place_items(std::span<const Index> key, std::span<const double> values, int n_comp, std::span<double> out) {
  const auto nc = static_cast<std::size_t>(n_comp);
  DEL_CHECK(values.size() == key.size() * nc,
            "internal error: gather of " << key.size() << " items with " << values.size() << " values");
  for (std::size_t i = 0; i < key.size(); ++i) {
    const auto at = static_cast<std::size_t>(key[i]) * nc;
    DEL_CHECK(key[i] >= 0 && at + nc <= out.size(), "internal error: gather key " << key[i] << " out of range");
    std::copy_n(values.data() + i * nc, nc, out.data() + at);
  }
}

void SingleRank::ordered_sum(std::span<const Index> key, std::span<const double> values, std::span<double> out) const {
  std::vector<Index> order;
  sum_in_key_order(key, values, out, order);
}

}  // namespace del::par
