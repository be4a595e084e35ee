#pragma once
// Supersonic flow over a wedge (docs/verification.md Flow 4): a box whose floor is bent up by the
// wedge angle from x = x_corner on, run to a steady state with local time steps.
namespace del::fluid::test {

struct WedgeResult {
  int nx = 0, nz = 0;
  long nodes = 0, steps = 0;
  double residual_drop = 0;    ///< final / first density residual RMS
  double shock_angle_deg = 0;  ///< from a line fit of the mid-pressure crossings
  double pressure_ratio = 0;   ///< mean p / p_inf on the ramp away from the corner
  double mach_downstream = 0;  ///< mean Mach number on the ramp away from the corner
  double seconds = 0;
};

/// Mach `mach` over a `wedge_deg` ramp; domain x in [0, 2] (corner at 0.5), height 1, nx x 2 x nz
/// cubes before the bend; at most `max_steps` local-time steps or until the residual fell 1e-6.
[[nodiscard]] WedgeResult run_wedge(int nx, int nz, double mach, double wedge_deg, int max_steps, double cfl);

}  // namespace del::fluid::test
