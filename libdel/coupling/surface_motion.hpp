#pragma once
// DEL surface kinematics (docs/method.md section 5): every wing-surface node rides on its host plate
// triangle with fixed area coordinates L_i and offset z0 along the nodes' directors n_d:
//     r = sum_i L_i (x_i + z0 n_d,i),      r_dot = sum_i L_i (x_dot_i + z0 n_d_dot_i).
// Pure functions over the plate state; they allocate nothing (outputs are sized by the caller).
#include "libdel/core/arrays.hpp"
#include "libdel/coupling/wing_coupling.hpp"

namespace del::coupling {

/// Positions of the surface nodes. `plate_x`, `directors`: n_plate x 3 (current node positions
/// and unit directors); `tris`: plate triangles; `out`: n_surface x 3.
void surface_positions(const SurfaceNodeHosts& hosts, const Tris& tris, const Points3& plate_x,
                       const Points3& directors, Points3& out);

/// Velocities of the surface nodes from plate node velocities and director rates.
void surface_velocities(const SurfaceNodeHosts& hosts, const Tris& tris, const Points3& plate_v,
                        const Points3& director_rates, Points3& out);

}  // namespace del::coupling
