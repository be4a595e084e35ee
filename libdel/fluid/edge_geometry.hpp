#pragma once
// Edge coefficients and mass matrices of the P1 Galerkin scheme for one set of node positions.
//
// With phi_i the linear shape functions, the Galerkin flux term of node i,
//   T_i = -sum_e int_e grad(phi_i) . F_h dV + int_dOmega phi_i G_h . n dS,   F_h = sum_k phi_k F_k,
// (G the boundary flux) equals exactly, for the interpolated fluxes (docs/flow-method.md):
//   T_i = sum_{k ~ i} eta_ik . (F_i + F_k) / 2
//       + sum_{faces f of i} S_f . [(2 F_i - F_j - F_l)/24 + (2 G_i + G_j + G_l)/12]
// with the antisymmetric edge coefficient
//   eta_ik = sum_{tets e containing i,k} V_e/4 (grad phi_k - grad phi_i) = -eta_ki
// and S_f the outward area vector of boundary face f = (i, j, l). Per tet,
// V_e/4 grad(phi_a) = (row a of the adjugate of [x1-x0, x2-x0, x3-x0], with row 0 = -sum) / 24.
// Consistent mass: m_ik = sum_e V_e/20 (i != k), m_ii = sum_e V_e/10; lumped m_i = sum_e V_e/4.
// The edge form of Galerkin schemes: Peraire, Peiro & Morgan, "Finite element multigrid
// solution of Euler flows past installed aero-engines", Comput. Mech. 11 (1993) 433-451; the
// boundary term here is derived for boundary fluxes that differ from the interior flux.
#include <vector>

#include "libdel/core/arrays.hpp"
#include "libdel/fluid/edge_topology.hpp"

namespace del::fluid {

/// Per boundary group: face area vectors and area-weighted unit nodal normals.
struct BoundaryGeometry {
  Points3 area_normal;  ///< n_faces x 3, outward, |S_f| = face area
  Points3 node_normal;  ///< n_nodes_of_group x 3, unit; average of this group's faces only
};

struct EdgeGeometry {
  Points3 eta;                          ///< n_e x 3 edge coefficients (oriented edge(e,0) -> edge(e,1))
  std::vector<double> eta_norm;         ///< n_e |eta| (the dissipation's spectral radius needs it)
  std::vector<double> mass_edge;        ///< n_e consistent off-diagonal entries m_ik
  std::vector<double> mass_diag;        ///< n consistent diagonal entries m_ii
  std::vector<double> mass_lumped;      ///< n row sums (= dual volumes)
  std::vector<double> mass_lumped_inv;  ///< n 1 / mass_lumped
  std::vector<BoundaryGeometry> group;  ///< parallel to EdgeTopology::group
  double volume = 0.0;                  ///< total mesh volume

  /// Recomputes everything for node positions x (n x 3). Allocates only on the first call for a
  /// topology; later calls reuse the arrays (the moving-mesh path calls this every stage).
  /// Fails (exit 1) if a tet has non-positive volume, naming it.
  void update(const EdgeTopology& topo, const Points3& x);
  /// Only the mass entries and the volume for positions x (eta, normals untouched), with the same
  /// arithmetic as `update`, so both give the same mass bit for bit. Same failure on a bad tet.
  void update_mass(const EdgeTopology& topo, const Points3& x);
  /// Mass entries (1 - a) m0 + a m1 of two geometries of the same topology (a = 1 gives m1
  /// exactly), and their lumped inverse: the stage masses of the per-step moving mesh.
  void interpolate_mass(const EdgeGeometry& m0, const EdgeGeometry& m1, double a);

 private:
  void reset_mass(Index n_edges, Index n_nodes);
  /// Tet v (edges te) of volume vol into the masses: m_ik += V/20, m_ii += V/10, m_i += V/4.
  void add_tet_mass(const Index* v, const Index* te, double vol);
  void finish_mass();  ///< the lumped inverse
};

}  // namespace del::fluid
