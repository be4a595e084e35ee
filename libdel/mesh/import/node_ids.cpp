#include "libdel/mesh/import/node_ids.hpp"

#include <algorithm>

#include "libdel/core/error.hpp"

namespace del::meshimport {

NodeIdMap::NodeIdMap(const std::vector<long long>& ids, const std::string& source) : source_(source) {
  if (ids.empty()) return;
  const auto [lo, hi] = std::minmax_element(ids.begin(), ids.end());
  min_ = *lo;
  const long long span = *hi - *lo + 1;
  // A direct table when the ids are compact (the usual 1..n), a sorted list when sparse.
  if (span <= 4 * static_cast<long long>(ids.size()) + 1024) {
    dense_.assign(static_cast<std::size_t>(span), -1);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      int& r = dense_[static_cast<std::size_t>(ids[i] - min_)];
      DEL_REQUIRE(r < 0,
                  source << ": node id " << ids[i] << " appears twice (rows " << r + 1 << " and " << i + 1 << ")");
      r = static_cast<int>(i);
    }
  } else {
    sorted_.reserve(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) sorted_.emplace_back(ids[i], static_cast<int>(i));
    std::sort(sorted_.begin(), sorted_.end());
    for (std::size_t i = 1; i < sorted_.size(); ++i)
      DEL_REQUIRE(sorted_[i].first != sorted_[i - 1].first,
                  source << ": node id " << sorted_[i].first << " appears twice");
  }
}

int NodeIdMap::row(long long id, const char* what) const {
  if (!dense_.empty()) {
    const long long k = id - min_;
    if (k >= 0 && k < static_cast<long long>(dense_.size()) && dense_[static_cast<std::size_t>(k)] >= 0)
      return dense_[static_cast<std::size_t>(k)];
  } else {
    const auto it = std::lower_bound(sorted_.begin(), sorted_.end(), std::make_pair(id, -1));
    if (it != sorted_.end() && it->first == id) return it->second;
  }
  DEL_FAIL(bad_input, source_ << ": " << what << " names node " << id << ", which is not among the file's nodes");
}

}  // namespace del::meshimport
