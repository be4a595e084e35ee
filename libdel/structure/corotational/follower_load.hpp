#pragma once
// The aerodynamic load on the plate (docs/method.md section 5): a pressure difference
// dp = p_lower - p_upper given at the 13 points of Dunavant's degree-7 rule of every plate
// triangle acts along the triangle's *current* normal (a follower load) on its current area and is
// distributed to the corners by the linear shape functions L_i:
//     f_i = sum_k w_k L_i(k) dp_k  (R21 x R31)/2        (R21 x R31 = 2 A_current e_z')
// Only the translational freedoms receive force (the pressure acts on the mid-surface). Because
// the L_i sum to 1 and interpolate positions linearly, the nodal forces carry exactly the total
// force sum_k w_k A dp_k e_z' and its moment sum_k w_k A dp_k x_k x e_z' about any point.
//
// The rule (area coordinates, weights as fractions of the area) is passed in: wing.h5 stores it in
// /coupling/rule_area_coords and /coupling/rule_weights, libdel/coupling has it as dunavant13().
#include <Eigen/Core>

#include "libdel/structure/corotational/plate_model.hpp"

namespace del::corotational {

inline constexpr int n_load_points = 13;

class FollowerPressure {
 public:
  /// `area_coords` 13 x 3 (rows sum to 1), `weights` 13 (sum 1).
  FollowerPressure(const structure::PlateMesh& mesh, const Eigen::Matrix<double, n_load_points, 3>& area_coords,
                   const Eigen::Matrix<double, n_load_points, 1>& weights);

  /// Nodal forces (all 5n freedoms, rotations 0) of the pressure differences `dp`
  /// (n_tris x 13, row-major: point k of triangle t at 13 t + k; Pa) at displacement q.
  void nodal_forces(const Eigen::VectorXd& q, const Eigen::VectorXd& dp, Eigen::VectorXd& f) const;
  /// Planform (reference) position of point k of triangle t.
  [[nodiscard]] Eigen::Vector3d reference_point(Index t, int k) const;

 private:
  const structure::PlateMesh& mesh_;
  Eigen::Matrix<double, n_load_points, 3> L_;
  Eigen::Matrix<double, n_load_points, 1> w_;
};

}  // namespace del::corotational
