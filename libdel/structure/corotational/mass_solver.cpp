#include "libdel/structure/corotational/mass_solver.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "libdel/core/error.hpp"

namespace del::corotational {

MassSolver::MassSolver(const structure::SparseMatrix& mass, const structure::DofMap& dofs) : dofs_(dofs) {
  DEL_REQUIRE(
      mass.rows() == dofs.n_full() && mass.cols() == dofs.n_full(),
      "mass matrix is " << mass.rows() << " x " << mass.cols() << ", the plate has " << dofs.n_full() << " freedoms");
  nodal_ = detect_nodal_structure(mass, dofs);
  if (!nodal_) {
    groups_.clear();
    free_offset_.clear();
    chol_.compute(structure::restrict(mass, dofs));
    DEL_CHECK(chol_.info() == Eigen::Success, "the plate's mass matrix is not positive definite");
  }
}

bool MassSolver::detect_nodal_structure(const structure::SparseMatrix& mass, const structure::DofMap& dofs) {
  if (mass.rows() % n_fields != 0) return false;
  const Index n_nodes = mass.rows() / n_fields;
  // Freedoms fixed node by node (all 5 or none).
  std::vector<Index> node_of, free_index(static_cast<std::size_t>(n_nodes), -1);
  for (Index i = 0; i < n_nodes; ++i) {
    const bool free0 = dofs.reduced(n_fields * i) >= 0;
    for (int c = 1; c < n_fields; ++c)
      if ((dofs.reduced(n_fields * i + c) >= 0) != free0) return false;
    if (free0) {
      free_index[static_cast<std::size_t>(i)] = static_cast<Index>(node_of.size());
      node_of.push_back(i);
    }
  }
  const Index n = static_cast<Index>(node_of.size());
  if (n == 0) return false;
  // Field blocks on the free nodes; any coupling between different fields breaks the structure.
  std::vector<std::vector<Eigen::Triplet<double>>> trip(n_fields);
  for (int k = 0; k < mass.outerSize(); ++k)
    for (structure::SparseMatrix::InnerIterator it(mass, k); it; ++it) {
      const Index ri = free_index[static_cast<std::size_t>(it.row() / n_fields)];
      const Index ci = free_index[static_cast<std::size_t>(it.col() / n_fields)];
      if (ri < 0 || ci < 0 || it.value() == 0) continue;
      const int field = static_cast<int>(it.row() % n_fields);
      if (field != static_cast<int>(it.col() % n_fields)) return false;
      trip[static_cast<std::size_t>(field)].emplace_back(static_cast<int>(ri), static_cast<int>(ci), it.value());
    }
  std::vector<structure::SparseMatrix> block(n_fields, structure::SparseMatrix(n, n));
  for (int c = 0; c < n_fields; ++c) block[static_cast<std::size_t>(c)].setFromTriplets(trip[c].begin(), trip[c].end());
  for (Index k = 0; k < n; ++k) free_offset_.push_back(n_fields * node_of[static_cast<std::size_t>(k)]);
  // Group the fields: block c joins the group of field c - 1 when it equals that group's
  // reference block up to the factor s (ratio of the first diagonal entries) to round-off (the
  // elements' factors are exact products, so 1e-12 of the block's size is generous); otherwise
  // it starts a group. Groups are runs of consecutive fields: u, v, w, beta_x, beta_y in one for
  // plate_mass, (u, v) and (w, beta_x, beta_y) with the selective in-plane term.
  std::vector<int> reference;  // field whose block each group factorises
  groups_.clear();
  for (int c = 0; c < n_fields; ++c) {
    const structure::SparseMatrix& bc = block[static_cast<std::size_t>(c)];
    if (!(bc.coeff(0, 0) > 0)) return false;
    double size = 0;
    for (int k = 0; k < bc.outerSize(); ++k)
      for (structure::SparseMatrix::InnerIterator it(bc, k); it; ++it) size = std::max(size, std::abs(it.value()));
    if (!groups_.empty()) {
      const structure::SparseMatrix& br = block[static_cast<std::size_t>(reference.back())];
      const double s = bc.coeff(0, 0) / br.coeff(0, 0);
      const structure::SparseMatrix diff = bc - s * br;
      double worst = 0;
      for (int k = 0; k < diff.outerSize(); ++k)
        for (structure::SparseMatrix::InnerIterator it(diff, k); it; ++it)
          worst = std::max(worst, std::abs(it.value()));
      if (worst <= 1e-12 * size) {
        ++groups_.back().count;
        groups_.back().inv_scale.push_back(1.0 / s);
        continue;
      }
    }
    reference.push_back(c);
    Group g;
    g.first = c;
    g.count = 1;
    g.inv_scale = {1.0};
    groups_.push_back(std::move(g));
  }
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    Group& gr = groups_[g];
    Eigen::SimplicialLDLT<structure::SparseMatrix> chol(block[static_cast<std::size_t>(reference[g])]);
    DEL_CHECK(chol.info() == Eigen::Success, "the plate's mass matrix is not positive definite");
    // P Mg P^T = L D L^T with (P x)(perm(k)) = x(k): free node k is unknown perm(k) of the factor.
    const auto& perm = chol.permutationP().indices();
    gr.offset.assign(static_cast<std::size_t>(n), 0);
    for (Index k = 0; k < n; ++k)
      gr.offset[static_cast<std::size_t>(perm(k))] = free_offset_[static_cast<std::size_t>(k)];
    const auto& l = chol.matrixL().nestedExpression();
    gr.col_start.assign(1, 0);
    for (int j = 0; j < l.outerSize(); ++j) {
      for (structure::SparseMatrix::InnerIterator it(l, j); it; ++it)
        if (it.row() > j) {
          gr.row_offset.push_back(gr.offset[static_cast<std::size_t>(it.row())]);
          gr.value.push_back(it.value());
        }
      gr.col_start.push_back(static_cast<int>(gr.value.size()));
    }
    // The same entries by rows for the forward sweep.
    std::vector<int> count(static_cast<std::size_t>(n) + 1, 0);
    for (int j = 0; j < l.outerSize(); ++j)
      for (structure::SparseMatrix::InnerIterator it(l, j); it; ++it)
        if (it.row() > j) ++count[static_cast<std::size_t>(it.row()) + 1];
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) count[i + 1] += count[i];
    gr.row_start = count;
    gr.col_offset.resize(gr.value.size());
    gr.row_value.resize(gr.value.size());
    for (int j = 0; j < l.outerSize(); ++j)
      for (structure::SparseMatrix::InnerIterator it(l, j); it; ++it)
        if (it.row() > j) {
          const auto e = static_cast<std::size_t>(count[static_cast<std::size_t>(it.row())]++);
          gr.col_offset[e] = gr.offset[static_cast<std::size_t>(j)];
          gr.row_value[e] = it.value() * chol.vectorD()(j);
        }
    gr.inv_d.resize(static_cast<std::size_t>(n));
    for (Index j = 0; j < n; ++j) gr.inv_d[static_cast<std::size_t>(j)] = 1.0 / chol.vectorD()(j);
    for (int c = 0; c < gr.count; ++c) field_inv_scale_[gr.first + c] = gr.inv_scale[static_cast<std::size_t>(c)];
  }
  return true;
}

