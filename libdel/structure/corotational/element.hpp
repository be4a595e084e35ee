#pragma once
// The corotational plate triangle (docs/method.md section 4): element frame from the current corner
// positions, local deformations from the frame and the nodal directors, strain energy of the
// CST membrane + DST bending/shear with the von Karman terms, internal force as the exact
// gradient of that energy with respect to the 15 global element freedoms.
//
// Element freedoms, node-major as in libdel/structure (plate.hpp): per corner the displacement
// (u, v, w) along global x, y, z and the rotation freedoms (beta_x, beta_y) of director.hpp.
//
// Kinematics (docs/method.md): e_x' = R21/|R21|, e_z' = R21 x R31/|R21 x R31|, e_y' = e_z' x e_x'.
// In this frame the corners are (0, 0), (l, 0), (a, b), so the membrane deformation is
//     p_a = (u2', u3', v3') = (l - l0, a - a0, b - b0)      (0 subscript: reference shape)
// and every w' is zero; the corner rotations are beta_i' = frame_rotations([e] d_i). A rigid motion
// leaves p = (p_a, beta_1', beta_2', beta_3') unchanged, so it produces no strain.
//
// Variations (derived here, checked by finite differences in tests/corotational): with
// dR21, dR31 the variations of the sides, the frame spins by omega (frame components)
//     omega_x = (e_z . dR31 - (a/l) e_z . dR21)/b,  omega_y = -e_z . dR21 / l,  omega_z = e_y . dR21 / l
// (the first two are the gradient of the normal displacement field, the third the turn of side 12),
// and
//     dl = e_x . dR21,   da = e_x . dR31 + (b/l) e_y . dR21,   db = e_y . dR31 - (a/l) e_y . dR21,
//     d n_i' = [e] (dd_i/dbeta_i) dbeta_i + n_i' x omega.
// The internal force is f = J^T dU/dp with J = dp/dq (9 x 15). Because f is the gradient of an
// energy that is invariant under rigid motion, it is self-equilibrated (zero net force and
// moment) exactly: this is the consistent corotational form, the complete variation of the
// frame included (the role of the projector of Rankin and Nour-Omid, "The use of projectors to
// improve finite element performance", Comput. Struct. 30 (1988) 257-267, is played here by the
// exact frame variation omega).
//
// Energy in the frame, C_n = plane_stress, eps_a = B_a p_a (CST on the reference shape), beta(L) the
// DST rotation field (with its mid-side corrections; w' = 0), eps_n = (bx^2/2, by^2/2, bx by):
//     U = 1/2 p_a^T K_aa p_a + 1/2 b^T K_bb b                 (membrane; bending + shear)
//       + sum_g A/3 [h eps_a^T C_n eps_n,g + h/2 eps_n,g^T C_n eps_n,g]   (cubic, quartic)
// K_aa, K_bb the linear CST and DST stiffness restricted to p; the von Karman terms summed over the
// DST's 3-point rule (exact for the cubic term with linear rotations; the quartic one is a
// higher-order correction in a corotational element, whose local rotations stay small).
#include <Eigen/Core>

#include "libdel/structure/element.hpp"
#include "libdel/structure/plate.hpp"

namespace del::corotational {

inline constexpr int n_elem_dof = 15;
using ElementVector = Eigen::Matrix<double, n_elem_dof, 1>;
using ElementMatrix = Eigen::Matrix<double, n_elem_dof, n_elem_dof>;

/// What an element keeps from its reference (flat, stress-free) shape.
struct ElementReference {
  Eigen::Matrix3d X;                             ///< reference corner positions, one per row (m)
  double l0 = 0, a0 = 0, b0 = 0;                 ///< reference frame corners (l0, 0), (a0, b0)
  double area = 0;                               ///< reference area (m^2)
  Eigen::Matrix3d K_aa;                          ///< membrane stiffness on p_a (N/m)
  Eigen::Matrix<double, 6, 6> K_bb;              ///< bending + shear stiffness on the corner rotations (N m)
  Eigen::Matrix3d B_a;                           ///< eps_a = B_a p_a (1/m)
  Eigen::Matrix3d C_h;                           ///< h C_n (N/m)
  std::array<Eigen::Matrix<double, 2, 6>, 3> R;  ///< DST rotation field at the 3 points: beta = R_g b

  static ElementReference build(const Eigen::Matrix3d& corners, const structure::PlateMaterial& m);
};

/// Strain energy, and internal force over the 15 element freedoms q_e (displacements from the
/// reference, m and rad), for scalar type T (double; autodiff for the tangent).
template <class T>
T element_force(const ElementReference& ref, const Eigen::Matrix<T, n_elem_dof, 1>& q,
                Eigen::Matrix<T, n_elem_dof, 1>& force);

/// Strain energy only (J).
double element_energy(const ElementReference& ref, const ElementVector& q);
/// Tangent stiffness d(force)/dq: the exact derivative of element_force (forward-mode
/// differentiation of the analytic force above; Eigen's AutoDiffScalar).
ElementMatrix element_tangent(const ElementReference& ref, const ElementVector& q, ElementVector* force = nullptr);

}  // namespace del::corotational
