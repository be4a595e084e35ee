#pragma once
// Characteristic far-field state from the Riemann invariants normal to the boundary
// (docs/method.md section 3; e.g. Blazek, Computational Fluid Dynamics: Principles and Applications,
// 3rd ed., section 8.4, with the mesh velocity zero at the far field).
//   R_inf = u_inf.n - 2 a_inf/(gamma-1)  (incoming, carried from outside)
//   R_i   = u_i.n   + 2 a_i/(gamma-1)    (outgoing, from the interior)
//   u_b.n = (R_i + R_inf)/2,  a_b = (gamma-1)(R_i - R_inf)/4
// Inflow (u_b.n < 0): tangential velocity and entropy p/rho^gamma from the free stream;
// outflow: from the interior; blended linearly for |u_b.n| < 0.05 a_b so that the state is
// continuous where the flow runs along the boundary. Normal Mach number >= 1 (of the interior
// state): supersonic, every quantity from the free stream (inflow) or the interior (outflow).
#include <algorithm>
#include <cmath>

#include "libdel/fluid/gas.hpp"

namespace del::fluid {

/// Primitive state: velocity, pressure, density.
struct Primitive {
  double u[3];
  double p;
  double rho;
};

/// Boundary state for interior state `in`, free stream `inf` and outward unit normal `n`.
[[nodiscard]] inline Primitive far_field_state(const Primitive& in, const Primitive& inf, const double* n,
                                               double gamma) {
  const double gm1 = gamma - 1.0;
  const double a_in = std::sqrt(gamma * in.p / in.rho);
  const double a_inf = std::sqrt(gamma * inf.p / inf.rho);
  const double un_in = in.u[0] * n[0] + in.u[1] * n[1] + in.u[2] * n[2];
  const double un_inf = inf.u[0] * n[0] + inf.u[1] * n[1] + inf.u[2] * n[2];
  if (un_in <= -a_in) return inf;  // supersonic inflow
  if (un_in >= a_in) return in;    // supersonic outflow
  const double r_inf = un_inf - 2.0 * a_inf / gm1;
  const double r_in = un_in + 2.0 * a_in / gm1;
  const double un = 0.5 * (r_in + r_inf);
  const double a = 0.25 * gm1 * (r_in - r_inf);
  // Tangential velocity and entropy: from the free stream at inflow, from the interior at
  // outflow, blended linearly for |u.n| < 5 % of a so the state does not jump when the normal
  // velocity changes sign (tangential flow along the boundary).
  const double blend = std::clamp(0.5 + un / (0.1 * a), 0.0, 1.0);  // 0 inflow, 1 outflow
  const double s_inf = inf.p / std::pow(inf.rho, gamma), s_in = in.p / std::pow(in.rho, gamma);
  const double entropy = s_inf + blend * (s_in - s_inf);
  Primitive b;
  for (int j = 0; j < 3; ++j) {
    const double t_inf = inf.u[j] - un_inf * n[j], t_in = in.u[j] - un_in * n[j];
    b.u[j] = t_inf + blend * (t_in - t_inf) + un * n[j];
  }
  b.rho = std::pow(a * a / (gamma * entropy), 1.0 / gm1);
  b.p = b.rho * a * a / gamma;
  return b;
}

}  // namespace del::fluid
