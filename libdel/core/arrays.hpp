#pragma once
// Array types for mesh and state data: contiguous, row-major, so that `.data()` is the n x k
// layout of the HDF5 files (docs/architecture.md "File contract") and rows are cache-friendly.
#include <Eigen/Core>
#include <cstdint>

namespace del {

using Index = std::int32_t;  ///< node/element index in files and connectivity (0-based)

template <int K>
using Rows = Eigen::Matrix<double, Eigen::Dynamic, K, K == 1 ? Eigen::ColMajor : Eigen::RowMajor>;
template <int K>
using IndexRows = Eigen::Matrix<Index, Eigen::Dynamic, K, K == 1 ? Eigen::ColMajor : Eigen::RowMajor>;

using Points2 = Rows<2>;    ///< n x 2 coordinates
using Points3 = Rows<3>;    ///< n x 3 coordinates
using Tris = IndexRows<3>;  ///< n x 3 triangle connectivity
using Tets = IndexRows<4>;  ///< n x 4 tetrahedron connectivity

}  // namespace del