namespace {

// Forward L z = b (by rows) with w = D^-1 z, backward L^T x = w (by columns of L), on the F
// consecutive fields from `first` of the node-major array y, in place. The forward sweep keeps
// w, so its row entries are L_ij D_j (z_j = D_j w_j). Both sweeps are in dot-product form, so an
// unknown's F values accumulate in registers; F is a template parameter so the per-entry loop
// over the fields is unrolled.
template <int F>
void group_solve(double* y, int first, std::size_t n, const Index* offset, const int* row_start,
                 const Index* col_offset, const double* row_value, const int* col_start, const Index* row_offset,
                 const double* value, const double* inv_d) {
  y += first;
  for (std::size_t i = 0; i < n; ++i) {
    double acc[F];
    for (int c = 0; c < F; ++c) acc[c] = y[offset[i] + c];
    for (int e = row_start[i]; e < row_start[i + 1]; ++e) {
      const double* wj = y + col_offset[e];
      for (int c = 0; c < F; ++c) acc[c] -= row_value[e] * wj[c];
    }
    for (int c = 0; c < F; ++c) y[offset[i] + c] = acc[c] * inv_d[i];
  }
  for (std::size_t jj = n; jj-- > 0;) {
    double acc[F];
    for (int c = 0; c < F; ++c) acc[c] = y[offset[jj] + c];
    for (int e = col_start[jj]; e < col_start[jj + 1]; ++e) {
      const double* xi = y + row_offset[e];
      for (int c = 0; c < F; ++c) acc[c] -= value[e] * xi[c];
    }
    for (int c = 0; c < F; ++c) y[offset[jj] + c] = acc[c];
  }
}

}  // namespace

void MassSolver::solve(const Eigen::VectorXd& f, Eigen::VectorXd& out) const {
  DEL_REQUIRE(f.size() == dofs_.n_full(), "force of " << f.size() << " freedoms, expected " << dofs_.n_full());
  if (!nodal_) {
    out = dofs_.expand(chol_.solve(dofs_.restrict(f)));
    return;
  }
  // The unknowns of factor position j are out[offset[j] + field]: P f is f itself in place. The
  // field factors 1/s_c are applied to f first (the solve is linear and acts on fields alike).
  out.setZero(f.size());
  double* y = out.data();
  for (const Index o : free_offset_)
    for (int c = 0; c < n_fields; ++c) y[o + c] = f(o + c) * field_inv_scale_[c];
  const std::size_t n = free_offset_.size();
  for (const Group& g : groups_) {
    const auto run = [&](auto solve) {
      solve(y, g.first, n, g.offset.data(), g.row_start.data(), g.col_offset.data(), g.row_value.data(),
            g.col_start.data(), g.row_offset.data(), g.value.data(), g.inv_d.data());
    };
    switch (g.count) {
      case 1:
        run(group_solve<1>);
        break;
      case 2:
        run(group_solve<2>);
        break;
      case 3:
        run(group_solve<3>);
        break;
      case 4:
        run(group_solve<4>);
        break;
      default:
        run(group_solve<5>);
        break;
    }
  }
}

}  // namespace del::corotational
