#pragma once
// Aerodynamic nodal forces on the plate (docs/method.md section 5): at each of the 13 points of a
// plate triangle the surface pressures are interpolated linearly in the host upper and lower
// surface triangles; the net load (p_lower - p_upper) acts along the triangle's current unit
// normal (a follower force) over its current area, and is distributed to the corners by the
// point's area coordinates (the linear shape functions):
//     F_i += A w_k L_i,k (p_l,k - p_u,k) n.
// Summed plate triangle by triangle, point by point, in that fixed order, so every process
// that holds the whole plate gets bit-identical forces (docs/architecture.md, parallel design).
#include <vector>

#include "libdel/core/arrays.hpp"
#include "libdel/coupling/dunavant.hpp"
#include "libdel/coupling/wing_coupling.hpp"

namespace del::coupling {

/// The net pressure p_lower - p_upper at the 13 points of every plate triangle (row 13 t + k),
/// interpolated linearly in the host surface triangles: what the coupled run hands to the
/// structure's follower load (corotational::FollowerPressure) every stage. The one copy of the
/// interpolation; aero_nodal_forces uses it too. `dp` is resized to 13 n_plate_tris.
void pressure_jumps(const QuadratureHosts& q, const Tris& surface_tris, const std::vector<double>& surface_pressure,
                    Eigen::VectorXd& dp);

/// The nodal forces of those jumps on a plate given by node positions (the load checks of
/// tests/coupling; the run's load takes the plate state through FollowerPressure instead).
/// `surface_pressure`: one value per surface node (Pa); `surface_tris`: /surface/tris;
/// `plate_x`: current plate node positions; `forces`: n_plate x 3, overwritten (N).
void aero_nodal_forces(const QuadratureHosts& q, const TriangleRule& rule, const Tris& surface_tris,
                       const std::vector<double>& surface_pressure, const Tris& plate_tris, const Points3& plate_x,
                       Points3& forces);

}  // namespace del::coupling
