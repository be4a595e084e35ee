#pragma once
// The plate's mass for the explicit integration and the stable step of the five-stage scheme.
//
// The mass is libdel/structure's consistent M (assemble_mass: the matrix of modes.h5), with an
// optional selective scaling, the stable-step remedy (see README.md, "Stable step"):
// the rotary-inertia rows and columns (beta_x, beta_y) multiplied by `rotary`, the in-plane ones
// (u, v) by `in_plane`. The consistent M couples a field only with itself (plate_mass), so the
// scaled matrix stays symmetric positive definite. Scaling the rotary inertia raises the
// thickness-shear frequencies (rotary inertia against shear stiffness, omega^2 ~ 12 k G/(rho h^2))
// by sqrt(rotary) while the bending modes, whose rotary inertia is an O((h/L)^2) correction, move
// by far less; scaling the in-plane mass lowers only the in-plane (membrane) modes, which a flat
// plate's linear bending modes do not involve at all.
#include <Eigen/Core>

#include "libdel/structure/assembly.hpp"

namespace del::corotational {

struct MassScaling {
  double rotary = 1;    ///< factor on the rotary inertia rho h^3/12 (1 = physical)
  double in_plane = 1;  ///< factor on the in-plane translational mass (1 = physical)
  /// Selective in-plane mass (0 = none): beta of the added element mass on u and on v,
  ///     dM_e = beta (rho h A / 3) (I - 1 1^T / 3)      (3 x 3 over the element's corners),
  /// Olovsson, Simonsson and Unosson, "Selective mass scaling for explicit finite element
  /// analyses", Int. J. Numer. Meth. Engng 63 (2005) 1436-1445. It is zero on a uniform in-plane
  /// velocity of the element, so translations keep their mass exactly, and for a smooth in-plane
  /// velocity field it adds kinetic energy only through the velocity differences across an
  /// element, O(beta (h_e/L)^2) of the physical one; the short membrane waves that set the stable
  /// step (velocities alternating from node to node, on which the consistent element mass is
  /// rho h A/12) get 1 + 4 beta times their mass. The flat plate's linear bending modes do not
  /// involve u, v and are unchanged.
  double in_plane_selective = 0;
};

/// Consistent mass over all freedoms with the scaling applied (the selective in-plane term added
/// to the scaled in-plane mass).
structure::SparseMatrix scaled_mass(const structure::PlateMesh& mesh, const structure::PlateMaterial& material,
                                    const MassScaling& scaling);

/// Imaginary-axis stability bound of the five-stage scheme of docs/method.md (alpha = 1/4, 1/6, 3/8,
/// 1/2, 1): its amplification polynomial 1 + z + z^2/2 + 3 z^3/16 + z^4/32 + z^5/128 has
/// |P(i y)| <= 1 exactly for |y| <= 4 (computed; tests/corotational checks it), so an undamped
/// oscillation of circular frequency omega is stable for omega dt <= 4.
inline constexpr double rk5_imaginary_limit = 4.0;

/// Highest circular frequencies (rad/s) of the linear plate K0 phi = omega^2 M phi over the free
/// freedoms, split by the flat plate's uncoupled fields: in-plane (u, v) and out-of-plane (w and
/// the rotations), by Lanczos-free power iteration on M^-1 K0 (converged to 1e-6 in the Rayleigh
/// quotient or 2000 iterations; it approaches from below, hence the safety factor of the step).
struct FrequencyLimits {
  double in_plane = 0;      ///< membrane waves
  double out_of_plane = 0;  ///< thickness-shear (or bending when the rotary inertia is scaled)
  [[nodiscard]] double max() const { return in_plane > out_of_plane ? in_plane : out_of_plane; }
};
FrequencyLimits highest_frequencies(const structure::SparseMatrix& stiffness, const structure::SparseMatrix& mass,
                                    const structure::DofMap& dofs);

/// Stable step of the five-stage scheme for the highest frequency omega_max with a safety
/// factor: safety * 4 / omega_max.
inline double stable_step(double omega_max, double safety = 0.8) { return safety * rk5_imaginary_limit / omega_max; }

}  // namespace del::corotational
