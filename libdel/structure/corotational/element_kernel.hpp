#pragma once
// The internal force of the corotational triangle for the explicit time loop: the same energy and
// the same exact gradient as element_force (element.hpp), in double precision, arranged for
// speed (the five force evaluations of a step are two thirds of its cost).
//
// Differences from element_force, none of which changes the result beyond round-off:
// - the nodal positions and directors (with their Jacobians dd/dbeta) come precomputed once per
//   node (NodeKinematics), not once per element corner (a node has ~6 triangles: 6x fewer
//   sin/cos/sqrt);
// - the 9 x 15 Jacobian J = dp/dq is never formed: f = J^T g is applied factor by factor. With
//   v_i = bj_i^T g_i (bj_i = d beta_i'/d n_i', g_i the energy gradient on corner i's rotations), the
//   frame-spin part of the corner rows, bj_i [n_i x] W, contributes W^T sum_i (v_i x n_i) to the
//   side forces (since [n x]^T v = v x n), and the rotation freedoms receive dd_i^T E^T v_i;
// - W21, W31 (the frame spin of element.hpp) and the membrane rows are applied through their
//   few non-zero entries, and the membrane resultant C_h eps_a is formed once for the 3 points.
#include <Eigen/Core>

#include "libdel/structure/corotational/element.hpp"

namespace del::corotational {

/// What the element kernel needs of a node: current position and director, and the director's
/// Jacobian dd/d(beta_x, beta_y).
struct NodeKinematics {
  Eigen::Vector3d x;               ///< reference position + displacement (m)
  Eigen::Vector3d d;               ///< director (director.hpp), unit
  Eigen::Matrix<double, 3, 2> dd;  ///< d d / d(beta_x, beta_y)
};

/// Fills `node` from the node's reference position X and its 5 freedoms (u, v, w, beta_x, beta_y).
void node_kinematics(const double* X, const double* q, NodeKinematics& node);

/// Strain energy (J) of one triangle and its internal force over the 15 element freedoms (node-
/// major, corner order of the reference), from the kinematics of its 3 corner nodes.
double element_force_kernel(const ElementReference& ref, const NodeKinematics& n0, const NodeKinematics& n1,
                            const NodeKinematics& n2, ElementVector& force);

}  // namespace del::corotational
