#pragma once
// File node ids (Gmsh tags, possibly sparse) -> 0-based rows, for the readers.
#include <string>
#include <vector>

namespace del::meshimport {

class NodeIdMap {
 public:
  /// `ids[i]` is the file id of row i; duplicate ids are refused (exit 3).
  NodeIdMap(const std::vector<long long>& ids, const std::string& source);
  /// Row of file id `id`; exit 3 naming `what` when the file has no such node.
  [[nodiscard]] int row(long long id, const char* what) const;

 private:
  std::string source_;
  long long min_ = 0;
  std::vector<int> dense_;                         ///< id - min_ -> row (-1 none), when ids are compact
  std::vector<std::pair<long long, int>> sorted_;  ///< otherwise (id, row) sorted
};

}  // namespace del::meshimport
