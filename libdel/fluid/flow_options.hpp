#pragma once
// Numerical options of the flow solver, with their published defaults.
namespace del::fluid {

struct FlowOptions {
  double gamma = 1.4;
  /// Jameson-Mavriplis dissipation: second-difference coefficient (multiplies the pressure
  /// sensor) and fourth-difference background, eps2 = k2 nu, eps4 = max(0, k4 - eps2).
  /// Defaults are the published kappa(2) = 1/4, kappa(4) = 1/256 of Jameson, Schmidt & Turkel
  /// (AIAA 81-1259, 1981), used on edges with undivided Laplacians as in Mavriplis & Jameson
  /// (AIAA J. 28(8), 1990). Larger k4 (e.g. SU2's 0.02) is unstable here with the consistent
  /// mass at CFL 1: the tet-mesh undivided Laplacian sums ~14 neighbours (docs/flow-method.md).
  double k2 = 0.25;
  double k4 = 1.0 / 256.0;
  /// Edge sensor: eps2 = k2 (nu_i + nu_k)/2 (default) or, when set, k2 max(nu_i, nu_k) (the
  /// structured-grid JST form). The non-differentiable max held the FX-35 steady residual in
  /// a limit cycle (drop stalled near 1e-4 at Mach 0.5, alpha 2 deg on the coarse mesh; with
  /// the average: 7e-6 in 1500 steps; docs/flow-method.md).
  bool sensor_edge_max = false;
  /// Strong wall condition (wall_constraint.hpp): after every stage the velocity relative to
  /// the wall loses its components along the node's wall normals (1 smooth, 2 ridge, 3
  /// corner). Off: the wall acts through the boundary flux only (the weak condition, which
  /// stalled the FX-35 steady run).
  bool wall_projection = true;
  /// Eigenvalue ratio of the angle-weighted normal tensor above which a direction is a wall
  /// normal of its own (0.1: creases sharper than ~35 deg are ridges).
  double ridge_ratio = 0.1;
  /// CFL number lambda of docs/method.md section 2 (dt = lambda * min edge dt). Measured limits
  /// (docs/flow-method.md): consistent mass ~0.8 on a 2-cell-wide tube, 1.3 on an open box;
  /// lumped mass 1.6.
  double cfl = 0.8;
  /// Jacobi sweeps applying the inverse consistent mass (preconditioned by the lumped mass).
  int mass_sweeps = 3;
  /// Use the lumped (row-sum) mass instead of the consistent mass.
  bool lumped_mass = false;
};

}  // namespace del::fluid
