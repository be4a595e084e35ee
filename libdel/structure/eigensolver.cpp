#include "libdel/structure/eigensolver.hpp"

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

#include "libdel/core/error.hpp"

// LAPACK (Fortran calling convention, 32-bit integers, hidden string lengths at the end).
extern "C" {
void dsygvx_(const int* itype, const char* jobz, const char* range, const char* uplo, const int* n, double* a,
             const int* lda, double* b, const int* ldb, const double* vl, const double* vu, const int* il,
             const int* iu, const double* abstol, int* m, double* w, double* z, const int* ldz, double* work,
             const int* lwork, int* iwork, int* ifail, int* info, std::size_t jobz_len, std::size_t range_len,
             std::size_t uplo_len);
double dlamch_(const char* cmach, std::size_t cmach_len);
}

namespace del::structure {
namespace {

// Lowest `count` pairs of a dense pencil (column-major, lower triangles used; both overwritten).
EigenPairs dense_lowest(Eigen::MatrixXd a, Eigen::MatrixXd b, int count) {
  const int n = static_cast<int>(a.rows());
  const int itype = 1, il = 1, iu = count;
  const double vl = 0, vu = 0;
  const double abstol = 2 * dlamch_("S", 1);  // most accurate eigenvalues (LAPACK's advice)
  int found = 0, info = 0, lwork = -1;
  Eigen::VectorXd w(n);
  Eigen::MatrixXd z(n, count);
  std::vector<int> iwork(5 * static_cast<std::size_t>(n)), ifail(n);
  double query = 0;
  dsygvx_(&itype, "V", "I", "L", &n, a.data(), &n, b.data(), &n, &vl, &vu, &il, &iu, &abstol, &found, w.data(),
          z.data(), &n, &query, &lwork, iwork.data(), ifail.data(), &info, 1, 1, 1);
  DEL_CHECK(info == 0, "dsygvx workspace query failed (info " << info << ")");
  lwork = std::max(static_cast<int>(query), 8 * n);
  std::vector<double> work(lwork);
  dsygvx_(&itype, "V", "I", "L", &n, a.data(), &n, b.data(), &n, &vl, &vu, &il, &iu, &abstol, &found, w.data(),
          z.data(), &n, work.data(), &lwork, iwork.data(), ifail.data(), &info, 1, 1, 1);
  DEL_CHECK(!(info > n), "mass matrix is not positive definite (leading minor "
                             << info - n << " of " << n << "): a node without mass, or a degenerate element");
  DEL_CHECK(info == 0, "dsygvx: " << info << " eigenvectors did not converge");
  DEL_CHECK(found == count, "dsygvx returned " << found << " eigenpairs, asked for " << count);
  return {w.head(count), z};
}

// Connected components of the graph of the nonzeros of K and M (union-find).
std::vector<std::vector<int>> blocks(const SparseMatrix& k, const SparseMatrix& m) {
  const int n = static_cast<int>(k.rows());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const SparseMatrix* s : {&k, &m})
    for (int c = 0; c < s->outerSize(); ++c)
      for (SparseMatrix::InnerIterator it(*s, c); it; ++it) {
        if (it.value() == 0.0) continue;
        const int a = root(static_cast<int>(it.row())), b = root(c);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
  std::vector<std::vector<int>> out;
  std::vector<int> index(n, -1);
  for (int i = 0; i < n; ++i) {
    const int r = root(i);
    if (index[r] < 0) {
      index[r] = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[index[r]].push_back(i);
  }
  return out;
}

Eigen::MatrixXd dense_block(const SparseMatrix& s, const std::vector<int>& rows, const std::vector<int>& local) {
  const int nb = static_cast<int>(rows.size());
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(nb, nb);
  for (int j = 0; j < nb; ++j)
    for (SparseMatrix::InnerIterator it(s, rows[j]); it; ++it)
      if (it.value() != 0.0) d(local[it.row()], j) = it.value();  // stored zeros may cross blocks
  return d;
}

}  // namespace

EigenPairs lowest_eigenpairs(const SparseMatrix& K, const SparseMatrix& M, int count) {
  const int n = static_cast<int>(K.rows());
  DEL_CHECK(K.cols() == n && M.rows() == n && M.cols() == n,
            "eigenproblem of K " << K.rows() << " x " << K.cols() << " and M " << M.rows() << " x " << M.cols());
  DEL_CHECK(count >= 1, "asked for " << count << " eigenpairs");
  count = std::min(count, n);

  struct Pair {
    double value;
    int block, column;
  };
  const auto parts = blocks(K, M);
  std::vector<EigenPairs> solved;
  std::vector<Pair> pairs;
  std::vector<int> local(n, -1);
  for (const auto& rows : parts) {
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) local[rows[i]] = i;
    const int want = std::min(count, static_cast<int>(rows.size()));
    solved.push_back(dense_lowest(dense_block(K, rows, local), dense_block(M, rows, local), want));
    for (int c = 0; c < want; ++c) pairs.push_back({solved.back().values(c), static_cast<int>(solved.size()) - 1, c});
  }
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.value < b.value; });

  EigenPairs out{Eigen::VectorXd(count), Eigen::MatrixXd::Zero(n, count)};
  for (int c = 0; c < count; ++c) {
    const Pair& p = pairs[c];
    out.values(c) = p.value;
    const auto& rows = parts[p.block];
    for (int i = 0; i < static_cast<int>(rows.size()); ++i)
      out.vectors(rows[i], c) = solved[p.block].vectors(i, p.column);
  }
  return out;
}

}  // namespace del::structure
