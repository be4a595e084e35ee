#pragma once
// The loops of the flow solver as free functions on the solver's arrays, so tests can call each
// one alone. Layouts: W and every 5-component field are `State` (5 doubles per node); `prim` is
// n x 5 (u1, u2, u3, p, a) per node; `mesh_velocity` is n x 3 or null for a fixed mesh.
// Sign convention: the semi-discrete equation is d/dt(M W) + Q - D = 0 and R = Q - D.
#include <vector>

#include "libdel/core/arrays.hpp"
#include "libdel/fluid/edge_geometry.hpp"
#include "libdel/fluid/edge_topology.hpp"
#include "libdel/fluid/far_field.hpp"
#include "libdel/fluid/gas.hpp"

namespace del::fluid {

inline constexpr int n_prim = 5;  ///< u1, u2, u3, p, a

/// prim from W. Returns the first node with rho <= 0 or p <= 0 (or not finite), or -1.
[[nodiscard]] Index compute_primitives(const State& w, double gamma, std::vector<double>& prim);

/// Mesh fluxes of a moving mesh given per edge end and per boundary-face corner instead of by nodal
/// velocities: `edge` holds, per edge e = (i, k), the mesh term of (U . eta_e) at i and at k;
/// `face` per boundary group, per face f and corner j, the term U_j . S_f. The dual time-stepping
/// scheme fills them with time integrals over the step's swept geometry so that the geometric
/// conservation law holds exactly (libdel/fluid/dual_time.hpp).
struct MeshFlux {
  std::vector<double> edge;               ///< 2 per edge
  std::vector<std::vector<double>> face;  ///< per group, 3 per face
};

/// Q = sum over edges eta_ik . (F_i + F_k)/2 with the ALE flux F = F(W) - U W (overwrites q).
void edge_flux(const EdgeTopology& topo, const EdgeGeometry& geom, const State& w, const std::vector<double>& prim,
               const double* mesh_velocity, State& q);

/// The same with the mesh terms U . eta taken from `mesh_flux` (the geometry's eta for F(W)).
void edge_flux(const EdgeTopology& topo, const EdgeGeometry& geom, const State& w, const std::vector<double>& prim,
               const MeshFlux& mesh_flux, State& q);

/// Adds the exact Galerkin boundary closure S_f . [(2 F_i - F_j - F_l)/24 + (2 G_i + G_j + G_l)/12]
/// of every boundary group to q (F interior, G boundary flux; docs/flow-method.md). G by kind:
/// walls carry only pressure (plus the pressure work p U.n on a moving wall), the far field the
/// flux of the Riemann-invariant state, the extrapolated outlet the interior flux (G = F).
/// `far_state` is per-group workspace.
void boundary_flux(const EdgeTopology& topo, const EdgeGeometry& geom, const State& w, const std::vector<double>& prim,
                   const double* mesh_velocity, const Primitive& free_stream, double gamma,
                   std::vector<std::vector<Primitive>>& far_state, State& q);

/// The same with the corner terms U_j . S_f taken from `mesh_flux`.
void boundary_flux(const EdgeTopology& topo, const EdgeGeometry& geom, const State& w, const std::vector<double>& prim,
                   const MeshFlux& mesh_flux, const Primitive& free_stream, double gamma,
                   std::vector<std::vector<Primitive>>& far_state, State& q);

/// First dissipation pass: undivided Laplacian L_i = sum_k (W_k - W_i) and the pressure sensor
/// nu_i = |sum_k (p_k - p_i)| / sum_k (p_k + p_i) (overwrites lap and sensor).
void dissipation_laplacian(const EdgeTopology& topo, const State& w, const std::vector<double>& prim, State& lap,
                           std::vector<double>& sensor, std::vector<double>& sensor_den);

/// Second pass: D_i = sum_k lambda_ik [eps2 (W_k - W_i) - eps4 (L_k - L_i)],
/// lambda_ik = |(u - U)_avg . eta_ik| + a_avg |eta_ik|, eps2 = k2 (nu_i + nu_k)/2 (or
/// k2 max(nu_i, nu_k) with `sensor_max`), eps4 = max(0, k4 - eps2) (overwrites d).
void dissipation_flux(const EdgeTopology& topo, const EdgeGeometry& geom, const State& w,
                      const std::vector<double>& prim, const double* mesh_velocity, const State& lap,
                      const std::vector<double>& sensor, double k2, double k4, State& d, bool sensor_max = false);

/// y = M x with the consistent mass (overwrites y).
void mass_product(const EdgeTopology& topo, const EdgeGeometry& geom, const State& x, State& y);

/// acc_i += sum_k m_ik (x_i - x_k), i.e. acc += (ML - M) x, the off-diagonal part of a Jacobi
/// sweep x <- ML^-1 (rhs + (ML - M) x) (acc is not cleared here).
void mass_defect(const EdgeTopology& topo, const EdgeGeometry& geom, const State& x, State& acc);

/// Per-node dt*_i = min over edges |dx|^2 / (|(u - U)_avg . dx| + a_avg |dx|) (docs/method.md 2).
void edge_time_steps(const EdgeTopology& topo, const Points3& x, const std::vector<double>& prim,
                     const double* mesh_velocity, std::vector<double>& dt_node);

}  // namespace del::fluid
