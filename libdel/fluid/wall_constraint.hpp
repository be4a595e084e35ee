#pragma once
// Strong wall condition at wall nodes, applied to the state after every stage update (and to
// the increment inside the consistent-mass sweeps):
//   slip wall: u . n_j = 0,    moving wall (and a node on both wall kinds): (u - U) . n_j = 0
// for each of the node's independent wall normals n_j: one on a smooth wall, two on a ridge (a
// crease such as the sharp leading edge of a thin section, the trailing edge, the wing-root
// junction with the tunnel wall, a box edge), where the velocity is left along the ridge (the
// attachment-line flow of a swept leading edge), three at a corner (relative velocity zero).
// Several normals at creases and corners: Engelman, Sani & Gresho, Int. J. Numer. Meth. Fluids
// 2 (1982) 225-238. The normals are the eigenvectors of the angle-weighted normal tensor
//   N_i = sum_{wall faces f of i} theta_f n_f n_f^T   (theta_f the face's angle at node i)
// with eigenvalue above `ridge_ratio` times the largest (two faces at dihedral angle phi give the
// ratio tan^2(phi/2): 0.1 makes creases sharper than ~35 deg ridges). Angle weights (Thürmer &
// Wüthrich, J. Graphics Tools 3(1), 1998) make the split independent of the face sizes (large
// tunnel-wall faces meet small wing faces at the root).
//
// Why: the flux-only (weak) wall condition leaves the wall-normal velocity of the wall nodes
// free. On the FX-35 wing (3 % section, its leading edge resolved as a crease) the root leading
// edge oscillated with a period of ~10 local steps, bounded only by the pressure sensor, and the
// steady residual stalled at 5e-3 (docs/flow-method.md). One area-weighted normal per node
// (docs/method.md's nodal normal) was tried and is worse at creases: it stalled at 3e-5 on the coarse
// FX-35 mesh with a negative drag (-0.006); the ridge rule converges by 1e-8.
// rho and rho e are kept: a closed box still conserves mass and energy exactly.
#include <vector>

#include <Eigen/Core>

#include "libdel/core/arrays.hpp"
#include "libdel/fluid/edge_geometry.hpp"
#include "libdel/fluid/edge_topology.hpp"
#include "libdel/fluid/gas.hpp"

namespace del::fluid {

struct WallConstraint {
  std::vector<Index> node;        ///< nodes on wall faces (slip or moving), ascending
  std::vector<double> projector;  ///< 9 per node: P = I - sum_j n_j n_j^T, row-major
  std::vector<int> n_normals;     ///< 1 smooth wall, 2 ridge, 3 corner
  std::vector<char> moving;       ///< the node touches a moving-wall face: constrain u - U

  /// Rebuilds the node list (first call) and the projectors from the current positions x and
  /// the face area vectors of `geom`. Allocates only on the first call (the moving-mesh path
  /// calls it every stage). Recomputes only the nodes with a wall face that moved since the last
  /// call, with the same result as a full update.
  void update(const EdgeTopology& topo, const EdgeGeometry& geom, const Points3& x, double ridge_ratio);
  [[nodiscard]] std::size_t bytes() const;

 private:
  std::vector<Index> slot_;              ///< per mesh node: its position in `node`, or -1
  std::vector<Eigen::Matrix3d> tensor_;  ///< the normal tensors (kept: static nodes reuse theirs)
  std::vector<double> x_last_;           ///< 3 per node: its position at the last update
  std::vector<char> moved_, stale_;      ///< workspace: node moved; node's tensor to recompute
};

/// Removes the constrained velocity components at the wall nodes, keeping rho and rho e:
/// rho u <- rho U + P (rho u - rho U), U the mesh velocity at moving-wall nodes (when
/// `mesh_velocity` is given), else 0.
void apply_wall_constraint(const WallConstraint& c, const double* mesh_velocity, State& w);

/// The homogeneous part on an increment dW: d(rho u) <- P d(rho u) at the wall nodes (inside the
/// consistent-mass sweeps: with P commuting with the lumped mass, the sweeps become the Jacobi
/// iteration of the constrained system P M P dW = P b).
void constrain_increment(const WallConstraint& c, State& dw);

}  // namespace del::fluid
