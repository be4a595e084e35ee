#pragma once
// Nodal directors (deformed plate normals) as functions of the nodal rotation freedoms, and the
// element-frame rotations read off them (docs/method.md section 4).
//
// The plate's rotation freedoms (beta_x, beta_y) of a node (plate.hpp) are taken as the components
// of its *total* rotation vector theta = (-beta_y, beta_x, 0) from the reference director e_z. The
// director is e_z turned by that finite rotation, the Rodrigues formula of docs/method.md applied to
// n_d = e_z with m . e_z = 0:
//     d(beta) = (sin phi / phi) (beta_x, beta_y, 0) + (0, 0, cos phi),   phi = |beta|.
// To first order d = (beta_x, beta_y, 1), the linear plate's director. Because d is a function of
// the freedoms (not of their history), the plate's strain energy is a function U(q) of the
// freedoms alone: the internal force is its exact gradient, the tangent its exact Hessian, and
// with the constant mass M the free plate is a conservative system (energy test). Composing
// incremental Rodrigues rotations (`rodrigues`) instead would make d path-dependent by the
// second order of each increment; `rodrigues` is kept for other users (e.g. surface-node motion).
// Limits: the drilling-free parametrisation covers director tilts below 90 degrees from e_z
// (d_z > 0), far beyond a wing's rotations and the 64 degrees of the Sze-Liu-Lo strip.
#include <Eigen/Core>
#include <array>
#include <cmath>

namespace del::corotational {

/// v turned by the finite rotation vector `rotation` (Rodrigues: angle |rotation|, axis m):
/// cos phi v + (1 - cos phi)(m . v) m + sin phi (m x v).
Eigen::Vector3d rodrigues(const Eigen::Vector3d& rotation, const Eigen::Vector3d& v);

/// h = atan(t)/t and k = h'(t)/t as functions of t^2 (both even in t), with series for small t
/// (where the closed forms cancel) so both are accurate to round-off everywhere.
template <class T>
void atan_ratio(const T& t2, T& h, T& k) {
  using std::atan2;
  using std::sqrt;
  if (t2 < 1e-3) {
    // h = sum_j (-1)^j t^(2j)/(2j+1); k = sum_{j>=0} (-1)^(j+1) 2(j+1) t^(2j)/(2j+3), by Horner in
    // t^2 with j <= 5: the first term left out is below 1e-18 relative for t^2 < 1e-3. Above, the
    // closed form of k loses at most 1e-16/t^2 = 1e-13 relative to cancellation.
    constexpr int n = 6;
    static constexpr auto hc = [] {
      std::array<double, n> c{};
      for (int j = 0; j < n; ++j) c[j] = (j % 2 == 0 ? 1.0 : -1.0) / (2 * j + 1);
      return c;
    }();
    static constexpr auto kc = [] {
      std::array<double, n> c{};
      for (int j = 0; j < n; ++j) c[j] = (j % 2 == 0 ? -1.0 : 1.0) * 2 * (j + 1) / (2 * j + 3);
      return c;
    }();
    h = T(hc[n - 1]);
    k = T(kc[n - 1]);
    for (int j = n - 2; j >= 0; --j) {
      h = h * t2 + hc[j];
      k = k * t2 + kc[j];
    }
  } else {
    const T t = sqrt(t2);
    h = atan2(t, T(1.0)) / t;  // atan2: the autodiff scalar has no atan
    k = (T(1.0) / (T(1.0) + t2) - h) / t2;
  }
}

/// c1 = sin(phi)/phi, c2 = (phi cos phi - sin phi)/phi^3 = c1'(phi)/phi and cz = cos phi of the
/// rotation angle phi = |beta|, with their series below phi^2 = 1e-6.
template <class T>
struct DirectorCoefficients {
  T c1, c2, cz;
};

template <class T>
DirectorCoefficients<T> director_coefficients(const T& bx, const T& by) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T phi2 = bx * bx + by * by;
  if (phi2 < 1e-6) {
    // series to phi^8: c1 = 1 - p/6 + p^2/120 - p^3/5040 + p^4/362880, p = phi^2
    return {1.0 - phi2 / 6.0 + phi2 * phi2 / 120.0 - phi2 * phi2 * phi2 / 5040.0,
            -1.0 / 3.0 + phi2 / 30.0 - phi2 * phi2 / 840.0 + phi2 * phi2 * phi2 / 45360.0,
            1.0 - phi2 / 2.0 + phi2 * phi2 / 24.0 - phi2 * phi2 * phi2 / 720.0};
  }
  const T phi = sqrt(phi2);
  const T s = sin(phi);
  const T cz = cos(phi);
  return {s / phi, (phi * cz - s) / (phi2 * phi), cz};
}

/// Director d(beta) alone (the surface placement of the coupled run needs no Jacobian).
template <class T>
Eigen::Matrix<T, 3, 1> director_value(const T& bx, const T& by) {
  const auto c = director_coefficients(bx, by);
  return {c.c1 * bx, c.c1 * by, c.cz};
}

/// Director d(beta) and its Jacobian dd/dbeta (3 x 2), for scalar type T (double or autodiff).
template <class T>
void director(const T& bx, const T& by, Eigen::Matrix<T, 3, 1>& d, Eigen::Matrix<T, 3, 2>& jac) {
  const auto [c1, c2, cz] = director_coefficients(bx, by);
  d << c1 * bx, c1 * by, cz;
  jac(0, 0) = c1 + c2 * bx * bx;
  jac(0, 1) = c2 * bx * by;
  jac(1, 0) = c2 * bx * by;
  jac(1, 1) = c1 + c2 * by * by;
  jac(2, 0) = -c1 * bx;
  jac(2, 1) = -c1 * by;
}

/// The rotations (beta_x', beta_y') of docs/method.md read off a director n = (n_x, n_y, n_z)
/// expressed in an element frame: (n_x, n_y) atan2(s, n_z)/s, s = sqrt(n_x^2 + n_y^2), written
/// as (n_x, n_y) h(t)/n_z with t = s/n_z and h = atan(t)/t, so the limit s -> 0 is regular. n need
/// not be unit (the Jacobian is the derivative of this formula in all three components).
/// Requires n_z > 0 (director within 90 degrees of the element normal).
template <class T>
void frame_rotations(const Eigen::Matrix<T, 3, 1>& n, Eigen::Matrix<T, 2, 1>& beta, Eigen::Matrix<T, 2, 3>& jac) {
  // One reciprocal instead of seven divisions (this runs 3 times per triangle and force evaluation).
  const T inz = T(1.0) / n(2);
  const T inz2 = inz * inz;
  const T s2 = n(0) * n(0) + n(1) * n(1);
  const T t2 = s2 * inz2;
  T h, k;
  atan_ratio(t2, h, k);
  const T g = h * inz;
  const T kz3 = k * inz2 * inz;  // k / n_z^3
  const T gz = -(h + t2 * k) * inz2;
  beta << n(0) * g, n(1) * g;
  const T cross = n(0) * n(1) * kz3;
  jac(0, 0) = g + n(0) * n(0) * kz3;
  jac(0, 1) = cross;
  jac(0, 2) = n(0) * gz;
  jac(1, 0) = cross;
  jac(1, 1) = g + n(1) * n(1) * kz3;
  jac(1, 2) = n(1) * gz;
}

}  // namespace del::corotational
