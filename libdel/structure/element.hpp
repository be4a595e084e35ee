#pragma once
// Element kernels of the plate triangle (docs/method.md section 4): free functions on small fixed-size
// Eigen types that know nothing of global numbering. Inputs are the corner coordinates in the
// element's own plane (one corner per row, counter-clockwise); outputs are in the element frame.
//
// - Membrane: the constant-strain triangle (CST), u and v linear, no drilling freedom.
//     element order q_m = (u1, v1, u2, v2, u3, v3),  eps_a = (u,x, v,y, u,y + v,x) = B_m q_m
// - Bending and transverse shear: the Discrete Shear Triangle (DST) of
//     J.-L. Batoz and P. Lardeur, "A discrete shear triangular nine d.o.f. element for the
//     analysis of thick to very thin plates", Int. J. Numer. Methods Eng. 28 (1989) 533-560;
//     also J.-L. Batoz and G. Dhatt, Modelisation des structures par elements finis, vol. 2
//     (Hermes, 1990), the DST section.
//   element order q_b = (w1, bx1, by1, w2, bx2, by2, w3, bx3, by3) with bx, by the beta_x,
//   beta_y of plate.hpp. beta is quadratic: linear corner part plus, on each side k (corners
//   i -> j, unit tangent (C_k, S_k), length L_k), a bubble 4 L_i L_j (C_k, S_k) dbeta_k carrying
//   the mid-side correction dbeta_k of the tangential rotation. The three dbeta_k are eliminated
//   by the discrete shear constraints
//     integral over side k of (w,s + beta_s) ds = L_k gamma_s,k,
//   with the (constant) shear strain taken from moment equilibrium, gamma = D_s^-1 T,
//   T = (M_x,x + M_xy,y, M_xy,x + M_y,y), M = D_b kappa. Then
//     kappa = (bx,x, by,y, bx,y + by,x) = B_b(L) q_b   (linear in the area coordinates L)
//     gamma = (w,x + bx, w,y + by)      = B_s q_b      (constant)
//   As h -> 0, gamma -> 0 and the element becomes the DKT: no shear locking. Constant curvature
//   states (w quadratic, beta = -grad w) are reproduced exactly for any thickness.
// - Mass: consistent, every field (u, v, w, beta_x, beta_y) interpolated linearly, translational
//   density rho h and rotary inertia rho h^3/12 (see README.md for why and how it is applied).
#include <Eigen/Core>

#include "libdel/structure/plate.hpp"

namespace del::structure {

using Corners = Eigen::Matrix<double, 3, 2>;  ///< corner (x, y) per row, counter-clockwise
using Mat3 = Eigen::Matrix3d;
using ElementMatrix = Eigen::Matrix<double, 3 * n_dof_per_node, 3 * n_dof_per_node>;  ///< 15 x 15

/// Plane-stress elasticity C_n = E/(1 - nu^2) [[1, nu, 0], [nu, 1, 0], [0, 0, (1 - nu)/2]] (Pa).
Mat3 plane_stress(const PlateMaterial& m);
/// Membrane stiffness h C_n (N/m), bending stiffness h^3/12 C_n (N m), shear k G h I (N/m).
Mat3 membrane_elasticity(const PlateMaterial& m);
Mat3 bending_elasticity(const PlateMaterial& m);
Eigen::Matrix2d shear_elasticity(const PlateMaterial& m);

/// Area of the triangle (m^2); positive when counter-clockwise.
double triangle_area(const Corners& xy);

/// CST strain-displacement matrix: eps_a = B_m q_m (constant over the element).
Eigen::Matrix<double, 3, 6> cst_strain_matrix(const Corners& xy);
/// CST stiffness A h B_m^T C_n B_m, order q_m.
Eigen::Matrix<double, 6, 6> cst_stiffness(const Corners& xy, const PlateMaterial& m);

/// The DST's interpolation of one element: built once per element shape (and thickness, since
/// the shear correction depends on D_b / D_s), then evaluated anywhere in the element.
class DstKinematics {
 public:
  DstKinematics(const Corners& xy, const PlateMaterial& m);

  /// Mid-side tangential-rotation corrections dbeta = A_n q_b (sides 1-2, 2-3, 3-1).
  [[nodiscard]] const Eigen::Matrix<double, 3, 9>& midside() const { return an_; }
  /// Rotations (beta_x, beta_y) at area coordinates L (L sums to 1).
  [[nodiscard]] Eigen::Matrix<double, 2, 9> rotations(const Eigen::Vector3d& L) const;
  /// Curvatures kappa at area coordinates L.
  [[nodiscard]] Eigen::Matrix<double, 3, 9> curvature(const Eigen::Vector3d& L) const;
  /// Transverse shear strains gamma (constant over the element).
  [[nodiscard]] const Eigen::Matrix<double, 2, 9>& shear() const { return bs_; }
  [[nodiscard]] double area() const { return area_; }

 private:
  double area_;
  Eigen::Vector3d lx_, ly_;  // d(L_i)/dx, d(L_i)/dy
  Eigen::Vector3d cos_, sin_;
  Eigen::Matrix<double, 3, 9> an_;
  Eigen::Matrix<double, 2, 9> bs_;
};

/// The three points of the degree-2 rule (area coordinates, weight 1/3 of the area each):
/// exact for the DST bending energy, whose integrand is quadratic.
inline constexpr double dst_gauss_points[3][3] = {
    {2.0 / 3, 1.0 / 6, 1.0 / 6}, {1.0 / 6, 2.0 / 3, 1.0 / 6}, {1.0 / 6, 1.0 / 6, 2.0 / 3}};

/// DST bending-plus-shear stiffness, order q_b: integral of B_b^T D_b B_b + A B_s^T D_s B_s.
Eigen::Matrix<double, 9, 9> dst_stiffness(const Corners& xy, const PlateMaterial& m);

/// Position of membrane freedom i (0..5, order q_m) and bending freedom j (0..8, order q_b) in
/// the 15 node-major element freedoms (u, v, w, beta_x, beta_y per corner).
constexpr int membrane_slot(int i) { return n_dof_per_node * (i / 2) + i % 2; }
constexpr int bending_slot(int j) { return n_dof_per_node * (j / 3) + 2 + j % 3; }

/// Linear stiffness of the plate triangle (CST + DST), 15 x 15 in node-major order. For a flat
/// plate membrane and bending are uncoupled, so the two blocks do not overlap.
ElementMatrix plate_stiffness(const Corners& xy, const PlateMaterial& m);
/// Consistent mass of the plate triangle, 15 x 15 in node-major order.
ElementMatrix plate_mass(const Corners& xy, const PlateMaterial& m);

}  // namespace del::structure
