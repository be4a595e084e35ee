#pragma once
// M^-1 f for the explicit time loop (five solves a step), using the structure of the plate's
// consistent mass.
//
// plate_mass (libdel/structure/element.hpp) is M = Ms (x) diag(s_u, s_v, s_w, s_bx, s_by): one
// scalar node-by-node matrix Ms (integral of L_i L_j, linear shape functions) times a per-field
// factor (rho h, rho h, rho h, rho h^3/12, rho h^3/12, and the remedy's scaling, mass.hpp). With
// the selective in-plane term of mass.hpp the u, v block is another node matrix Mp. So the fields
// fall into groups sharing one node matrix up to a factor, and M^-1 f = (Ms^-1 F_g) diag(1/s) per
// group, F_g the columns of the group's fields in the n x 5 node-major array of f: one sparse
// LDLT per group, 5x smaller than the full one, each index of the factor read once for all the
// group's fields, on the node-major layout of the state itself (no restrict/expand copies).
// A mass that couples different fields (or freedoms fixed field by field) falls back to the LDLT
// of the restricted matrix.
#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <vector>

#include "libdel/structure/assembly.hpp"

namespace del::corotational {

class MassSolver {
 public:
  /// `mass` over all freedoms (5 per node, node-major); `dofs` the free ones.
  MassSolver(const structure::SparseMatrix& mass, const structure::DofMap& dofs);

  /// out = M^-1 f on the free freedoms, 0 on the fixed ones (f and out over all freedoms; out is
  /// resized; may not alias f).
  void solve(const Eigen::VectorXd& f, Eigen::VectorXd& out) const;
  /// True when the node-matrix path is used (the structure above was found).
  [[nodiscard]] bool nodal() const { return nodal_; }
  /// Number of node matrices factorised on that path (1 for plate_mass, 2 with the selective
  /// in-plane term; 0 on the general path).
  [[nodiscard]] int node_matrices() const { return static_cast<int>(groups_.size()); }

 private:
  bool detect_nodal_structure(const structure::SparseMatrix& mass, const structure::DofMap& dofs);

  static constexpr int n_fields = 5;
  structure::DofMap dofs_;
  bool nodal_ = false;
  std::vector<Index> free_offset_;  // 5 x the global node of every free node
  // One group of fields sharing a node matrix: its factor P Mg P^T = L D L^T, L strictly lower
  // and column-major (col_start, value). The unknowns live in the output vector itself: factor
  // position j is at offset[j] (5 x its global node), row_offset holds each entry's row offset,
  // so the solves need no permutation pass. The group's fields are first .. first + count - 1,
  // field first + c with the factor inv_scale[c] = 1/s.
  struct Group {
    int first = 0, count = 0;
    std::vector<double> inv_scale;
    std::vector<Index> offset, row_offset;
    std::vector<int> col_start;
    std::vector<double> value, inv_d;
    std::vector<int> row_start;  // the same entries by rows (row_start, col_offset, row_value = L_ij D_j)
    std::vector<Index> col_offset;
    std::vector<double> row_value;
  };
  std::vector<Group> groups_;
  double field_inv_scale_[n_fields] = {1, 1, 1, 1, 1};  // 1/s of each field, from its group
  // General path.
  Eigen::SimplicialLDLT<structure::SparseMatrix> chol_;
};

}  // namespace del::corotational
